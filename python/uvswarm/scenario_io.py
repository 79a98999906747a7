"""Scenario files: strict TOML loading, validation and writing.

A scenario file is TOML with top-level run settings, optional ``[fence]``, ``[limits]``,
``[comms]`` and ``[planner_params.<planner>]`` tables and arrays of tables ``[[drones]]``,
``[[circles]]`` and ``[[polygons]]`` (see ``python/uvswarm/scenarios/*.toml``). Every problem
raises :class:`ScenarioError` (a ``ValueError``) whose message names the file, the key path
(e.g. ``drones[2].radius_m``), the line when it can be found, and the allowed range.
"""

from __future__ import annotations

import json
import math
import re
import sys
from collections.abc import Mapping, Sequence
from dataclasses import fields
from pathlib import Path
from typing import Any, Callable, Union

from .scenario import (
    CircleSpec,
    CommsSpec,
    DroneSpec,
    FaultsSpec,
    FenceSpec,
    LimitsSpec,
    PolygonSpec,
    Scenario,
)
from .scenario_check import ScenarioError, check_scenario

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised only on Python < 3.11
    import tomli as tomllib

__all__ = [
    "ScenarioError",
    "dumps_scenario",
    "load_scenario",
    "loads_scenario",
    "save_scenario",
    "scenario_from_dict",
    "validate_scenario",
]

PathLike = Union[str, Path]

# ---------------------------------------------------------------------------------------------
# Line locator: key path -> line number in the TOML text.
# ---------------------------------------------------------------------------------------------
_HEADER = re.compile(r"^\s*(\[\[?)\s*([^\]]+?)\s*\]\]?\s*(#.*)?$")
_ASSIGN = re.compile(r"^\s*([A-Za-z0-9_\-\"'. ]+?)\s*=")


def _clean_key(k: str) -> str:
    return ".".join(part.strip().strip("\"'") for part in k.split("."))


class KeyLocator:
    """Finds the line of a key path such as ``drones[2].radius_m`` in TOML text (best effort:
    standard tables and arrays of tables; keys inside inline tables map to their parent line)."""

    def __init__(self, text: str) -> None:
        self._lines: dict[str, int] = {}
        counts: dict[str, int] = {}
        prefix = ""
        for lineno, raw in enumerate(text.splitlines(), start=1):
            m = _HEADER.match(raw)
            if m:
                name = _clean_key(m.group(2))
                if m.group(1) == "[[":
                    idx = counts.get(name, 0)
                    counts[name] = idx + 1
                    prefix = f"{name}[{idx}]"
                else:
                    prefix = name
                self._lines.setdefault(prefix, lineno)
                continue
            m = _ASSIGN.match(raw)
            if m and not raw.lstrip().startswith("#"):
                key = _clean_key(m.group(1))
                full = f"{prefix}.{key}" if prefix else key
                self._lines.setdefault(full, lineno)

    def line(self, key_path: str) -> int | None:
        path = key_path
        while path:
            if path in self._lines:
                return self._lines[path]
            cut = max(path.rfind("."), path.rfind("["))
            if cut <= 0:
                return None
            path = path[:cut]
        return None


# ---------------------------------------------------------------------------------------------
# Typed readers of the raw TOML dictionary.
# ---------------------------------------------------------------------------------------------
class _Reader:
    def __init__(self, source: str, locator: KeyLocator | None) -> None:
        self.source = source
        self.locator = locator

    def fail(self, key: str, message: str) -> ScenarioError:
        line = self.locator.line(key) if self.locator else None
        return ScenarioError(message, source=self.source, key=key, line=line)

    def table(self, raw: Any, key: str, allowed: Sequence[str]) -> dict[str, Any]:
        if not isinstance(raw, dict):
            raise self.fail(key, f"must be a table (got {_type_name(raw)})")
        unknown = sorted(set(raw) - set(allowed))
        if unknown:
            where = f"{key}." if key else ""
            raise self.fail(
                f"{where}{unknown[0]}",
                f"unknown key {unknown[0]!r}; allowed keys: {', '.join(allowed)}",
            )
        return raw

    def number(self, raw: Any, key: str) -> float:
        if isinstance(raw, bool) or not isinstance(raw, (int, float)):
            raise self.fail(key, f"must be a number (got {_type_name(raw)} {raw!r})")
        value = float(raw)
        if not math.isfinite(value):
            raise self.fail(key, f"must be a finite number (got {raw!r})")
        return value

    def integer(self, raw: Any, key: str) -> int:
        if isinstance(raw, bool) or not isinstance(raw, int):
            raise self.fail(key, f"must be an integer (got {_type_name(raw)} {raw!r})")
        return int(raw)

    def boolean(self, raw: Any, key: str) -> bool:
        if not isinstance(raw, bool):
            raise self.fail(key, f"must be true or false (got {_type_name(raw)} {raw!r})")
        return raw

    def string(self, raw: Any, key: str) -> str:
        if not isinstance(raw, str):
            raise self.fail(key, f"must be a string (got {_type_name(raw)} {raw!r})")
        return raw

    def array(self, raw: Any, key: str) -> list[Any]:
        if not isinstance(raw, list):
            raise self.fail(key, f"must be an array (got {_type_name(raw)})")
        return raw

    def point(self, raw: Any, key: str) -> tuple[float, float]:
        arr = self.array(raw, key)
        if len(arr) != 2:
            raise self.fail(key, f"must be a point [x, y] of 2 numbers (got {len(arr)} values)")
        return (self.number(arr[0], f"{key}[0]"), self.number(arr[1], f"{key}[1]"))


def _type_name(raw: Any) -> str:
    names = {bool: "boolean", int: "integer", float: "float", str: "string", list: "array",
             dict: "table"}
    return names.get(type(raw), type(raw).__name__)


def _field_names(cls: type) -> list[str]:
    return [f.name for f in fields(cls)]


_SIMPLE_TOP = ("dt_s", "t_max_s", "goal_radius_m", "safety_margin_m", "horizon_s")
_TOP_KEYS = ("name", "description", *_SIMPLE_TOP, "bounds_m", "fence", "limits", "comms",
             "faults",
             "planner_params", "drones", "circles", "polygons", "predictor")
#: Neighbour predictors a scenario may name (the C++ core's list when it is available).
PREDICTORS = ("ca", "ct", "imm", "intent")


def _read_floats(rd: _Reader, raw: Any, key: str, cls: type) -> Any:
    names = _field_names(cls)
    tab = rd.table(raw, key, names)
    return cls(**{n: rd.number(tab[n], f"{key}.{n}") for n in names if n in tab})


def _read_drone(rd: _Reader, raw: Any, key: str) -> DroneSpec:
    tab = rd.table(raw, key, _field_names(DroneSpec))
    for req in ("id", "start_m", "goal_m"):
        if req not in tab:
            raise rd.fail(f"{key}.{req}", f"missing required key {req!r}")
    kw: dict[str, Any] = {
        "id": rd.integer(tab["id"], f"{key}.id"),
        "start_m": rd.point(tab["start_m"], f"{key}.start_m"),
        "goal_m": rd.point(tab["goal_m"], f"{key}.goal_m"),
    }
    for n in ("heading_rad", "speed_mps", "radius_m"):
        if n in tab:
            kw[n] = rd.number(tab[n], f"{key}.{n}")
    if "cooperative" in tab:
        kw["cooperative"] = rd.boolean(tab["cooperative"], f"{key}.cooperative")
    for n in ("transceiver_fault", "adversary"):
        if n in tab:
            kw[n] = rd.string(tab[n], f"{key}.{n}")
    return DroneSpec(**kw)


def _read_faults(rd: _Reader, raw: Any) -> FaultsSpec:
    tab = rd.table(raw, "faults", _field_names(FaultsSpec))
    kw: dict[str, Any] = {n: rd.number(v, f"faults.{n}") for n, v in tab.items()
                          if n not in ("authenticate", "blind_policy")}
    if "authenticate" in tab:
        kw["authenticate"] = rd.boolean(tab["authenticate"], "faults.authenticate")
    if "blind_policy" in tab:
        kw["blind_policy"] = rd.string(tab["blind_policy"], "faults.blind_policy")
    return FaultsSpec(**kw)


def _read_circle(rd: _Reader, raw: Any, key: str) -> CircleSpec:
    tab = rd.table(raw, key, _field_names(CircleSpec))
    for req in ("center_m", "radius_m"):
        if req not in tab:
            raise rd.fail(f"{key}.{req}", f"missing required key {req!r}")
    return CircleSpec(rd.point(tab["center_m"], f"{key}.center_m"),
                      rd.number(tab["radius_m"], f"{key}.radius_m"))


def _read_polygon(rd: _Reader, raw: Any, key: str) -> PolygonSpec:
    tab = rd.table(raw, key, _field_names(PolygonSpec))
    if "vertices_m" not in tab:
        raise rd.fail(f"{key}.vertices_m", "missing required key 'vertices_m'")
    verts = rd.array(tab["vertices_m"], f"{key}.vertices_m")
    return PolygonSpec(tuple(rd.point(v, f"{key}.vertices_m[{i}]") for i, v in enumerate(verts)))


def _read_list(rd: _Reader, data: Mapping[str, Any], key: str, reader: Callable) -> tuple:
    if key not in data:
        return ()
    return tuple(reader(rd, item, f"{key}[{i}]")
                 for i, item in enumerate(rd.array(data[key], key)))


def _read_planner_params(rd: _Reader, raw: Any) -> dict[str, dict[str, float]]:
    if not isinstance(raw, dict):
        raise rd.fail("planner_params", f"must be a table (got {_type_name(raw)})")
    out: dict[str, dict[str, float]] = {}
    for planner, params in raw.items():
        key = f"planner_params.{planner}"
        if not isinstance(params, dict):
            raise rd.fail(key, f"must be a table of name = number (got {_type_name(params)})")
        out[planner] = {p: rd.number(v, f"{key}.{p}") for p, v in params.items()}
    return out


def scenario_from_dict(data: Mapping[str, Any], source: str = "<scenario>",
                       text: str | None = None) -> Scenario:
    """Builds and validates a :class:`Scenario` from a parsed TOML dictionary.

    Raises:
        ScenarioError: unknown keys, wrong types, non-finite numbers or any rule of
            :func:`uvswarm.scenario_check.check_scenario`.
    """
    rd = _Reader(source, KeyLocator(text) if text is not None else None)
    rd.table(data, "", _TOP_KEYS)
    if "name" not in data:
        raise rd.fail("name", "missing required key 'name'")
    if "drones" not in data:
        raise rd.fail("drones", "missing required array of tables [[drones]]")
    kw: dict[str, Any] = {"name": rd.string(data["name"], "name"),
                          "drones": _read_list(rd, data, "drones", _read_drone),
                          "circles": _read_list(rd, data, "circles", _read_circle),
                          "polygons": _read_list(rd, data, "polygons", _read_polygon)}
    if "description" in data:
        kw["description"] = rd.string(data["description"], "description")
    if "predictor" in data:
        kw["predictor"] = rd.string(data["predictor"], "predictor")
        if kw["predictor"] not in PREDICTORS:
            raise rd.fail("predictor", f"unknown predictor {kw['predictor']!r}; known: "
                                       f"{', '.join(PREDICTORS)}")
    for n in _SIMPLE_TOP:
        if n in data:
            kw[n] = rd.number(data[n], n)
    for n, cls in (("fence", FenceSpec), ("limits", LimitsSpec), ("comms", CommsSpec)):
        if n in data:
            kw[n] = _read_floats(rd, data[n], n, cls)
    if "faults" in data:
        kw["faults"] = _read_faults(rd, data["faults"])
    if "planner_params" in data:
        kw["planner_params"] = _read_planner_params(rd, data["planner_params"])
    if "bounds_m" in data:
        arr = rd.array(data["bounds_m"], "bounds_m")
        if len(arr) != 4:
            raise rd.fail("bounds_m", f"must be [xmin, ymin, xmax, ymax] (got {len(arr)} values)")
        kw["bounds_m"] = tuple(rd.number(v, f"bounds_m[{i}]") for i, v in enumerate(arr))
    scenario = Scenario(**kw)
    check_scenario(scenario, source=source, locate=rd.locator.line if rd.locator else None)
    return scenario


def validate_scenario(scenario: Scenario, source: str = "<scenario>") -> Scenario:
    """Checks a programmatically built scenario; returns it unchanged or raises ScenarioError."""
    check_scenario(scenario, source=source)
    return scenario


def parse_toml_text(text: str, source: str, error: type, nested_msg: str) -> dict:
    """tomllib.loads with user errors: a decode error as ``error`` carrying its line, too deep
    nesting (RecursionError) as ``error(f"invalid TOML: {nested_msg}")``. Shared by scenario
    and campaign-spec files."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        m = re.search(r"line (\d+)", str(exc))
        raise error(f"invalid TOML: {exc}", source=source,
                    line=int(m.group(1)) if m else None) from None
    except RecursionError:
        raise error(f"invalid TOML: {nested_msg}", source=source) from None


def loads_scenario(text: str, source: str = "<string>") -> Scenario:
    """Parses TOML text into a validated :class:`Scenario` (a leading UTF-8 byte-order mark,
    as some editors write, is accepted)."""
    if text.startswith("\ufeff"):
        text = text[1:]
    data = parse_toml_text(text, source, ScenarioError,
                           "arrays or inline tables nested too deeply (a scenario needs at most "
                           "3 levels)")
    try:
        return scenario_from_dict(data, source=source, text=text)
    except RecursionError:
        raise ScenarioError("values nested too deeply (a scenario needs at most 3 levels)",
                            source=source) from None


def load_scenario(path: PathLike) -> Scenario:
    """Reads and validates a scenario TOML file."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise ScenarioError(f"cannot read scenario file: {exc.strerror}", source=str(p)) from None
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"not UTF-8 text: {exc}", source=str(p)) from None
    return loads_scenario(text, source=str(p))


# ---------------------------------------------------------------------------------------------
# Writer (tomllib reads only). Floats use repr(), which round-trips exactly.
# ---------------------------------------------------------------------------------------------
_BARE = re.compile(r"^[A-Za-z0-9_\-]+$")


def _key(k: str) -> str:
    return k if _BARE.match(k) else json.dumps(k)


def _val(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ValueError(f"cannot write non-finite number {v!r} to a scenario file")
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, (tuple, list)):
        return "[" + ", ".join(_val(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


def _flat_table(obj: Any) -> list[str]:
    return [f"{f.name} = {_val(getattr(obj, f.name))}" for f in fields(obj)]


def dumps_scenario(sc: Scenario) -> str:
    """Serialises a scenario to TOML text that :func:`loads_scenario` reads back equal."""
    out: list[str] = [f"name = {_val(sc.name)}"]
    if sc.description:
        out.append(f"description = {_val(sc.description)}")
    out += [f"{n} = {_val(float(getattr(sc, n)))}" for n in _SIMPLE_TOP]
    if sc.bounds_m is not None:
        out.append(f"bounds_m = {_val(tuple(float(b) for b in sc.bounds_m))}")
    if sc.predictor is not None:
        out.append(f"predictor = {_val(sc.predictor)}")
    for n in ("fence", "limits", "comms", "faults"):
        out += ["", f"[{n}]", *_flat_table(getattr(sc, n))]
    for planner, params in sc.planner_params.items():
        out += ["", f"[planner_params.{_key(planner)}]"]
        out += [f"{_key(k)} = {_val(float(v))}" for k, v in params.items()]
    for d in sc.drones:
        out += ["", "[[drones]]", *_flat_table(d)]
    for c in sc.circles:
        out += ["", "[[circles]]", *_flat_table(c)]
    for p in sc.polygons:
        out += ["", "[[polygons]]", f"vertices_m = {_val(p.vertices_m)}"]
    return "\n".join(out) + "\n"


def save_scenario(sc: Scenario, path: PathLike) -> Path:
    """Writes a scenario TOML file; returns its path."""
    p = Path(path)
    p.write_text(dumps_scenario(sc), encoding="utf-8")
    return p
