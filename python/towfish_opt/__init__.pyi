"""Type stubs of towfish_opt. Units are in the names: _m metres, _s seconds, _deg degrees,
_degps degrees per second, _mps metres per second, _nm newton-metres, _n newtons, _m2 square
metres. Positions (r_cx_m, x_g_m) are metres forward of the centre of buoyancy (CB)."""

import os
from typing import Any, Dict, Iterable, List, Literal, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

PathLike = Union[str, os.PathLike[str]]
FloatArray = npt.NDArray[np.float64]

class TowfishError(Exception):
    """Base of every towfish-opt error."""

class ProblemError(TowfishError):
    """Bad input: a problem file or dict, or an argument (the CLI's exit code 2)."""

    keys: List[str]
    """The key paths rejected, e.g. ["vehicle.mass_kg"] or ["r_cx_m"]."""
    errors: List[Tuple[str, str, str]]
    """(key, value, reason) of each rejected value."""

class SolverError(TowfishError):
    """A solver or integrator failed (the CLI's exit code 3)."""

class InfeasibleError(TowfishError):
    """No answer for this design where the library reports it as an error (no unsaturated
    trim for an initial trim state, a statically infeasible tuning scenario)."""

class Problem:
    """A validated problem, kept with the TOML text it was read from."""

    @classmethod
    def load(cls, path: PathLike) -> Problem:
        """Read and validate a problem file (TOML; docs/problem-file.md)."""
    @classmethod
    def builtin(cls, name: str = "kim2020") -> Problem:
        """A built-in problem: "kim2020", the paper's vehicle."""
    @classmethod
    def from_toml(
        cls, text: str, source_name: str = "<string>", base_dir: Optional[PathLike] = None
    ) -> Problem:
        """Parse and validate problem-file text (relative foil tables found in base_dir)."""
    @classmethod
    def from_dict(
        cls, d: Dict[str, Any], source_name: str = "<dict>", base_dir: Optional[PathLike] = None
    ) -> Problem:
        """A problem from the dict form of its file, written as TOML and validated."""
    def to_dict(self) -> Dict[str, Any]:
        """The problem file as a dict (keys as in the file, units in their names)."""
    def to_toml(self) -> str:
        """The TOML text the problem was read from."""
    @property
    def name(self) -> str: ...
    @property
    def title(self) -> str: ...
    @property
    def path(self) -> Optional[str]:
        """The file it was loaded from, or None."""
    @property
    def scenario_names(self) -> List[str]:
        """The [[scenario]] names, in the file's order."""

class Record:
    """A JSON object as attributes; nested objects are Records, arrays lists."""

    def to_dict(self) -> Dict[str, Any]: ...
    def keys(self) -> List[str]: ...
    def __getitem__(self, key: str) -> Any: ...
    def __getattr__(self, name: str) -> Any: ...

class PlaceReport(Record):
    """`place --json`: conditions (capacity M_e,max in N·m, analytic limits in m), points
    (the case table: trim_moment_nm, trim_elevator_deg, margin_nm, margin_deg, holds),
    max_margin (status, design {r_cx_m, x_g_m, h_c_m, z_g_m}, worst_margin_nm,
    best_margin_nm, binding, margins), minimum_area (area_m2, placement), fixed_areas, roll
    (MODEL.md section 11: design, roll_reserve_deg, conditions with stiffness_nm_per_rad,
    natural_frequency_radps/_hz, damping_ratio, damped_frequency_radps/_hz, stable,
    capacity_given_up_nm)."""

    status: Literal["feasible", "below_required_margin", "infeasible"]
    problem: str
    title: str
    elevator_area_m2: float
    required_margin_nm: float
    margin_tolerance_nm: float
    preferred: Record
    conditions: List[Record]
    points: List[Record]
    max_margin: Record
    minimum_area: Record
    fixed_areas: List[Record]
    roll: Record

class Run(Record):
    """A constant-tow-force run: `simulate --json` runs[i], its metrics as attributes too,
    and every sample of its grid (or every sample_interval_s) as float64 arrays."""

    name: str
    description: str
    mode: Literal["held", "heave", "free"]
    condition: str
    r_cx_m: float
    x_g_m: float
    kp: float
    """K_p, deg/deg."""
    kd: float
    """K_d, deg/(deg/s)."""
    ki: float
    """K_i, deg/(deg·s)."""
    horizon_s: float
    metrics: Record
    stability: Record
    """status "linearised" (stable, decay_rate_per_s, slowest, least_damped,
    max_rate_per_s) or "no_trim" (reason)."""
    integration: Record
    settling_time_s: Optional[float]
    """After the last disturbance step, s; None when not settled."""
    settling_status: Literal[
        "settled", "not_settled", "chattering", "departed", "switch_chatter"
    ]
    """departed / switch_chatter: the run ended early (a departure), its metrics then carry
    ended_s, the time it ended, s (docs/MODEL.md note N2, "Runs that end early")."""
    elevator_reversals: int
    band_deg: float
    measured_from_s: float
    peak_deviation_deg: float
    tail_max_deviation_deg: float
    final_pitch_deg: float
    iae_deg_s: float
    saturated_time_s: float
    final_elevator_deg: float
    series: Dict[str, FloatArray]
    t_s: FloatArray
    u_mps: FloatArray
    w_mps: FloatArray
    q_degps: FloatArray
    theta_deg: FloatArray
    delta_deg: FloatArray
    """Actual elevator angle δ, deg."""
    delta_cmd_deg: FloatArray
    """PID command before saturation, deg."""
    e_i_deg_s: FloatArray
    disturbance_nm: FloatArray

class CableRun(Record):
    """A cable run (mode = "cable", MODEL.md §10): `simulate --json` cable_runs[i]; statistics
    over t ≥ warmup_s; the sea samples as arrays (float64; slack_segments int64). A run over
    several seeds (the scenario's seeds > 1) gives the means over them and has the keys seeds,
    pitch_rms_se_deg, pitch_max_deviation_se_deg, depth_rms_se_m, elevator_rate_rms_se_degps
    and saturated_time_se_s too (keys()); a one-seed run has none of them."""

    scenario: str
    description: str
    motion: Record
    speed_mps: float
    cable_length_m: float
    segments: int
    status: Literal["ok", "slack"]
    stopped_s: Optional[float]
    warmup_s: float
    analysed_s: float
    pitch_rms_deg: float
    pitch_max_deviation_deg: float
    depth_mean_m: float
    depth_rms_m: float
    towfish_tension_min_n: Optional[float]
    towfish_tension_max_n: Optional[float]
    ship_tension_min_n: Optional[float]
    ship_tension_max_n: Optional[float]
    slack_time_s: float
    elevator_rate_rms_degps: float
    saturated_time_s: float
    stalled_time_s: float
    steady: Record
    integration: Record
    series: Dict[str, npt.NDArray[Any]]
    t_s: FloatArray
    theta_deg: FloatArray
    q_degps: FloatArray
    delta_deg: FloatArray
    delta_cmd_deg: FloatArray
    u_mps: FloatArray
    w_mps: FloatArray
    x_m: FloatArray
    """The towfish's CO along the track from the ship's tow point at t = 0, m."""
    depth_m: FloatArray
    """The towfish's CO below the ship's mean tow point, m."""
    layback_m: FloatArray
    towfish_tension_n: FloatArray
    ship_tension_n: FloatArray
    slack_segments: npt.NDArray[np.int64]
    heave_m: FloatArray
    """The ship's tow-point heave ζ (up), m."""

class TuneReport(Record):
    """`tune-gains --json`: objective, seed, scenario_count, paper and tuned gain sets (kp, kd,
    ki, worst_cost, worst_settling_time_s, settled, scenarios), sea (the sea objective's
    comparison: gain_sets "paper", "settling", "sea" with spectral and time-domain pitch RMS
    per sea state; None for the settling objective), roll (the roll gains tuned after the pitch
    ones when the file's [tuning] roll = true: paper and tuned roll gain sets, feasible,
    violations, roll_mode_damping; None otherwise), simulations, evaluations, convergence."""

    objective: Literal["settling", "sea"]
    seed: int
    scenario_count: int
    paper: Record
    tuned: Record
    sea: Optional[Record]
    roll: Optional[Record]
    simulations: int
    evaluations: int
    convergence: List[List[float]]

class TowReport(Record):
    """`tow --json`: cable, solved ("depth", "length" or "speed"), target_depth_m, points
    (speed_mps, cable length, depth, layback, tensions in N, angles in deg, status)."""

    all_ok: bool
    problem: str
    title: str
    cable: Record
    solved: str
    target_depth_m: Optional[float]
    points: List[Record]

class DesignMap(Record):
    """`map --json`: metric, unit, grid, gains_source, gains, r_cx_m, x_g_m, scenarios, points
    (r_cx_m, x_g_m, margin_nm, meets_required_margin, status, value, scenario, failure, runs),
    best, max_margin, counts, runs; `values` the grid × grid array [j, i], NaN without a value."""

    has_best: bool
    metric: str
    unit: str
    grid: int
    gains_source: str
    gains: List[float]
    r_cx_m: List[float]
    x_g_m: List[float]
    scenarios: List[str]
    points: List[Record]
    best: Optional[Record]
    max_margin: Record
    counts: Record
    runs: int
    @property
    def values(self) -> FloatArray: ...

class DesignRecord(Record):
    """`design --json`: problem, problem_sha256 (of the problem's text), tool_version, seed,
    steps (step, outcome, reason), gain_candidates (source, gains, screen_failures,
    screen_shortfall), configuration (point_x_m, cg_x_m, point_height_m, cg_z_m,
    elevator_area_m2, file_elevator_area_m2, fin_area_m2, gains {kp, kd, ki}, gains_source,
    actuators, roll_gains, roll_source), verdicts (requirement, quantity, value, limit, sense,
    unit, pass, margin, decided_by, detail; `pass` read as v["pass"]), meets_requirements
    (every verdict passes), risks."""

    problem: str
    problem_sha256: str
    tool_version: str
    seed: Optional[int]
    steps: List[Record]
    gain_candidates: List[Record]
    configuration: Record
    verdicts: List[Record]
    meets_requirements: bool
    risks: List[str]

class ReportResult(Record):
    """What `report` wrote: summary (summary.json), unmet_requirements, figures, out."""

    summary: Record
    unmet_requirements: List[str]
    figures: int
    out: str

def place(
    problem: Problem, r_cx_m: Optional[float] = None, x_g_m: Optional[float] = None
) -> PlaceReport:
    """Static balance, case table, max-margin placement (clarabel), elevator size; r_cx_m /
    x_g_m (m forward of CB) set the fixed placement of the size table (--rcx / --xg)."""

@overload
def simulate(
    problem: Problem,
    scenario: str,
    *,
    r_cx_m: float = ...,
    x_g_m: float = ...,
    mode: Literal["held", "heave", "free"] = ...,
    initial: Literal["zero", "trim"] = ...,
    disturbances: Sequence[Tuple[float, float]] = ...,
    kp: float = ...,
    kd: float = ...,
    ki: float = ...,
    anti_windup: bool = ...,
    time_constant_s: float = ...,
    rate_limit_degps: float = ...,
    horizon_s: float = ...,
    dt_s: float = ...,
    band_deg: float = ...,
    rtol: float = ...,
    fixed_step: bool = ...,
    sample_interval_s: float = ...,
) -> Union[Run, CableRun]:
    """Run one scenario with the CLI's overrides (disturbances as (moment_nm, start_s))."""

@overload
def simulate(
    problem: Problem, scenario: Optional[Sequence[str]] = None, **overrides: Any
) -> List[Union[Run, CableRun]]:
    """Run the named scenarios (all when None), in that order."""

def tune_gains(
    problem: Problem,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
    objective: Optional[Literal["settling", "sea"]] = None,
) -> TuneReport:
    """Robust PID gains on `threads` workers (the same answer for any number); GIL released.
    objective: "settling" or "sea" (default: the file's [tuning] objective)."""

def report(
    problem: Problem,
    out: Optional[PathLike] = None,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
) -> ReportResult:
    """Write the design report into out (default results/<name>)."""

def design_map(
    problem: Problem,
    grid: int = 61,
    gains: Union[str, Sequence[float]] = "tuned",
    metric: str = "settling",
    seed: Optional[int] = None,
    threads: Optional[int] = None,
) -> DesignMap:
    """The dynamic design map: worst settling time (or pitch RMS) at every grid point."""
    ...

def design(
    problem: Problem, seed: Optional[int] = None, threads: Optional[int] = None
) -> DesignRecord:
    """The recommended towfish for the problem's [requirements], every requirement judged on
    it; on `threads` workers (the same answer for any number), GIL released."""

def tow(
    problem: Problem,
    speeds_mps: Iterable[float] = (),
    lengths_m: Iterable[float] = (),
    depth_m: Optional[float] = None,
) -> TowReport:
    """The quasi-static tow cable: depth, layback, tensions; or the length for depth_m."""
