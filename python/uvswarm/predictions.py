"""The neighbour predictions the planners planned against (opt-in, issue 11).

``simulate(..., record_predictions_every=k)`` makes the C++ simulator keep, at every k-th
control step, for each cooperative observer and each neighbour in the list its planner
receives, ``record_predictions_samples`` samples (default 7, always including offset 0 and the
full horizon) of the predicted trajectory: the mean position and its 2x2 covariance
(cpp/include/uvswarm/prediction_log.hpp). The arrays are those the planner used, whatever the
predictor (ca, ct, imm or intent). Memory: 16 + 48 S bytes per row, capped by
``record_predictions_max_mb`` (default 256 MiB); when the cap is reached recording stops,
``truncated_at_s`` holds the time of the first dropped step and :func:`uvswarm.simulate`
warns. docs/algorithm.md, section "Recorded predictions".
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, Mapping

import numpy as np

#: Python keyword (and C++ config key) -> field of PredictionLogParams.
OPTION_KEYS = ("record_predictions_every", "record_predictions_samples",
               "record_predictions_max_mb")

_FIELDS = ("offset_s", "t_s", "observer", "target", "mean_m", "cov_m2")
_PREFIX = "predictions__"


def bytes_per_row(samples: int) -> int:
    """Memory of one recorded row [B] (the C++ record; numpy holds the same doubles)."""
    return 16 + 48 * int(samples)


@dataclass
class PredictedTrajectories:
    """R rows of S samples each (rows ordered by time, then observer id, then target id).

    Attributes:
        every_steps: recording period [control steps].
        offset_s: (S,) time of each sample after the row's ``t_s`` [s]; 0 first, the
            prediction horizon last.
        t_s: (R,) time the prediction was made (the decision instant) [s].
        observer: (R,) id of the predicting drone.
        target: (R,) id of the predicted neighbour.
        mean_m: (R, S, 2) predicted positions at ``t_s + offset_s`` [m].
        cov_m2: (R, S, 2, 2) their covariances [m²] (zero when the predictor gives none).
        truncated_at_s: time of the first step not recorded because the memory cap was
            reached; NaN when the record is complete.
    """

    every_steps: int
    offset_s: np.ndarray
    t_s: np.ndarray
    observer: np.ndarray
    target: np.ndarray
    mean_m: np.ndarray
    cov_m2: np.ndarray
    truncated_at_s: float = float("nan")

    @property
    def n_rows(self) -> int:
        return int(self.t_s.shape[0])

    @property
    def truncated(self) -> bool:
        return bool(np.isfinite(self.truncated_at_s))

    def sigma_m(self) -> np.ndarray:
        """(R, S) 1-σ radius of the largest covariance eigenvalue [m] (closed form)."""
        c = self.cov_m2
        a, d = c[..., 0, 0], c[..., 1, 1]
        b = 0.5 * (c[..., 0, 1] + c[..., 1, 0])
        lmax = 0.5 * (a + d) + np.sqrt(0.25 * (a - d) ** 2 + b * b)
        return np.sqrt(np.maximum(lmax, 0.0))

    def rows_at(self, t_s: float, observer: int | None = None) -> np.ndarray:
        """Indices of the rows of the latest recorded step at or before ``t_s`` (of one
        observer when given); empty before the first record."""
        if self.n_rows == 0:
            return np.zeros(0, dtype=np.int64)
        times = np.unique(self.t_s)
        k = int(np.searchsorted(times, t_s + 1e-9, side="right")) - 1
        if k < 0:
            return np.zeros(0, dtype=np.int64)
        mask = self.t_s == times[k]
        if observer is not None:
            mask &= self.observer == observer
        return np.flatnonzero(mask)

    # ------------------------------------------------------------------ io
    def to_arrays(self) -> Dict[str, np.ndarray]:
        """Flat ``predictions__*`` arrays for an .npz (inverse: :meth:`from_arrays`)."""
        out = {_PREFIX + f: np.asarray(getattr(self, f)) for f in _FIELDS}
        out[_PREFIX + "every_steps"] = np.int64(self.every_steps)
        out[_PREFIX + "truncated_at_s"] = np.float64(self.truncated_at_s)
        return out

    @classmethod
    def from_arrays(cls, z: Mapping[str, Any]) -> "PredictedTrajectories | None":
        """From :meth:`to_arrays` output or an open .npz; None when the file has none (runs
        saved before predictions were recorded, or recorded without them)."""
        names = set(getattr(z, "files", None) or z.keys())
        if _PREFIX + "t_s" not in names:
            return None
        return cls.from_raw({f: z[_PREFIX + f] for f in (*_FIELDS, "every_steps",
                                                          "truncated_at_s")})

    @classmethod
    def from_raw(cls, raw: Mapping[str, Any]) -> "PredictedTrajectories":
        """From the C++ ``run_simulation`` dict ``raw["predictions"]`` (shapes checked)."""
        p = cls(
            every_steps=int(raw["every_steps"]),
            offset_s=np.asarray(raw["offset_s"], dtype=float).reshape(-1),
            t_s=np.asarray(raw["t_s"], dtype=float).reshape(-1),
            observer=np.asarray(raw["observer"], dtype=np.int64).reshape(-1),
            target=np.asarray(raw["target"], dtype=np.int64).reshape(-1),
            mean_m=np.asarray(raw["mean_m"], dtype=float),
            cov_m2=np.asarray(raw["cov_m2"], dtype=float),
            truncated_at_s=float(raw["truncated_at_s"]),
        )
        R, S = p.t_s.size, p.offset_s.size
        for name, shape in (("observer", (R,)), ("target", (R,)), ("mean_m", (R, S, 2)),
                            ("cov_m2", (R, S, 2, 2))):
            got = getattr(p, name).shape
            if got != shape:
                raise ValueError(f"predictions.{name} has shape {got}, expected {shape}")
        return p


# ---------------------------------------------------------------------- CLI rule
#: ``uvswarm run`` records predictions by default for swarms of at most this many drones.
AUTO_MAX_DRONES = 50
#: Worst-case rows the automatic period allows: every drone tracking every other over the
#: whole run (≈ 70 MiB at 7 samples; real runs hold far fewer, as tracks end at R3).
AUTO_BUDGET_ROWS = 200_000


def auto_options(n_drones: int, t_max_s: float, dt_s: float, horizon_s: float,
                 every: int | None = None) -> Dict[str, Any]:
    """The ``simulate()`` options ``uvswarm run`` uses to record predictions: the period
    ``every`` [steps] when given, else the smallest one keeping the worst case
    steps / every x N (N - 1) rows within :data:`AUTO_BUDGET_ROWS`; 7 samples (fewer when
    the horizon has fewer)."""
    steps = math.ceil(t_max_s / dt_s - 1e-9) + 1
    if every is None:
        every = max(1, math.ceil(steps * n_drones * max(0, n_drones - 1) / AUTO_BUDGET_ROWS))
    samples = min(7, int(round(horizon_s / dt_s)) + 1)
    return {"record_predictions_every": int(every), "record_predictions_samples": samples}


def rerecord(result: Any, every: int | None = None) -> tuple[Any, str]:
    """``result`` with its predictions, re-simulating the run when it has none: the simulator
    is deterministic in (scenario, planner, seed, options) and recording does not change a
    run, so the re-run must reproduce the saved trajectories bit for bit; if it does not (a
    run saved by another version, or not by the simulator) the result is returned unchanged.
    Returns (result, what was done)."""
    import dataclasses
    import warnings

    from .simulate import simulate

    if getattr(result, "predictions", None) is not None:
        return result, "predictions recorded in the run"
    sc = result.scenario
    opts = dict(getattr(result, "options", {}) or {})
    opts.update(auto_options(len(sc.drones), sc.t_max_s, sc.dt_s, sc.horizon_s, every))
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            again = simulate(sc, planner=str(result.planner), seed=int(result.seed), **opts)
    except (ValueError, TypeError) as exc:
        return result, f"not re-simulated ({exc})"
    if getattr(again, "predictions", None) is None:
        return result, "the simulator recorded no predictions"
    same = (np.shape(again.p_m) == np.shape(result.p_m)
            and np.array_equal(again.p_m, np.asarray(result.p_m), equal_nan=True))
    if not same:
        return result, ("re-simulating did not reproduce the saved trajectories (saved by "
                        "another version, or not by the simulator): no predictions drawn")
    note = f"re-simulated with predictions every {opts['record_predictions_every']} step(s)"
    if caught:
        note += f" ({caught[0].message})"
    if dataclasses.is_dataclass(result):
        return dataclasses.replace(result, predictions=again.predictions), note
    result.predictions = again.predictions
    return result, note
