"""The blind drone (issue 12, docs/algorithm.md §7b): a drone whose own UV ranging receiver
failed (``transceiver_fault = "no_ranging"``, known to it from its self-test) holds by default:
it flies the braking manoeuvre β of §5.7 (straight, −|a_min|·dt per period) to rest and stays.
Oracles: the closed-form β (speed trace, stopping distance, heading), zero contacts in the
overtaking built-in (where flying on messages alone collides, since the overtaken drone never
broadcasts) and when cooperative drones converge on the blind drone from every side."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from uvswarm import _core, builtins
from uvswarm.scenario import DroneSpec, FaultsSpec, Scenario
from uvswarm.scenario_check import ScenarioError, check_scenario
from uvswarm.scenario_io import dumps_scenario, loads_scenario
from uvswarm.simulate import scenario_config

COLLISION = 3
EMERGENCY_STOP = 2


def run(sc, seed, **kw):
    return _core.run_simulation(scenario_config(sc, "uavf", seed, **kw))


def blind(sc, k=0):
    drones = list(sc.drones)
    drones[k] = dataclasses.replace(drones[k], transceiver_fault="no_ranging")
    return dataclasses.replace(sc, drones=tuple(drones))


def collisions(raw) -> int:
    return int(np.sum(raw["event_kind"] == COLLISION))


def track(raw, k):
    return raw["p_m"][:, k], raw["v_mps"][:, k], raw["heading_rad"][:, k]


def beta_speeds(v0, a_min, dt, steps):
    """§5.7's braking manoeuvre, independently: v_{j+1} = max(0, v_j + a_min dt)."""
    out = [v0]
    for _ in range(steps - 1):
        out.append(max(0.0, out[-1] + a_min * dt))
    return np.array(out)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_overtaking_blind_drone_holds_without_contact(seed) -> None:
    """Drone 0 cannot range the slower non-cooperative drone ahead, which never broadcasts:
    it holds at its start instead of flying into it (3 of 3 seeds collided at 0.7 v_max)."""
    sc = dataclasses.replace(blind(builtins.get("overtaking")), t_max_s=30.0)
    raw = run(sc, seed)
    assert collisions(raw) == 0
    p, v, _ = track(raw, 0)
    assert v[-1] == 0.0
    assert np.linalg.norm(p[-1] - p[0]) <= 1e-9 + sc.drones[0].speed_mps ** 2 / 12.0 + 0.1 * 10
    status = raw["status"][:-1, 0]
    assert np.all(status == EMERGENCY_STOP)


def test_overtaking_on_messages_alone_collides() -> None:
    """The oracle of the test above can fail: under the "messages" policy (the behaviour before
    the hold) the blind drone has no measurement of the non-cooperative drone and hits it."""
    sc = dataclasses.replace(blind(builtins.get("overtaking")), t_max_s=30.0,
                             faults=FaultsSpec(blind_policy="messages"))
    assert all(collisions(run(sc, s)) > 0 for s in (0, 1, 2))  # measured 3 of 3


def test_hold_is_the_braking_manoeuvre() -> None:
    """In flight at 8 m/s when the run starts blind: speed falls by |a_min| dt per period to rest
    (closed form), the heading does not change, the path is the straight β of §5.7."""
    d = DroneSpec(id=0, start_m=(0.0, 0.0), goal_m=(200.0, 0.0), heading_rad=0.3,
                  speed_mps=8.0, transceiver_fault="no_ranging")
    sc = Scenario(name="blind_brake", drones=(d,), t_max_s=5.0, bounds_m=(-50, -50, 250, 50))
    raw = run(sc, 0)
    p, v, h = track(raw, 0)
    lim, dt = sc.limits, sc.dt_s
    want = beta_speeds(8.0, lim.a_min_mps2, dt, len(v))
    np.testing.assert_allclose(v, want, atol=1e-12)
    np.testing.assert_allclose(h, 0.3, atol=1e-12)
    travelled = np.linalg.norm(p[-1] - p[0])
    assert travelled == pytest.approx(dt * want[1:].sum(), rel=1e-9)
    assert travelled <= 8.0 ** 2 / (2 * abs(lim.a_min_mps2)) + 8.0 * dt
    assert not raw["all_arrived"]


def _converging(n, r_m, hold_m) -> Scenario:
    """A blind drone flying east at 6 m/s (stops near hold_m) and n cooperative drones on a
    circle of radius r_m around hold_m, each aimed through it to the far side."""
    blind_drone = DroneSpec(id=0, start_m=(0.0, 0.0), goal_m=(150.0, 0.0), heading_rad=0.0,
                            speed_mps=6.0, transceiver_fault="no_ranging")
    drones = [blind_drone]
    for k in range(n):
        a = 2 * math.pi * (k + 0.5) / n
        s = (hold_m[0] + r_m * math.cos(a), hold_m[1] + r_m * math.sin(a))
        g = (hold_m[0] - r_m * math.cos(a), hold_m[1] - r_m * math.sin(a))
        drones.append(DroneSpec(id=k + 1, start_m=s, goal_m=g,
                                heading_rad=math.atan2(g[1] - s[1], g[0] - s[0])))
    pad = r_m + 20.0
    return Scenario(name="blind_converging", drones=tuple(drones), t_max_s=60.0,
                    bounds_m=(hold_m[0] - pad, hold_m[1] - pad, hold_m[0] + pad, hold_m[1] + pad))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_cooperative_drones_avoid_the_blind_drone(seed) -> None:
    """Six cooperative drones converge on the point where the blind drone comes to rest (its β
    from 6 m/s ends 3.3 m on): they range it and read its messages, so they avoid it."""
    stop_x = 0.1 * beta_speeds(6.0, -6.0, 0.1, 20)[1:].sum()
    sc = _converging(6, 45.0, (stop_x, 0.0))
    raw = run(sc, seed)
    assert collisions(raw) == 0
    arrived = np.asarray(raw["arrived_s"])
    assert np.isnan(arrived[0]) and np.all(np.isfinite(arrived[1:]))
    p, v, _ = track(raw, 0)
    assert v[-1] == 0.0 and np.linalg.norm(p[-1] - (stop_x, 0.0)) < 1e-6


def test_blind_policy_validated_and_round_trips() -> None:
    sc = dataclasses.replace(builtins.get("overtaking"), faults=FaultsSpec(blind_policy="land"))
    with pytest.raises(ScenarioError, match="faults.blind_policy"):
        check_scenario(sc)
    cfg = scenario_config(builtins.get("overtaking"), "uavf", 0)
    cfg["faults"]["blind_policy"] = "land"
    with pytest.raises(ValueError, match="blind_policy.*hold, messages"):
        _core.run_simulation(cfg)
    ok = dataclasses.replace(sc, faults=FaultsSpec(blind_policy="messages"))
    assert loads_scenario(dumps_scenario(ok)).faults.blind_policy == "messages"
    with pytest.raises(ScenarioError, match="faults.blind_policy"):
        loads_scenario(dumps_scenario(ok).replace('"messages"', "3"))
