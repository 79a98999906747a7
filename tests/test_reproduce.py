"""`reproduce` end to end on the closed-form fake simulator: every output file, the table's
structure, and that a failed run aborts the reproduction instead of being averaged away."""

from __future__ import annotations

import json

import pytest
from PIL import Image
from test_metrics_synth import failing_simulate, fake_simulate
from uvswarm.reproduce import ReproduceError, reproduce


def test_reproduce_writes_everything(tmp_path):
    rep = reproduce(tmp_path, seeds=2, backend="processes", n_workers=2, gif_frames=12,
                    simulate_fn=fake_simulate, progress=False)
    names = sorted(p.name for p in tmp_path.iterdir())
    for sc in ("scenario1", "scenario2"):
        for kind in ("trajectories", "separation", "ukf"):
            assert f"{sc}_{kind}.png" in names
    assert "scenario2_uavf.gif" in names and "table.md" in names and "results.json" in names
    assert sorted(p.name for p in (tmp_path / "scenarios").iterdir()) == [
        "scenario1.toml", "scenario2.toml"]
    gif = tmp_path / "scenario2_uavf.gif"
    assert Image.open(gif).n_frames == 12 and gif.stat().st_size < 3_000_000
    doc = json.loads((tmp_path / "results.json").read_text())
    assert len(doc["runs"]) == 2 * 4 * 2 and len(rep["rows"]) == 8  # 2 scenarios, 4 planners
    assert rep["table_md"] == (tmp_path / "table.md").read_text()
    assert "UAVF vs VFH* (ours)" in rep["table_md"]


def test_quick_runs_one_seed_without_gif(tmp_path):
    rep = reproduce(tmp_path, seeds=5, quick=True, backend="serial",
                    simulate_fn=fake_simulate, progress=False)
    assert all(r["n_runs"] == 1 for r in rep["rows"])
    assert not list(tmp_path.glob("*.gif"))


def test_failed_run_aborts(tmp_path):
    with pytest.raises(ReproduceError, match=r"8 of 16 runs failed.*simulated failure"):
        reproduce(tmp_path, seeds=2, backend="serial", simulate_fn=failing_simulate,
                  progress=False)


def test_seeds_must_be_positive(tmp_path):
    with pytest.raises(ValueError, match="seeds must be >= 1"):
        reproduce(tmp_path, seeds=0, simulate_fn=fake_simulate)
