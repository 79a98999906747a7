"""The optional extras of a plain ``pip install uvswarm``: whether each is importable, and the
one-line note a command prints when it does its job without one (never an internal error).

A plain install (numpy only) runs every core command: ``run`` and ``reproduce`` write their
results and tables and skip the figures, ``campaign`` runs on processes, progress falls back
to log lines, ``replay`` needs nothing. Only ``plot`` (figures are its job) and an explicit
``--backend dask`` stop, with exit code 2 and the install command.
"""

from __future__ import annotations

import importlib

#: extra name -> (module imported, what installing the extra adds).
EXTRAS: dict[str, tuple[str, str]] = {
    "plot": ("matplotlib", "PNG figures (trajectories, separation, UKF error) and GIF replays"),
    "progress": ("tqdm", "progress bars"),
    "campaign": ("dask.distributed", "the dask backend (local or remote clusters)"),
}


def have(extra: str) -> bool:
    """True when the extra's module imports (any ImportError, e.g. a broken install, is no)."""
    module = EXTRAS[extra][0]
    try:
        importlib.import_module(module)
        if extra == "plot":
            importlib.import_module("PIL")
    except ImportError:
        return False
    return True


def missing_note(extra: str, skipped: str) -> str:
    """"note: <skipped> skipped: <module> is not installed; pip install 'uvswarm[extra]' adds
    <what>"."""
    module, adds = EXTRAS[extra]
    return (f"note: {skipped} skipped: {module} is not installed; "
            f"pip install 'uvswarm[{extra}]' adds {adds}")
