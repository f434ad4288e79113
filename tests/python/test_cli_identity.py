# SPDX-License-Identifier: MIT
# The module steps the engine exactly as chute-cli does: same scenario, same steps -> the same bits.
import json
import subprocess

import numpy as np
import pytest

import chute

STEPS = 3000


def run_cli(cli, scenario_path, out, *extra):
    subprocess.run([cli, "--scenario", str(scenario_path), "--steps", str(STEPS), "--out", str(out), "-q", *extra],
                   check=True)
    return out


def test_final_energy_bits_equal_the_cli(cli, tmp_path, small):
    scenario = tmp_path / "scenario.json"
    scenario.write_text(json.dumps(small.scenario))
    out = run_cli(cli, scenario, tmp_path / "cli")
    cli_energy = chute.read_csv(out / "energy.csv", as_frame=False)

    sim = chute.Simulation.from_scenario(scenario)
    sim.step(STEPS)
    e = sim.energy()
    # energy.csv writes the shortest text that round-trips a double: equality here is equality of the bits.
    assert int(cli_energy["step"][-1]) == sim.step_count == STEPS
    for col, key in [("E_tr[J]", "translational"), ("E_rot[J]", "rotational"), ("E_pot[J]", "potential"),
                     ("E_el[J]", "elastic"), ("W_diss[J]", "dissipated")]:
        assert float(cli_energy[col][-1]).hex() == float(e[key]).hex(), col
    assert e["translational"] > 0  # the disks did move

    # The complete state, not just the energies: the CLI's checkpoint has the same hash.
    assert chute.Simulation.from_checkpoint(out / "checkpoint.chk").state_hash() == sim.state_hash()


def test_run_series_equals_energy_csv(cli, tmp_path, small):
    scenario = tmp_path / "scenario.json"
    scenario.write_text(json.dumps(small.scenario))
    out = run_cli(cli, scenario, tmp_path / "cli", "--energy-interval", "0.02")
    expected = chute.read_csv(out / "energy.csv", as_frame=False)

    series = chute.Simulation.from_scenario(scenario).run(steps=STEPS, energy_interval=0.02, as_frame=False)
    np.testing.assert_array_equal(series["step"], expected["step"].astype(np.int64))
    for col, key in [("t[s]", "time"), ("E_tr[J]", "translational"), ("E_rot[J]", "rotational"),
                     ("E_pot[J]", "potential"), ("E_el[J]", "elastic"), ("W_diss[J]", "dissipated"),
                     ("clusters[-]", "clusters"), ("largest_cluster[-]", "largest_cluster"),
                     ("cluster_fraction[-]", "cluster_fraction"), ("vx_mean[m/s]", "vx_mean"),
                     ("p_x[kg*m/s]", "p_x"), ("p_z[kg*m/s]", "p_z")]:
        np.testing.assert_array_equal(series[key], expected[col], err_msg=col)


@pytest.mark.parametrize("window, steps, samples", [(0.05, 1000, 6), (0.055, 1100, 6)])
def test_profile_equals_the_cli_final_window(cli, tmp_path, small, window, steps, samples):
    # chute-cli's profile_final.csv averages the last profile window [end - window, end], sampled every
    # profile.sample_interval (200 steps) from its start; profile(window=) averages the next window from the
    # current step: from step STEPS - window both cover the same samples (1100 steps: the end is not one).
    scenario = tmp_path / "scenario.json"
    scenario.write_text(json.dumps(small.scenario))
    out = run_cli(cli, scenario, tmp_path / "cli", "--window", str(window))
    expected = chute.read_csv(out / "profile_final.csv", as_frame=False)

    sim = chute.Simulation.from_scenario(scenario)
    sim.step(STEPS - steps)
    p = sim.profile(window=window, as_frame=False)
    assert sim.step_count == STEPS
    assert p["samples"] == samples
    for col, key in [("h[m]", "h"), ("density[-]", "density"), ("vx[m/s]", "vx"), ("cluster[-]", "cluster"),
                     ("temperature[m2/s2]", "temperature"), ("count[-]", "count")]:
        np.testing.assert_array_equal(p[key], expected[col], err_msg=col)


def test_python_checkpoint_resumes_in_the_cli(cli, tmp_path, small):
    small.step(500)
    small.save_checkpoint(tmp_path / "py.chk")
    subprocess.run([cli, "--resume", str(tmp_path / "py.chk"), "--steps", "700", "--out", str(tmp_path / "cli"), "-q"],
                   check=True)
    small.step(700)
    assert chute.Simulation.from_checkpoint(tmp_path / "cli" / "checkpoint.chk").state_hash() == small.state_hash()
