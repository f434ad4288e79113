# SPDX-License-Identifier: MIT
# Type hints of the chute package (docs/PYTHON.md). SI units: m, s, kg, J; bin widths in R.
import os
from typing import Any, Callable, Dict, List, Literal, Optional, TypedDict, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str
PathLike = Union[str, os.PathLike[str]]
Scheme = Literal["gear6", "gear6-pec2", "verlet"]
DumpFormat = Literal["xyz", "lammps", "dump", "vtp", "vtk"]
FloatArray = npt.NDArray[np.float64]

class BlowUpError(RuntimeError): ...

class SweepProgress(TypedDict):
    total: int  # runs of this call's share of the sweep
    skipped: int  # already in the database when it started
    done: int  # finished by this call
    running: int
    fraction: float  # of the share, counting partial runs, [0, 1]
    elapsed: float  # [s]
    eta: float  # [s], nan before any progress

class SweepSummary(TypedDict):
    name: str
    spec_hash: str
    runs: int  # runs in the whole sweep
    total: int  # runs of this call's share (task)
    skipped: int  # already in the database
    ran: int  # finished and recorded by this call
    blew_up: int
    errors: int
    wall_seconds: float  # [s]
    db: str

class PresetInfo(TypedDict):
    name: str
    title: str
    description: str
    suggested_time: float  # [s]

class EnergyDict(TypedDict):
    step: int
    time: float  # [s]
    translational: float  # [J]
    rotational: float  # [J]
    potential: float  # [J]
    elastic: float  # [J]
    dissipated: float  # [J], >= 0

class StabilityDict(TypedDict):
    lambda_now: float  # [1/s]
    omega_now: float  # [rad/s]
    lambda_packing: float  # [1/s]
    dt_max_now: float  # [s]
    dt_max_packing: float  # [s]
    dt_max: float  # [s]
    ratio: float  # dt / dt_max

class StepProfileDict(TypedDict):
    steps: int
    predict: float  # [s] wall time, summed
    neighbours: float
    pairs: float
    correct: float
    guard: float
    clusters: float
    total: float

class ClusterDict(TypedDict):
    ids: npt.NDArray[np.int32]  # per disk, -1 = in no cluster
    count: int
    largest: int  # [disks]
    fraction: float
    bonded_pairs: int

class StateDict(TypedDict):
    step: int
    time: float
    ids: npt.NDArray[np.int64]
    positions: FloatArray  # (N, 2) [m]
    velocities: FloatArray  # (N, 2) [m/s]
    omega: FloatArray  # (N,) [rad/s]
    angles: FloatArray  # (N,) [rad]
    radii: FloatArray  # (N,) [m]
    cluster_ids: npt.NDArray[np.int32]

class MeasureDict(TypedDict):
    value: float  # NaN when it could not be measured
    unit: str
    note: str

class CriterionDict(TypedDict):
    id: str  # "K1" ... "K9"
    claim: str
    verdict: Literal["reproduced", "not reproduced", "n/a"]
    reason: str
    values: Dict[str, MeasureDict]

class FigureDict(TypedDict):
    number: int
    scenario: str
    kind: str
    time: float  # [s]
    title: str
    caption: str
    criteria: List[str]

class BagnoldFitDict(TypedDict):
    bulk_density: float  # median area fraction above 2 R [-]
    surface: float  # H [m]
    amplitude: float  # A of |v_x| = A (H^1.5 - (H - h)^1.5)
    r2: float
    density_spread: float  # max |density / mean - 1| over the bulk bins [-]
    bins: int
    bagnold: bool  # r2 >= min_r2
    flat: bool  # density_spread <= max_spread
    reason: str  # "" when a fit was possible

class Simulation:
    """A chute of disks on an inclined bed (Poeschel 1992). Create with from_preset/from_scenario/from_checkpoint."""

    @staticmethod
    def from_preset(name: str, **overrides: Any) -> Simulation: ...
    @staticmethod
    def from_scenario(scenario: Union[PathLike, Dict[str, Any]], **overrides: Any) -> Simulation: ...
    @staticmethod
    def from_checkpoint(path: PathLike) -> Simulation: ...
    def copy(self) -> Simulation: ...
    def __copy__(self) -> Simulation: ...
    def __deepcopy__(self, memo: Dict[Any, Any]) -> Simulation: ...

    # stepping (release the GIL; KeyboardInterrupt on Ctrl+C between batches; BlowUpError on a blow-up)
    def step(self, n: int = 1) -> None: ...
    @overload
    def run(self, *, time: float, energy_interval: None, as_frame: Optional[bool] = None) -> None: ...
    @overload
    def run(self, *, steps: int, energy_interval: None, as_frame: Optional[bool] = None) -> None: ...
    @overload
    def run(self, *, time: Optional[float] = None, steps: Optional[int] = None, energy_interval: float = 0.01,
            as_frame: Optional[bool] = None) -> Any: ...  # pandas.DataFrame or Dict[str, ndarray]

    # state: fresh copies in ascending id order
    @property
    def n(self) -> int: ...
    @property
    def step_count(self) -> int: ...
    @property
    def time(self) -> float: ...  # [s]
    @property
    def length(self) -> float: ...  # chute length L [m]
    @property
    def radius(self) -> float: ...  # nominal R [m]
    @property
    def scenario_name(self) -> str: ...
    @property
    def positions(self) -> FloatArray: ...  # (N, 2) x in [0, L), z [m]
    @property
    def velocities(self) -> FloatArray: ...  # (N, 2) [m/s]
    @property
    def omega(self) -> FloatArray: ...  # (N,) [rad/s]
    @property
    def angles(self) -> FloatArray: ...  # (N,) [rad]
    @property
    def radii(self) -> FloatArray: ...  # (N,) [m]
    @property
    def ids(self) -> npt.NDArray[np.int64]: ...
    @property
    def cluster_ids(self) -> npt.NDArray[np.int32]: ...
    @property
    def bed(self) -> FloatArray: ...  # (M, 3) x, z, radius [m]
    def state(self) -> StateDict: ...
    def state_hash(self) -> int: ...

    # parameters and live changes (ValueError names the field)
    @property
    def scenario(self) -> Dict[str, Any]: ...
    def update(self, changes: Dict[str, Any]) -> None: ...
    angle_deg: float  # [deg], -90..90
    roughness: float  # [0, 1]
    dt: float  # [s]
    def set_dt(self, dt: float, *, allow_unstable: bool = False) -> None: ...
    scheme: Scheme
    threads: int  # 1..256
    k_n: float  # [N/m^1.5]
    gamma_n: float  # [1/s]
    gamma_s: float  # [1/s]
    mu: float  # [-]
    @property
    def warnings(self) -> List[str]: ...
    @property
    def bed_note(self) -> str: ...

    # where the step's time goes
    step_profiling: bool
    def step_profile(self) -> StepProfileDict: ...
    def reset_step_profile(self) -> None: ...

    # observables
    def energy(self) -> EnergyDict: ...
    def stability(self) -> StabilityDict: ...
    def stable_time_step(self) -> float: ...  # [s]
    def clusters(self) -> ClusterDict: ...
    def profile(self, *, window: Optional[float] = None, bin_width: Optional[float] = None,
                as_frame: Optional[bool] = None) -> Any: ...  # pandas.DataFrame or Dict[str, Any]

    # files (OSError when a file cannot be written or read)
    def save_checkpoint(self, path: PathLike) -> None: ...
    def export_lammps(self, dir: PathLike, steps: int = 1000, *, thermo_interval: float = 0.01,
                      profiles: bool = True) -> List[str]: ...
    def dump(self, path: PathLike, format: DumpFormat = "xyz") -> None: ...

def presets() -> List[PresetInfo]: ...
def figures() -> List[FigureDict]: ...
def bagnold_fit(profile: Any, radius: float, *, min_r2: float = 0.95, max_spread: float = 0.05) -> BagnoldFitDict: ...
def reproduce(figure: int, *, quick: bool = False, time_scale: float = 1.0, dt: Optional[float] = None,
              radius: Optional[float] = None, scheme: Optional[Scheme] = None,
              inertia: Optional[Literal["disk", "sphere"]] = None,
              bed_mass: Optional[Literal["literal", "physical"]] = None, allow_unstable_dt: bool = False,
              out_dir: Optional[PathLike] = None, images: bool = True,
              progress: Optional[Callable[[float, float], None]] = None) -> Dict[str, Any]: ...
def read_csv(path: PathLike, as_frame: Optional[bool] = None) -> Any: ...
def sweep(spec: Union[PathLike, Dict[str, Any]], *, db: PathLike, jobs: Optional[int] = None, task: int = -1,
          tasks: int = 1, max_runs: int = -1,
          progress: Optional[Callable[[SweepProgress], None]] = None) -> SweepSummary: ...
def read_sweep(db: PathLike, as_frame: Optional[bool] = None) -> Dict[str, Any]: ...
