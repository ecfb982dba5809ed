"""The compiled module (PyO3). Use the `towfish_opt` package: it wraps these."""

from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

from . import InfeasibleError, ProblemError, SolverError, TowfishError

KIM2020_TOML: str

class NativeProblem:
    @staticmethod
    def load(path: str) -> NativeProblem: ...
    @staticmethod
    def builtin(name: str) -> NativeProblem: ...
    @staticmethod
    def from_toml(
        text: str, source_name: str = "<string>", base_dir: Optional[str] = None
    ) -> NativeProblem: ...
    @property
    def text(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def title(self) -> str: ...
    @property
    def path(self) -> Optional[str]: ...
    def scenario_names(self) -> List[str]: ...
    def to_json(self) -> str: ...

def json_to_toml(json: str) -> str: ...
def place(
    problem: NativeProblem, r_cx_m: Optional[float] = None, x_g_m: Optional[float] = None
) -> Tuple[str, str]: ...
def simulate(
    problem: NativeProblem, scenarios: Optional[List[str]] = None, **overrides: Any
) -> Tuple[str, List[Dict[str, npt.NDArray[Any]]], List[Dict[str, npt.NDArray[Any]]]]: ...
def tune_gains(
    problem: NativeProblem,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
    objective: Optional[str] = None,
) -> str: ...
def report(
    problem: NativeProblem,
    out: Optional[str] = None,
    seed: Optional[int] = None,
    threads: Optional[int] = None,
) -> Tuple[str, List[str], int, str]: ...
def design_map(
    problem: NativeProblem,
    grid: int = 61,
    gains: Optional[str] = None,
    kp_kd_ki: Optional[Tuple[float, float, float]] = None,
    metric: str = "settling",
    seed: Optional[int] = None,
    threads: Optional[int] = None,
) -> Tuple[str, bool]: ...
def design(
    problem: NativeProblem, seed: Optional[int] = None, threads: Optional[int] = None
) -> str: ...
def tow(
    problem: NativeProblem,
    speeds_mps: List[float] = ...,
    lengths_m: List[float] = ...,
    depth_m: Optional[float] = None,
) -> Tuple[str, bool]: ...
