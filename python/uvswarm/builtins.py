"""Built-in scenarios by name: the seed's two encounters and standard swarm test cases.

``scenario1`` and ``scenario2`` are TOML files shipped in ``uvswarm/scenarios`` (their geometry
and why it was chosen is documented in the files and in docs/algorithm.md §7). The others are
generated here: ``head_on``, ``overtaking``, ``circle_swap_<N>`` (N = 4..128),
``formations_crossing`` and ``formation_obstacle_field``; and the seeded dense-swarm families of
:mod:`uvswarm.generators` by name: ``circle_swap_<N>_intruder_v<V>``, ``random_field_<N>_s<SEED>``
(``_c<K>``: with K random circles), ``four_way_<N>``, ``multi_lane_<L>x<N>``,
``crossing_<DEG>``. Generated swaps and families get t_max = 3 × straight-line time + 60 s.
"""

from __future__ import annotations

import dataclasses
import math
import re
from importlib import resources
from typing import Callable

from .scenario import CircleSpec, DroneSpec, PolygonSpec, Scenario
from .scenario_check import ScenarioError, check_scenario
from .scenario_io import loads_scenario
from . import generators
from .generators import circle_swap

__all__ = ["CIRCLE_SWAP_N_RANGE", "describe", "get", "names"]

#: Allowed N of ``circle_swap_<N>`` (inclusive).
CIRCLE_SWAP_N_RANGE: tuple[int, int] = (4, generators.CIRCLE_SWAP_N_MAX)
_TOML_NAMES = ("scenario1", "scenario2")
_SEED_PARAMS = {"uavf": {"mu1": 6.0, "mu2": 2.0, "mu3": 1.0, "mu4": 1.0}}


def _toward(start: tuple[float, float], goal: tuple[float, float]) -> float:
    return math.atan2(goal[1] - start[1], goal[0] - start[0])


def _drone(i: int, start, goal, **kw) -> DroneSpec:
    start = (float(start[0]), float(start[1]))
    goal = (float(goal[0]), float(goal[1]))
    kw.setdefault("heading_rad", _toward(start, goal))
    return DroneSpec(id=i, start_m=start, goal_m=goal, **kw)


def head_on() -> Scenario:
    """Two drones on one line flying at each other (exact symmetry: tests tie-breaking)."""
    return Scenario(
        name="head_on", description="Two drones head-on along the x axis, 200 m apart",
        drones=(_drone(0, (0, 0), (200, 0)), _drone(1, (200, 0), (0, 0))),
        bounds_m=(-40.0, -60.0, 240.0, 60.0), t_max_s=80.0)


def overtaking() -> Scenario:
    """A cooperative drone overtakes a slow non-cooperative intruder on the same line."""
    return Scenario(
        name="overtaking",
        description="Drone 0 overtakes a non-cooperative drone flying straight at 4 m/s",
        drones=(_drone(0, (0, 0), (300, 0)),
                _drone(1, (30, 0), (250, 0), speed_mps=4.0, cooperative=False)),
        bounds_m=(-40.0, -60.0, 340.0, 60.0), t_max_s=100.0)


def _wedge(n: int, spacing_m: float) -> list[tuple[float, float]]:
    """V formation offsets (along-track, cross-track) with the leader at the origin."""
    out = [(0.0, 0.0)]
    for k in range(1, n):
        rank = (k + 1) // 2
        side = 1.0 if k % 2 else -1.0
        out.append((-rank * spacing_m, side * rank * spacing_m))
    return out


def formations_crossing() -> Scenario:
    """Two 5-drone V formations crossing at right angles over the origin."""
    drones = []
    for k, (along, cross) in enumerate(_wedge(5, 8.0)):   # eastbound
        drones.append(_drone(k, (-120 + along, cross), (120 + along, cross)))
    for k, (along, cross) in enumerate(_wedge(5, 8.0)):   # northbound
        drones.append(_drone(5 + k, (cross, -120 + along), (cross, 120 + along)))
    return Scenario(name="formations_crossing",
                    description="Two 5-drone V formations crossing at 90 degrees",
                    drones=tuple(drones), bounds_m=(-180.0, -180.0, 180.0, 180.0),
                    t_max_s=90.0)


def formation_obstacle_field() -> Scenario:
    """A 2x3 formation flying east 260 m through circles and polygons."""
    drones = []
    for row in range(2):            # row 1 trails row 0 by 8 m, staggered by 5 m
        for col in range(3):
            y = 10.0 * (col - 1) + 5.0 * row - 2.5
            drones.append(_drone(3 * row + col, (-8.0 * row, y), (260.0, y)))
    circles = (CircleSpec((60.0, 4.0), 6.0), CircleSpec((95.0, -14.0), 5.0),
               CircleSpec((120.0, 12.0), 7.0), CircleSpec((170.0, -2.0), 6.0),
               CircleSpec((205.0, 18.0), 4.0))
    polygons = (PolygonSpec(((140.0, -30.0), (152.0, -30.0), (152.0, -8.0), (140.0, -8.0))),
                PolygonSpec(((220.0, -6.0), (234.0, -16.0), (236.0, 4.0))))
    return Scenario(name="formation_obstacle_field",
                    description="A 6-drone formation crossing a field of 7 static obstacles",
                    drones=tuple(drones), circles=circles, polygons=polygons,
                    bounds_m=(-40.0, -70.0, 300.0, 70.0), t_max_s=120.0,
                    planner_params=_SEED_PARAMS)


_GENERATED: dict[str, Callable[[], Scenario]] = {
    "head_on": head_on,
    "overtaking": overtaking,
    "formations_crossing": formations_crossing,
    "formation_obstacle_field": formation_obstacle_field,
}
_CIRCLE_SWAP = re.compile(r"^circle_swap_(\d+)$")
_NUM = r"(\d+(?:\.\d+)?)"
#: Parametrised families: name pattern -> builder from the match groups.
_FAMILIES: list[tuple[re.Pattern[str], Callable[..., Scenario]]] = [
    (re.compile(rf"^circle_swap_(\d+)_intruder_v{_NUM}$"),
     lambda n, v: generators.circle_swap_intruder(int(n), float(v))),
    (re.compile(r"^random_field_(\d+)_s(\d+)(?:_c(\d+))?$"),
     lambda n, s, c: generators.random_field(int(n), int(s), n_circles=int(c or 0))),
    (re.compile(r"^four_way_(\d+)$"), lambda n: generators.four_way_crossing(int(n))),
    (re.compile(r"^multi_lane_(\d+)x(\d+)$"),
     lambda a, b: generators.multi_lane_crossing(int(a), int(b))),
    (re.compile(rf"^crossing_{_NUM}$"),
     lambda a: generators.crossing_pair(float(a))),
]
#: Example names of the families (shown by names()).
_FAMILY_EXAMPLES = ("circle_swap_8_intruder_v10", "random_field_16_s0", "random_field_13_s1_c3",
                    "four_way_4", "multi_lane_3x3", "crossing_45")


def _load_toml(name: str) -> Scenario:
    ref = resources.files("uvswarm").joinpath("scenarios", f"{name}.toml")
    return loads_scenario(ref.read_text(encoding="utf-8"), source=f"<builtin {name}.toml>")


def names() -> list[str]:
    """Concrete built-in names (``circle_swap_<N>`` accepts any N in CIRCLE_SWAP_N_RANGE; the
    list shows N = 4, 8, 16, 32, 64, 128, and one example of each generated family)."""
    return [*_TOML_NAMES, *_GENERATED, *_FAMILY_EXAMPLES,
            *(f"circle_swap_{n}" for n in (4, 8, 16, 32, 64, 128))]


def get(name: str) -> Scenario:
    """Built-in scenario by name; raises ScenarioError (a ValueError) for unknown names."""
    if name in _TOML_NAMES:
        return _load_toml(name)
    sc: Scenario
    if name in _GENERATED:
        sc = _GENERATED[name]()
    else:
        m = _CIRCLE_SWAP.match(name)
        fam = next(((f, mm) for f, mm in ((f, p.match(name)) for p, f in _FAMILIES) if mm),
                   None)
        if fam is not None:
            sc = dataclasses.replace(fam[0](*fam[1].groups()), name=name)
            check_scenario(sc, source=f"<builtin {name}>")
            return sc
        if not m:
            raise ScenarioError(
                f"unknown built-in scenario {name!r}; known: {', '.join(names()[:-6])}, "
                f"circle_swap_<N> (N = {CIRCLE_SWAP_N_RANGE[0]}..{CIRCLE_SWAP_N_RANGE[1]})",
                source="<builtin>")
        sc = circle_swap(int(m.group(1)))
    check_scenario(sc, source=f"<builtin {name}>")
    return sc


def describe(name: str) -> str:
    """One-line description of a built-in."""
    return get(name).description
