"""Report tables, claim checks, JSON, figures and the .npz round trip on synthetic runs."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from PIL import Image
from test_metrics_synth import demo_result, fake_simulate
from uvswarm import builtins, plots
from uvswarm.metrics import compute_metrics
from uvswarm.report import (
    SEED_RESULTS,
    aggregate,
    check_claims,
    improvements,
    pct,
    render_markdown,
    write_report,
)
from uvswarm.resultio import load_npz, save_npz

PLANNERS = ("vfh_plus", "vfh_star", "uavf")


@pytest.fixture(scope="module")
def s1_metrics():
    sc = builtins.get("scenario1")
    return [compute_metrics(fake_simulate(sc, p, s)) for p in PLANNERS for s in (0, 1, 2)]


def test_aggregate_means_and_counts(s1_metrics):
    rows = aggregate(s1_metrics)
    assert [r["planner"] for r in rows] == list(PLANNERS)
    for r in rows:
        runs = [m for m in s1_metrics if m.planner == r["planner"]]
        lengths = [m.total_path_length_m for m in runs]
        assert r["n_runs"] == 3 and r["seeds"] == [0, 1, 2]
        assert r["total_path_length_m"]["mean"] == pytest.approx(np.mean(lengths))
        assert r["total_path_length_m"]["std"] == pytest.approx(np.std(lengths, ddof=1))
        assert r["makespan_s"]["mean"] == pytest.approx(np.mean([m.makespan_s for m in runs]))
        assert r["collisions"] == sum(m.collisions for m in runs)


def test_improvements_from_our_runs_and_seed_inconsistency(s1_metrics):
    rows = aggregate(s1_metrics)
    imp = improvements(rows)["scenario1"]
    u = [m.makespan_s for m in s1_metrics if m.planner == "uavf"]
    s = [m.makespan_s for m in s1_metrics if m.planner == "vfh_star"]
    assert imp["time_pct"] == pytest.approx(100 * (np.mean(u) - np.mean(s)) / np.mean(s))
    assert imp["seed_stated_length_pct"] == -3.02
    assert imp["seed_implied_length_pct"] == pytest.approx(100 * (398 - 570) / 570)
    assert imp["seed_implied_time_pct"] == pytest.approx(-18.83, abs=0.01)
    assert math.isnan(pct(1.0, 0.0))


def test_claims_reflect_the_runs(s1_metrics):
    claims = {c["claim"]: c for c in check_claims(aggregate(s1_metrics))}
    # the fake flies straight through the crossing: collisions, so the claim must fail
    assert not claims["every planner is collision-free"]["holds"]
    assert claims["UAVF makespan (total travel time) below VFH*'s"]["holds"]      # 10 vs 8 m/s
    assert not claims["UAVF total path length below VFH*'s"]["holds"]            # both straight
    assert claims["VFH+ least smooth (largest heading-change integral)"]["holds"]  # wiggle
    rows = aggregate(s1_metrics)
    for f, what in (("jerk_rms_mps3", "jerk RMS"), ("turn_rate_rms_radps", "turn-rate RMS")):
        means = {r["planner"]: r[f]["mean"] for r in rows}
        c = claims[f"UAVF smoothest: lowest {what} of all planners"]
        assert c["holds"] == (min(means, key=means.get) == "uavf"), (means, c)


def test_markdown_has_seed_columns_ours_and_verdicts(s1_metrics):
    md = render_markdown(aggregate(s1_metrics), {"seeds": 3})
    assert "| VFH+ |" in md and "| 529 |" in md and "| 31.45 |" in md and "| 398 |" in md
    assert "−3.02" in md or "-3.02" in md
    assert "-3.02 % of 570 m is 553 m" in md
    assert "**does not hold**" in md and "*seed* UKF" in md
    assert "| Relative distance [m] | 2.00 ± 0.00 | *3.07* |" in md  # fake UAVF err_dist = 2
    # the seed claims point to where they are checked beyond the seed scenarios, once
    claims_at = md.index("## Seed claims checked against our runs")
    assert md.count("--spec fair") == 1 and md.index("--spec fair") > claims_at


def test_write_report_strict_json(tmp_path, s1_metrics):
    files = write_report(tmp_path, s1_metrics, {"seeds": 3}, extra={"errors": []})
    doc = json.loads(files["json"].read_text())
    assert len(doc["runs"]) == 9 and doc["errors"] == []
    assert {(r["scenario"], r["planner"]) for r in doc["seed_reference"]["results"]} == set(
        SEED_RESULTS)
    json.loads(files["json"].read_text(), parse_constant=lambda c: pytest.fail(c))
    assert files["table"].read_text().startswith("# uvswarm reproduction")


def _is_real_image(path, min_colors=20):
    im = Image.open(path).convert("RGB")
    arr = np.asarray(im)
    return im.size[0] > 200 and im.size[1] > 150 and len(np.unique(arr.reshape(-1, 3),
                                                                    axis=0)) >= min_colors


def test_plots_write_real_pngs(tmp_path):
    rs = [demo_result(p) for p in PLANNERS]
    for f in (plots.plot_trajectories(rs, tmp_path / "t.png"),
              plots.plot_separation(rs, tmp_path / "s.png"),
              plots.plot_prediction_error(rs, tmp_path / "u.png")):
        assert f.stat().st_size > 10_000 and _is_real_image(f)


def test_trajectory_plot_draws_obstacles(tmp_path):
    sc = builtins.get("scenario2")
    f = plots.plot_trajectories([fake_simulate(sc, "uavf")], tmp_path / "s2.png",
                                instant_s=12.0)
    arr = np.asarray(Image.open(f).convert("RGB")).astype(int)
    grey = (np.abs(arr - 140).max(axis=2) < 8)   # obstacle face colour 0.55 -> 140
    assert grey.sum() > 200


def test_gif_replay_is_small_and_animated(tmp_path):
    f = plots.animate_run(demo_result(), tmp_path / "a.gif", max_frames=6, dpi=40)
    im = Image.open(f)
    assert im.n_frames == 6 and 0 < f.stat().st_size < 3_000_000


def test_plot_input_errors(tmp_path):
    with pytest.raises(ValueError, match="at least one result"):
        plots.plot_trajectories([], tmp_path / "x.png")


def test_npz_round_trip(tmp_path):
    r = fake_simulate(builtins.get("scenario2"), "vfh_star", 3)
    back = load_npz(save_npz(r, tmp_path / "r.npz"))
    assert back.scenario == r.scenario and back.planner == "vfh_star" and back.seed == 3
    for f in ("t_s", "p_m", "active", "arrived_s", "plan_time_us", "pred_err", "ids"):
        assert np.array_equal(getattr(back, f), getattr(r, f), equal_nan=f != "active")
    assert back.events == r.events
    assert compute_metrics(back).to_dict() == compute_metrics(r).to_dict()


def test_npz_rejects_foreign_files(tmp_path):
    np.savez(tmp_path / "x.npz", a=np.zeros(3))
    with pytest.raises(ValueError, match="not a uvswarm result"):
        load_npz(tmp_path / "x.npz")
    (tmp_path / "y.npz").write_text("hello")
    with pytest.raises(ValueError, match="not a readable .npz"):
        load_npz(tmp_path / "y.npz")


def test_table_defines_near_miss_and_plan_time(s1_metrics):
    md = render_markdown(aggregate(s1_metrics), {"seeds": 3})
    head = md[:md.index("| Planner |")]  # defined before the first table
    assert "*near miss*" in head and "safety margin" in head and "below 0" in head
    assert "thread CPU time" in head
