# SPDX-License-Identifier: MIT
# Presets, figures and reproduce(): a real (shortened) run of a figure's scenario through the engine's study.
import math
import os

import pytest

import chute

VERDICTS = {"reproduced", "not reproduced", "n/a"}


def test_presets_and_figures():
    names = [p["name"] for p in chute.presets()]
    assert names[0] == "demo" and "paper-smooth-20" in names
    assert all(p["suggested_time"] > 0 for p in chute.presets())
    figs = chute.figures()
    assert [f["number"] for f in figs] == list(range(3, 18))
    assert next(f for f in figs if f["number"] == 6)["scenario"] == "smooth-20"


def test_reproduce_runs_the_figures_scenario(tmp_path):
    # time_scale shrinks every time of the study (a 0.45 s run instead of 90.5 s): the pipeline is real, the
    # verdicts of such a short run are not meaningful.
    out = chute.reproduce(6, quick=True, time_scale=0.02, out_dir=tmp_path, images=False)
    fig = next(f for f in chute.figures() if f["number"] == 6)
    assert out["number"] == 6 and out["ok"] and out["steps"] > 0
    assert [c["id"] for c in out["criteria"]] == fig["criteria"]
    for c in out["criteria"]:
        assert c["verdict"] in VERDICTS and c["reason"]
        for v in c["values"].values():
            assert isinstance(v["value"], float) and isinstance(v["unit"], str)
    # It ran past the figure's time (90 s x 0.25 x 0.02: the profile window is centred there).
    assert out["t_end"] > 90 * 0.25 * 0.02
    assert out["files"] and all(os.path.exists(os.path.join(tmp_path, os.path.basename(f))) or os.path.exists(f)
                                for f in out["files"])


def test_reproduce_rejects_bad_options():
    with pytest.raises(ValueError, match="17"):
        chute.reproduce(2)
    with pytest.raises(ValueError, match="time_scale"):
        chute.reproduce(6, time_scale=0.0)
    with pytest.raises(ValueError, match="inertia"):
        chute.reproduce(6, inertia="cube")


@pytest.mark.skipif(os.environ.get("CHUTE_SLOW") != "1", reason="two full runs (minutes); set CHUTE_SLOW=1")
def test_reproduce_figure_6_equals_the_cli(cli, tmp_path):
    # The whole study path: reproduce(6) stops at the figure's horizon (90.5 s), chute-cli reproduce runs the
    # smooth-bed scenario to its end; K2 and K3 read the 90 s snapshot and profile window, so they agree exactly.
    import json
    import subprocess

    out = chute.reproduce(6)
    assert out["ok"] and out["t_end"] == pytest.approx(90.5, abs=1e-9)
    subprocess.run([cli, "reproduce", "--figure", "6", "--out", str(tmp_path), "--no-images", "-q"], check=True)
    doc = json.loads((tmp_path / "criteria.json").read_text())
    results = {r["id"]: r for run in doc["runs"] for r in run["results"]}
    for c in out["criteria"]:
        ref = results[c["id"]]
        assert c["verdict"] == ref["verdict"] and c["reason"] == ref["reason"], c["id"]
        for name, v in c["values"].items():
            want = next(x["value"] for x in ref["values"] if x["name"] == name)  # NaN is written as null
            assert (math.isnan(v["value"]) and want is None) or v["value"] == want, (c["id"], name)


def _synthetic(v, rho=lambda h: 0.8, H=30.0):
    # Bins of R/2 up to 40 R (R = 1): disks up to H, v_x = -v(h) (the flow goes toward -x), as bagnold_test.cpp.
    h = [0.25 + 0.5 * k for k in range(80)]
    return {
        "h": h,
        "density": [rho(x) if x < H else 0.0 for x in h],
        "vx": [-v(x) if x < H else math.nan for x in h],
        "count": [5.0 if x < H else 0.0 for x in h],
        "bin_width": 0.5,
    }


def test_bagnold_fit_passes_and_fails():
    # physics.md §4 case 17's test, the engine's bagnoldFit: the exact shape passes, a sliding plug fails.
    exact = chute.bagnold_fit(_synthetic(lambda h: 0.01 * (30.0**1.5 - (30.0 - h) ** 1.5)), 1.0)
    assert exact["reason"] == "" and exact["bagnold"] and exact["flat"] and exact["bins"] == 52
    assert exact["r2"] == pytest.approx(1.0, abs=1e-12) and exact["amplitude"] == pytest.approx(0.01, rel=1e-12)
    plug = chute.bagnold_fit(_synthetic(lambda h: 2.7), 1.0)
    assert not plug["bagnold"] and plug["r2"] < 0
    ramp = chute.bagnold_fit(_synthetic(lambda h: 30.0**1.5 - (30.0 - h) ** 1.5, rho=lambda h: 0.9 - h / 150), 1.0)
    assert ramp["bagnold"] and not ramp["flat"]
    # The threshold 0.95 also admits a linear profile (R^2 0.969): the spec's, noted in docs/reproduction.
    assert chute.bagnold_fit(_synthetic(lambda h: h), 1.0)["r2"] == pytest.approx(0.969, abs=1e-3)
    with pytest.raises(ValueError, match="radius"):
        chute.bagnold_fit(_synthetic(lambda h: h), 0.0)


def test_bagnold_fit_takes_a_simulation_profile():
    # A real (short) profile as Simulation.profile() returns it, as a DataFrame and as a dict: the same fit.
    sim = chute.Simulation.from_preset("steady-rough", n=100)
    sim.run(time=2.0, energy_interval=None)
    d = sim.copy().profile(window=1.0, bin_width=1.0, as_frame=False)
    f = chute.bagnold_fit(d, sim.radius)
    assert f["surface"] > 2 * sim.radius and 0 < f["bulk_density"] < 1
    pd = pytest.importorskip("pandas")
    frame = sim.profile(window=1.0, bin_width=1.0, as_frame=True)
    assert isinstance(frame, pd.DataFrame)
    assert chute.bagnold_fit(frame, sim.radius) == f
