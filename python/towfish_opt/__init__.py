"""towfish-opt from Python: the Rust library's analyses of a towed sonar vehicle.

Every function calls the library functions the command-line tool calls, so the numbers are
the CLI's (``towfish-opt ... --json``). Results are objects whose attributes are the JSON's
fields, units in their names (``r_cx_m``, ``settling_time_s``, ``pitch_rms_deg``); time series
are NumPy float64 arrays. Bad input raises :class:`ProblemError` (message and key paths);
statuses such as infeasible or below the required margin are values on the results.
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, Iterable, List, Optional, Sequence, Union

from . import _native
from ._native import InfeasibleError, ProblemError, SolverError, TowfishError

__all__ = [
    "Problem",
    "Record",
    "PlaceReport",
    "Run",
    "CableRun",
    "TuneReport",
    "TowReport",
    "DesignMap",
    "DesignRecord",
    "ReportResult",
    "place",
    "simulate",
    "tune_gains",
    "report",
    "tow",
    "design_map",
    "design",
    "TowfishError",
    "ProblemError",
    "SolverError",
    "InfeasibleError",
]

PathLike = Union[str, "os.PathLike[str]"]


class Problem:
    """A validated problem (one vehicle, its tow, elevators, controller, envelope, scenarios),
    kept with the TOML text it was read from."""

    __slots__ = ("_native",)

    def __init__(self, native: "_native.NativeProblem") -> None:
        self._native = native

    @classmethod
    def load(cls, path: PathLike) -> "Problem":
        """Read and validate a problem file (TOML)."""
        return cls(_native.NativeProblem.load(os.fspath(path)))

    @classmethod
    def builtin(cls, name: str = "kim2020") -> "Problem":
        """A built-in problem: ``"kim2020"``, the paper's vehicle (problems/kim2020.toml)."""
        return cls(_native.NativeProblem.builtin(name))

    @classmethod
    def from_toml(
        cls, text: str, source_name: str = "<string>", base_dir: Optional[PathLike] = None
    ) -> "Problem":
        """Parse and validate problem-file text; a relative foil table is looked up in
        ``base_dir`` (default: the current directory)."""
        base = None if base_dir is None else os.fspath(base_dir)
        return cls(_native.NativeProblem.from_toml(text, source_name, base))

    @classmethod
    def from_dict(
        cls, d: Dict[str, Any], source_name: str = "<dict>", base_dir: Optional[PathLike] = None
    ) -> "Problem":
        """A problem from the dict form of its file (see :meth:`to_dict`), written as TOML
        and validated as a file is."""
        return cls.from_toml(_native.json_to_toml(json.dumps(d)), source_name, base_dir)

    def to_dict(self) -> Dict[str, Any]:
        """The problem file as a dict (tables as dicts, ``[[scenario]]`` as a list of dicts):
        edit it and pass it to :meth:`from_dict`."""
        return json.loads(self._native.to_json())

    def to_toml(self) -> str:
        """The TOML text the problem was read from."""
        return self._native.text

    @property
    def name(self) -> str:
        return self._native.name

    @property
    def title(self) -> str:
        return self._native.title

    @property
    def path(self) -> Optional[str]:
        """The file it was loaded from, or None."""
        p = self._native.path
        return None if p is None else os.fspath(p)

    @property
    def scenario_names(self) -> List[str]:
        """The ``[[scenario]]`` names, in the file's order."""
        return self._native.scenario_names()

    def __repr__(self) -> str:
        return f"Problem({self.name!r}: {self.title!r})"


def _wrap(v: Any) -> Any:
    if isinstance(v, dict):
        return Record(v)
    if isinstance(v, list):
        return [_wrap(x) for x in v]
    return v


class Record:
    """A JSON object as attributes (nested objects are Records, arrays lists);
    ``to_dict()`` gives the JSON back."""

    def __init__(self, data: Dict[str, Any]) -> None:
        object.__setattr__(self, "_data", data)
        for k, v in data.items():
            object.__setattr__(self, k, _wrap(v))

    def to_dict(self) -> Dict[str, Any]:
        return json.loads(json.dumps(self._data))

    def keys(self) -> List[str]:
        return list(self._data)

    def __getitem__(self, key: str) -> Any:
        return getattr(self, key)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Record) and self._data == other._data

    def __repr__(self) -> str:
        fields = ", ".join(
            f"{k}={v!r}" for k, v in self._data.items() if not isinstance(v, (dict, list))
        )
        return f"{type(self).__name__}({fields})"


class PlaceReport(Record):
    """``place --json``: capacity, limits, case table, max-margin placement, elevator sizes.
    ``status`` is ``"feasible"``, ``"below_required_margin"`` or ``"infeasible"``."""

    status: str


class _Series(Record):
    def __init__(self, data: Dict[str, Any], series: Dict[str, Any]) -> None:
        super().__init__(data)
        object.__setattr__(self, "series", series)
        for k, v in series.items():
            object.__setattr__(self, k, v)


class Run(_Series):
    """One constant-tow-force run (``simulate --json`` ``runs[i]``) with its time series as
    NumPy arrays (``t_s``, ``theta_deg``, ``delta_deg``, ``q_degps``, ...) and its metrics
    also as attributes of the run (``settling_time_s``, ``peak_deviation_deg``, ...)."""

    def __init__(self, data: Dict[str, Any], series: Dict[str, Any]) -> None:
        super().__init__(data, {})
        for k, v in data["metrics"].items():
            object.__setattr__(self, k, v)
        object.__setattr__(self, "series", series)
        for k, v in series.items():
            object.__setattr__(self, k, v)


class CableRun(_Series):
    """One cable run (``mode = "cable"``; ``simulate --json`` ``cable_runs[i]``): the
    statistics after the warm-up as attributes, the sea samples as NumPy arrays."""


class TuneReport(Record):
    """``tune-gains --json``: ``tuned`` and ``paper`` gain sets with per-scenario results."""


class TowReport(Record):
    """``tow --json``: the quasi-static tow cable's points. ``all_ok`` is False when a point
    has no answer (a status on the point, not an exception)."""

    all_ok: bool


class DesignMap(Record):
    """``map --json``: the dynamic design map. ``points`` row by row (``points[j * grid + i]``
    at ``r_cx_m[i]``, ``x_g_m[j]``); ``values`` the same as a ``grid`` × ``grid`` NumPy array
    indexed ``[j, i]`` (x_g row, r_cx column), NaN where a point has no value; ``has_best`` is
    False when no point has one."""

    has_best: bool

    @property
    def values(self):
        import numpy as np

        n = self._data["grid"]
        v = [np.nan if q["value"] is None else q["value"] for q in self._data["points"]]
        return np.array(v, dtype=np.float64).reshape(n, n)


class DesignRecord(Record):
    """``design --json``: the recommended towfish. ``steps`` (step, outcome, reason),
    ``gain_candidates`` (source, gains, screen_failures, screen_shortfall), ``configuration``
    (point_x_m, cg_x_m, point_height_m, cg_z_m, elevator_area_m2, file_elevator_area_m2,
    fin_area_m2, gains, gains_source, actuators, roll_gains, roll_source), ``verdicts``
    (requirement, quantity, value, limit, sense, unit, pass, margin, decided_by, detail; read
    ``pass`` as ``v["pass"]``, a keyword in Python), ``meets_requirements`` (every verdict
    passes) and ``risks``."""

    meets_requirements: bool


class ReportResult(Record):
    """``report``: ``summary`` (the report's summary.json), ``unmet_requirements`` (empty
    when the design meets them), ``figures`` (count) and ``out`` (the directory)."""


def place(
    problem: Problem, r_cx_m: Optional[float] = None, x_g_m: Optional[float] = None
) -> PlaceReport:
    """The static analyses (``towfish-opt place``); ``r_cx_m`` / ``x_g_m`` set the fixed
    placement of the elevator-size table (``--rcx`` / ``--xg``), m forward of CB."""
    text, status = _native.place(problem._native, r_cx_m, x_g_m)
    data = json.loads(text)
    data["status"] = status
    return PlaceReport(data)


def _runs(problem: Problem, names: Optional[List[str]], overrides: Dict[str, Any]):
    text, tow_series, sea_series = _native.simulate(problem._native, names, **overrides)
    doc = json.loads(text)
    runs = [Run(r, s) for r, s in zip(doc["runs"], tow_series)]
    cable = [CableRun(r, s) for r, s in zip(doc["cable_runs"], sea_series)]
    by_name = {r.name: r for r in runs}
    by_name.update({r.scenario: r for r in cable})
    return runs, cable, by_name


def simulate(
    problem: Problem,
    scenario: Union[None, str, Sequence[str]] = None,
    **overrides: Any,
) -> Union[Run, CableRun, List[Union[Run, CableRun]]]:
    """Run scenarios (``towfish-opt simulate``). ``scenario`` a name: that run; a list of
    names: those runs in that order; None: every scenario of the file (the default run at
    the design when it has none). Overrides are the CLI's flags with units in their names:
    ``r_cx_m``, ``x_g_m``, ``mode`` ("held", "heave", "free"), ``initial`` ("zero", "trim"),
    ``disturbances`` ([(moment_nm, start_s), ...]), ``kp``, ``kd``, ``ki``, ``anti_windup``,
    ``time_constant_s``, ``rate_limit_degps``, ``horizon_s``, ``dt_s``, ``band_deg``, ``rtol``,
    ``fixed_step``, and ``sample_interval_s`` (array spacing; default every grid sample)."""
    if isinstance(scenario, str):
        names: Optional[List[str]] = [scenario]
    elif scenario is None:
        names = None
    else:
        names = list(scenario)
    runs, cable, by_name = _runs(problem, names, overrides)
    if isinstance(scenario, str):
        return by_name[scenario]
    if names is None:
        return [*runs, *cable]
    return [by_name[n] for n in names]


def tune_gains(
    problem: Problem,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
    objective: Optional[str] = None,
) -> TuneReport:
    """Robust PID gains (``towfish-opt tune-gains [--objective ...]``) on ``threads`` workers
    (default: all cores; the answer is the same for any number), with the GIL released.
    ``objective``: ``"settling"`` or ``"sea"`` (default: the file's ``[tuning] objective``);
    with ``"sea"`` the report's ``sea`` holds the paper's, settling-tuned and sea-tuned gains
    in the sea states."""
    return TuneReport(
        json.loads(_native.tune_gains(problem._native, seed, threads, objective))
    )


def report(
    problem: Problem,
    out: Optional[PathLike] = None,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
) -> ReportResult:
    """Write the design report (``towfish-opt report``) into ``out`` (default
    ``results/<name>``): report.html, report.md, summary.json, figures/."""
    dest = None if out is None else os.fspath(out)
    summary, unmet, figures, path = _native.report(problem._native, dest, seed, threads)
    return ReportResult(
        {
            "summary": json.loads(summary),
            "unmet_requirements": list(unmet),
            "figures": figures,
            "out": os.fspath(path),
        }
    )


def design_map(
    problem: Problem,
    grid: int = 61,
    gains: Union[str, Sequence[float]] = "tuned",
    metric: str = "settling",
    seed: Optional[int] = None,
    threads: Optional[int] = None,
) -> DesignMap:
    """The dynamic design map (``towfish-opt map``): per point of a ``grid`` × ``grid`` grid
    over the placement box the worst settling time (``metric="settling"``, s) or spectral
    pitch RMS (``"pitch-rms"``, deg) with ``gains`` ("tuned", "paper" or (kp, kd, ki))."""
    if isinstance(gains, str):
        text, has_best = _native.design_map(
            problem._native, grid, gains, None, metric, seed, threads
        )
    else:
        kp, kd, ki = (float(g) for g in gains)
        text, has_best = _native.design_map(
            problem._native, grid, None, (kp, kd, ki), metric, seed, threads
        )
    data = json.loads(text)
    data["has_best"] = has_best
    return DesignMap(data)


def design(
    problem: Problem, seed: Optional[int] = None, threads: Optional[int] = None
) -> DesignRecord:
    """One recommended towfish that meets the problem's ``[requirements]`` (``towfish-opt
    design``): placement, elevators resized when needed, gains screened, roll gains, then every
    requirement judged on it with the nonlinear models, on ``threads`` workers (default: all
    cores; the answer is the same for any number) with the GIL released. ``seed`` overrides the
    tuning seed. A requirement missed is a verdict (``meets_requirements`` False), not an
    exception."""
    return DesignRecord(json.loads(_native.design(problem._native, seed, threads)))


def tow(
    problem: Problem,
    speeds_mps: Iterable[float] = (),
    lengths_m: Iterable[float] = (),
    depth_m: Optional[float] = None,
) -> TowReport:
    """The quasi-static tow cable (``towfish-opt tow``) at the given speeds and cable
    lengths (default: the envelope's), or the length (or speed) for ``depth_m``."""
    text, all_ok = _native.tow(problem._native, list(speeds_mps), list(lengths_m), depth_m)
    data = json.loads(text)
    data["all_ok"] = all_ok
    return TowReport(data)
