# SPDX-License-Identifier: MIT
"""chute: 2D molecular dynamics of disks flowing down an inclined chute (Poeschel 1992), from Python.

SI units throughout: lengths [m], times [s], velocities [m/s], spins [rad/s], energies [J]; profile bin widths
in units of the disk radius R, as in scenario files. The API is documented in docs/PYTHON.md.

    import chute
    sim = chute.Simulation.from_preset("demo")
    series = sim.run(time=2.0)            # energy time series (pandas DataFrame when pandas is installed)
    print(sim.energy()["translational"], sim.positions.shape)

Errors: ValueError for a bad value (the message names the field and the allowed range, as chute-cli's),
OSError for a file that cannot be read or written, chute.BlowUpError when the engine's blow-up guard stops a
run (the state is rolled back to the last good step), KeyboardInterrupt on Ctrl+C during a run.
"""

from ._chute import BlowUpError, Simulation, __version__, bagnold_fit, figures, presets, reproduce, sweep
from ._files import read_csv, read_sweep

__all__ = ["BlowUpError", "Simulation", "__version__", "bagnold_fit", "figures", "presets", "read_csv", "read_sweep",
           "reproduce", "sweep"]
