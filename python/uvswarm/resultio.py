"""Saving and loading one run as ``.npz``.

A :class:`uvswarm.result.Result` is written with its own ``to_npz`` (the simulator's format,
scenario as JSON in ``meta_json``); other Result-like objects (e.g. synthetic runs) get this
module's format (arrays + the scenario as TOML + events as JSON). :func:`load_npz` reads both.
"""

from __future__ import annotations

import json
import zipfile
import zlib
from pathlib import Path
from typing import Any

import numpy as np

from .scenario_check import ScenarioError
from .scenario_io import dumps_scenario, loads_scenario

ARRAY_FIELDS = ("t_s", "p_m", "heading_rad", "v_mps", "omega_radps", "threat", "status",
                "plan_time_us", "active", "arrived_s", "radius_m", "goal_m", "ids", "pred_err",
                "pred_err_horizon")
FORMAT_VERSION = 1


def save_npz(result: Any, path: str | Path) -> Path:
    """Writes a compressed ``.npz`` with every Result field; returns the path."""
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    if callable(getattr(result, "to_npz", None)):
        result.to_npz(out)
        return out
    arrays = {f: np.asarray(getattr(result, f)) for f in ARRAY_FIELDS}
    if getattr(result, "predictions", None) is not None:
        arrays.update(result.predictions.to_arrays())
    np.savez_compressed(
        out, **arrays, format_version=np.int64(FORMAT_VERSION),
        scenario_toml=np.array(dumps_scenario(result.scenario)),
        planner=np.array(str(result.planner)), seed=np.int64(result.seed),
        wall_time_s=np.float64(getattr(result, "wall_time_s", np.nan)),
        events_json=np.array(json.dumps(list(result.events), default=float)))
    return out


#: What reading a damaged .npz raises (a truncated zip: BadZipFile, EOFError, zlib.error).
_READ_ERRORS = (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, zlib.error)


def load_npz(path: str | Path) -> Any:
    """Reads a file written by :func:`save_npz` back into a Result.

    Raises:
        ValueError: the file is not a uvswarm result (missing fields or wrong version), or it
            is damaged (e.g. truncated).
    """
    try:
        return _load_npz(Path(path))
    except ScenarioError:
        raise
    except _READ_ERRORS as exc:
        if isinstance(exc, ValueError) and str(exc).startswith(str(Path(path))):
            raise
        raise ValueError(f"{path}: not a readable uvswarm result, damaged or truncated "
                         f"({type(exc).__name__}: {exc})") from None


def _load_npz(p: Path) -> Any:
    try:
        z = np.load(p, allow_pickle=False)
    except (OSError, ValueError) as exc:
        raise ValueError(f"{p}: not a readable .npz file ({exc})") from None
    with z:
        if "meta_json" in z.files:
            from .result import Result

            z.close()
            try:
                return Result.from_npz(p)
            except (KeyError, ValueError) as exc:
                raise ValueError(f"{p}: not a readable uvswarm result ({exc})") from None
        missing = [f for f in (*ARRAY_FIELDS, "scenario_toml", "planner", "seed")
                   if f not in z.files]
        if missing:
            raise ValueError(f"{p}: not a uvswarm result (missing {', '.join(missing)})")
        version = int(z["format_version"]) if "format_version" in z.files else 0
        if version != FORMAT_VERSION:
            raise ValueError(f"{p}: result format version {version}, expected "
                             f"{FORMAT_VERSION}")
        kw: dict[str, Any] = {f: z[f] for f in ARRAY_FIELDS}
        kw["scenario"] = loads_scenario(str(z["scenario_toml"]), source=f"{p}:scenario_toml")
        kw["planner"] = str(z["planner"])
        kw["seed"] = int(z["seed"])
        kw["wall_time_s"] = float(z["wall_time_s"])
        kw["events"] = json.loads(str(z["events_json"]))
        from .predictions import PredictedTrajectories

        predictions = PredictedTrajectories.from_arrays(z)  # absent in older files: None
        if predictions is not None:
            kw["predictions"] = predictions
    try:
        from .result import Result
    except ImportError:  # the simulator front end not installed yet: a plain record
        from types import SimpleNamespace

        return SimpleNamespace(**kw)
    return Result(**kw)
