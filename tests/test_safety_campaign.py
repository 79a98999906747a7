"""The small safety campaign (issue 9) with real simulations: 60 random encounters of 2-16
drones (python/uvswarm/campaigns/safety_small.toml: head-on, crossing at 30-150°, overtaking,
circle swaps, four-way, dense random, random obstacles), UAVF, nominal links and 20 % loss +
200 ms latency, run through `--backend auto` (the Dask LocalCluster with the campaign extra).
Target: zero drone-drone and obstacle collisions and zero timeouts in every encounter."""

from __future__ import annotations

import json

import pytest
from uvswarm.campaign_safety import run_safety
from uvswarm.campaign_spec import load_spec

SPEC = load_spec("safety_small")


@pytest.fixture(scope="module")
def small_campaign(tmp_path_factory):
    out = tmp_path_factory.mktemp("safety_small")
    rep = run_safety(SPEC, out, backend="auto", n_workers=2, progress=False)
    return out, rep


def test_small_campaign_ran_every_encounter_and_wrote_its_report(small_campaign):
    out, rep = small_campaign
    assert rep["meta"]["finished"] == 60 and rep["meta"]["pending"] == 0
    assert sum(r["n"] for r in rep["rows"]) == 60 and not any(r["errors"] for r in rep["rows"])
    doc = json.loads((out / "safety.json").read_text())
    assert {r["family"] for r in doc["rows"]} == set(SPEC.families)
    assert (out / "safety.md").read_text().startswith("# uvswarm safety campaign")
    assert len((out / "runs.jsonl").read_text().splitlines()) == 60


@pytest.mark.parametrize("fault", [f.name for f in SPEC.faults])
def test_uavf_has_no_collision_and_no_timeout(small_campaign, fault):
    _, rep = small_campaign
    rows = [r for r in rep["rows"] if r["fault"] == fault and r["planner"] == "uavf"]
    failures = [f"{r['family']}: {f['what']}, min gap {f['min_gap_m']} m: {f['id']}"
                for r in rows for f in r["failures"]]
    assert not failures, "UAVF failed in:\n" + "\n".join(failures)
