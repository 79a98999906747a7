"""Print the requirements of the project and of the given extras, one per line.

Usage: project-deps.py PYPROJECT EXTRAS   (EXTRAS: comma-separated, e.g. "test,plot")

Used by pip-install.sh to install the dependencies while the wheel builds. An extra that names
the project itself (``uvswarm[a,b]``) is expanded; an unknown extra is an error, as in pip.
"""
import sys

try:
    import tomllib
except ModuleNotFoundError:  # Python < 3.11
    import tomli as tomllib


def requirements(project: dict, extras: list) -> list:
    """The project's dependencies plus those of ``extras``, self-references expanded."""
    name = project["name"]
    optional = project.get("optional-dependencies", {})
    out = list(project.get("dependencies", []))
    seen, todo = set(), list(extras)
    while todo:
        extra = todo.pop()
        if extra in seen:
            continue
        seen.add(extra)
        if extra not in optional:
            raise SystemExit(f"unknown extra {extra!r}; known: {', '.join(sorted(optional))}")
        for req in optional[extra]:
            if req.startswith(name + "["):
                todo.extend(e.strip() for e in req[len(name) + 1:req.index("]")].split(","))
            else:
                out.append(req)
    return sorted(set(out))


def main() -> None:
    path, extras = sys.argv[1], sys.argv[2]
    with open(path, "rb") as f:
        project = tomllib.load(f)["project"]
    wanted = [e.strip() for e in extras.split(",") if e.strip()]
    for req in requirements(project, wanted):
        print(req)


if __name__ == "__main__":
    main()
