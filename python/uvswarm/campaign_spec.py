"""Safety-campaign spec files: which encounter families, how many, which fault settings.

A spec is TOML (shipped examples: ``python/uvswarm/campaigns/safety.toml`` for the full
campaign of issue 9 and ``safety_small.toml`` for the test suite's version)::

    name = "safety"               # label of the campaign
    seed = 0                      # campaign seed: encounter k of a family is fixed by it
    planners = ["uavf", "orca"]   # optional; default: every planner of the core's registry

    [[faults]]                    # one or more link settings; every encounter runs in each
    name = "nominal"              # loss_prob = 0, latency_s = 0, default sensing noise
    [[faults]]
    name = "loss20_lat200ms"
    loss_prob = 0.2
    latency_s = 0.2

    [families.crossing]           # a family of uvswarm.encounters with its count
    count = 300
    angle_deg = [30, 150]         # any generator parameter (uvswarm.encounters.FAMILY_PARAMS)

Every problem raises :class:`SpecError` (a ScenarioError, so the CLI answers exit 2) naming
the file, the key path (``families.crossing.angle_dg``) and, when found, the line.
"""

from __future__ import annotations

import math
import re
import zlib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from .encounters import FAMILIES, EncounterError, resolve_params
from .scenario_check import ScenarioError, known_planners
from .scenario_io import KeyLocator, parse_toml_text

__all__ = ["BUILTIN_SPECS", "CampaignSpec", "FaultSetting", "SpecError", "load_spec",
           "loads_spec", "safety_tasks"]

BUILTIN_SPECS = ("safety", "safety_small", "safety_medium", "fair")
_TOP = ("name", "description", "seed", "planners", "faults", "families")
_FAULT = ("name", "loss_prob", "latency_s")
#: Latency bound: above the tracker's message-age window (0.5 s) every message is dropped.
MAX_LATENCY_S = 0.5
MAX_COUNT = 1_000_000
_NAME = re.compile(r"^[A-Za-z0-9_.-]{1,64}$")


class SpecError(ScenarioError):
    """Invalid campaign spec (``file:line: key: message``)."""


@dataclass(frozen=True)
class FaultSetting:
    """A link setting every encounter is run under (plus the default sensing noise)."""

    name: str
    loss_prob: float = 0.0
    latency_s: float = 0.0


@dataclass(frozen=True)
class CampaignSpec:
    name: str
    seed: int
    planners: tuple[str, ...]
    faults: tuple[FaultSetting, ...]
    #: family -> (count, validated generator parameters)
    families: dict[str, tuple[int, dict[str, Any]]] = field(default_factory=dict)
    description: str = ""
    source: str = "<spec>"

    @property
    def n_encounters(self) -> int:
        """Encounters per fault setting."""
        return sum(c for c, _ in self.families.values())

    @property
    def n_tasks(self) -> int:
        return self.n_encounters * len(self.faults) * len(self.planners)


class _Rd:
    def __init__(self, source: str, text: str | None) -> None:
        self.source, self.loc = source, KeyLocator(text) if text else None

    def fail(self, key: str, msg: str) -> SpecError:
        return SpecError(msg, source=self.source, key=key,
                         line=self.loc.line(key) if self.loc else None)

    def table(self, raw: Any, key: str, allowed: tuple[str, ...] | None) -> dict[str, Any]:
        if not isinstance(raw, dict):
            raise self.fail(key, f"must be a table (got {type(raw).__name__})")
        if allowed is not None:
            for k in raw:
                if k not in allowed:
                    where = f"{key}.{k}" if key else k
                    raise self.fail(where, f"unknown key {k!r}; allowed keys: "
                                    f"{', '.join(allowed)}")
        return raw

    def number(self, raw: Any, key: str, lo: float, hi: float, hi_open: bool = False) -> float:
        if isinstance(raw, bool) or not isinstance(raw, (int, float)) or not math.isfinite(raw):
            raise self.fail(key, f"must be a finite number (got {raw!r})")
        if raw < lo or raw > hi or (hi_open and raw >= hi):
            raise self.fail(key, f"must be in [{lo:g}, {hi:g}{')' if hi_open else ']'} "
                            f"(got {raw!r})")
        return float(raw)

    def integer(self, raw: Any, key: str, lo: int, hi: int) -> int:
        if isinstance(raw, bool) or not isinstance(raw, int) or not lo <= raw <= hi:
            raise self.fail(key, f"must be an integer in [{lo}, {hi}] (got {raw!r})")
        return int(raw)

    def name(self, raw: Any, key: str) -> str:
        if not isinstance(raw, str) or not _NAME.match(raw):
            raise self.fail(key, f"must be 1-64 characters of letters, digits, '_', '-', '.' "
                            f"(got {raw!r})")
        return raw


def _faults(rd: _Rd, raw: Any) -> tuple[FaultSetting, ...]:
    if raw is None:
        return (FaultSetting("nominal"),)
    if not isinstance(raw, list) or not raw:
        raise rd.fail("faults", "must be a non-empty array of tables ([[faults]])")
    out, seen = [], set()
    for k, item in enumerate(raw):
        key = f"faults[{k}]"
        tab = rd.table(item, key, _FAULT)
        if "name" not in tab:
            raise rd.fail(f"{key}.name", "missing required key 'name'")
        name = rd.name(tab["name"], f"{key}.name")
        if name in seen:
            raise rd.fail(f"{key}.name", f"duplicate fault setting name {name!r}")
        seen.add(name)
        out.append(FaultSetting(
            name, rd.number(tab.get("loss_prob", 0.0), f"{key}.loss_prob", 0.0, 1.0, True),
            rd.number(tab.get("latency_s", 0.0), f"{key}.latency_s", 0.0, MAX_LATENCY_S)))
    return tuple(out)


def _planners(rd: _Rd, raw: Any) -> tuple[str, ...]:
    known = known_planners()
    if raw is None:
        return tuple(known)
    if not isinstance(raw, list) or not raw:
        raise rd.fail("planners", "must be a non-empty array of planner names")
    for k, p in enumerate(raw):
        if p not in known:
            raise rd.fail(f"planners[{k}]", f"unknown planner {p!r}; known: {', '.join(known)}")
    if len(set(raw)) != len(raw):
        raise rd.fail("planners", "lists a planner twice")
    return tuple(raw)


def _families(rd: _Rd, raw: Any) -> dict[str, tuple[int, dict[str, Any]]]:
    tab = rd.table(raw, "families", FAMILIES)
    if not tab:
        raise rd.fail("families", "needs at least one family table ([families.<name>])")
    out = {}
    for fam, body in tab.items():
        key = f"families.{fam}"
        body = dict(rd.table(body, key, None))
        if "count" not in body:
            raise rd.fail(f"{key}.count", "missing required key 'count'")
        count = rd.integer(body.pop("count"), f"{key}.count", 0, MAX_COUNT)
        try:
            params = resolve_params(fam, body, where=key)
        except EncounterError as exc:
            text = str(exc)
            raise rd.fail(text.split(":", 1)[0], text.split(": ", 1)[-1]) from None
        out[fam] = (count, params)
    if not any(c for c, _ in out.values()):
        raise rd.fail("families", "every family has count = 0: nothing to run")
    return out


def spec_from_dict(data: Any, source: str = "<spec>", text: str | None = None) -> CampaignSpec:
    rd = _Rd(source, text)
    tab = rd.table(data, "", _TOP)
    for req in ("families",):
        if req not in tab:
            raise rd.fail(req, f"missing required key {req!r}")
    name = rd.name(tab.get("name", "safety"), "name")
    desc = tab.get("description", "")
    if not isinstance(desc, str):
        raise rd.fail("description", f"must be a string (got {desc!r})")
    return CampaignSpec(name=name, seed=rd.integer(tab.get("seed", 0), "seed", 0, 2**63 - 1),
                        planners=_planners(rd, tab.get("planners")),
                        faults=_faults(rd, tab.get("faults")),
                        families=_families(rd, tab["families"]), description=desc,
                        source=source)


def loads_spec(text: str, source: str = "<spec>") -> CampaignSpec:
    """Parses and validates spec TOML text."""
    if text.startswith("\ufeff"):
        text = text[1:]
    data = parse_toml_text(text, source, SpecError, "nested too deeply")
    return spec_from_dict(data, source=source, text=text)


def load_spec(spec: str | Path) -> CampaignSpec:
    """A spec from a file path, or a built-in name (:data:`BUILTIN_SPECS`)."""
    if str(spec) in BUILTIN_SPECS:
        ref = resources.files("uvswarm").joinpath("campaigns", f"{spec}.toml")
        return loads_spec(ref.read_text(encoding="utf-8"), source=f"<builtin {spec}.toml>")
    p = Path(spec)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise SpecError(f"cannot read campaign spec: {exc.strerror or exc} (built-in specs: "
                        f"{', '.join(BUILTIN_SPECS)})", source=str(p)) from None
    except UnicodeDecodeError as exc:
        raise SpecError(f"not UTF-8 text: {exc}", source=str(p)) from None
    return loads_spec(text, source=str(p))


def encounter_sim_seed(family: str, index: int, seed: int) -> int:
    """Simulation seed (sensing noise, message loss) of one encounter: CRC-32 mix, stable."""
    return zlib.crc32(f"{family}/{index}/{seed}".encode()) + (seed % 2**31) * 2**32


def safety_tasks(spec: CampaignSpec, planners: tuple[str, ...] | None = None) -> list[Any]:
    """Every (fault, family, index, planner) task of the spec, encounters generated here
    (deterministic per (family, index, spec.seed); the same encounter for every planner and
    fault setting, so the comparison is paired). Order: encounter index, family, fault,
    planner."""
    from .campaign import Task
    from .encounters import generate

    planners = tuple(planners or spec.planners)
    tasks = []
    most = max(c for c, _ in spec.families.values())
    for i in range(most):  # index-major: a campaign run in parts covers every family early
        for fam, (count, params) in spec.families.items():
            if i >= count:
                continue
            sc = generate(fam, i, spec.seed, **params)
            sim_seed = encounter_sim_seed(fam, i, spec.seed)
            for f in spec.faults:
                opts = (("latency_s", f.latency_s), ("loss_prob", f.loss_prob),
                        ("record_prediction_errors", False))
                tags = (("family", fam), ("index", i), ("fault", f.name),
                        ("n_drones", len(sc.drones)))
                tasks += [Task(sc, pl, sim_seed, options=opts, tags=tags) for pl in planners]
    return tasks
