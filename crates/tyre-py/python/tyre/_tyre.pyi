"""Type stubs of the extension module `tyre._tyre` (the Rust bindings). Units: SI (N, m, N·m,
Pa, kg, s); slip angles in degrees as inputs, radians as outputs."""

import os
from typing import Any, Literal, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from ._results import CharacteristicsResult, SweepResult

__version__: str

Reading = Literal["consistent", "printed"]
Direction = Literal["forward", "backward"]
Closure = Literal["leading-edge", "paper"]
TheoryName = Literal["linear", "finite"]
MethodName = Literal["exact", "closed-form"]
SidewallName = Literal["quadratic", "exact-arcs"]
ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]

class SolveError(RuntimeError):
    """No steady state (or no simulation) for valid inputs; the message names the reason."""

def presets() -> list[dict[str, Any]]:
    """The built-in tyres, the JSON array of `tyre presets --json`."""

def scenarios() -> list[str]:
    """The names of the built-in scenarios of `Tyre.simulate`."""

class Tyre:
    def __init__(
        self,
        *,
        a: float,
        b: float,
        psi0_deg: float,
        pressure: float,
        tread_density: float,
        wheel_mass: float,
        inertia_axle: float,
        inertia_vertical: float,
        coefficients: Optional[dict[str, float]] = None,
        name: str = "custom",
        description: Optional[str] = None,
        reading: Reading = "consistent",
    ) -> None:
        """A tyre from its values: `a`, `b` (m), `psi0_deg` (degrees), `pressure` (Pa, gauge),
        `tread_density` (kg/m), `wheel_mass` (kg), `inertia_axle`, `inertia_vertical` (kg·m²),
        optionally measured `coefficients` `n0 … n12` (N·m). ValueError names a bad key."""
    @staticmethod
    def preset(name: str, *, reading: Reading = "consistent") -> Tyre:
        """A built-in tyre (`passenger`, `truck`, `bicycle`)."""
    @staticmethod
    def from_file(path: Union[str, os.PathLike[str]], *, reading: Reading = "consistent") -> Tyre:
        """A tyre file (TOML, the format of `tyre --tyre FILE`)."""
    @property
    def name(self) -> str: ...
    @property
    def reading(self) -> Reading: ...
    @property
    def tread_radius(self) -> float:
        """`r = a + b`, m."""
    def coefficients(self) -> dict[str, float]:
        """`n0, n1, n2, n3, n12` of (1.13), N·m."""
    def derived(self) -> dict[str, Any]:
        """The `derived` object of `tyre coeffs --json`."""
    def to_dict(self) -> dict[str, Any]:
        """The JSON object of `tyre coeffs --json`."""
    def stretched_string(self, half_length: float) -> dict[str, float]:
        """The stretched string of D3.12 with contact half-length `half_length` (m)."""
    def steady(
        self,
        load: Optional[float] = None,
        slip_angle_deg: float = 0.0,
        longitudinal_force: float = 0.0,
        speed: Optional[float] = None,
        path_radius: Optional[float] = None,
        direction: Direction = "forward",
        closure: Closure = "leading-edge",
        lateral_force: Optional[float] = None,
        theory: Optional[TheoryName] = None,
        method: Optional[MethodName] = None,
        sidewall: Optional[SidewallName] = None,
    ) -> SteadyState:
        """One steady state: `load` (N), `slip_angle_deg` (degrees), `longitudinal_force` (N),
        `speed` (m/s, default 10), `path_radius` (m, `None`: straight), `lateral_force` (N,
        with `closure="paper"`)."""
    def sweep(
        self,
        load: ArrayLike,
        slip_angle_deg: Optional[ArrayLike] = None,
        longitudinal_force: Optional[ArrayLike] = None,
        speed: Optional[ArrayLike] = None,
        path_radius: Optional[ArrayLike] = None,
        direction: Direction = "forward",
        closure: Closure = "leading-edge",
        lateral_force: Optional[ArrayLike] = None,
        theory: Optional[TheoryName] = None,
        method: Optional[MethodName] = None,
        sidewall: Optional[SidewallName] = None,
        progress: Optional[bool] = None,
    ) -> SweepResult:
        """Steady states over broadcast inputs, in parallel; failed points NaN, reason in
        `error`."""
    def characteristics(
        self,
        loads: Optional[Sequence[float]] = None,
        *,
        theory: Optional[TheoryName] = None,
        method: Optional[MethodName] = None,
        sidewall: Optional[SidewallName] = None,
    ) -> CharacteristicsResult:
        """The rows of `tyre characteristics` at `loads` (N; default 0.25–2 × nominal)."""
    def shape(
        self,
        load: Optional[float] = None,
        slip_angle_deg: float = 0.0,
        longitudinal_force: float = 0.0,
        speed: Optional[float] = None,
        path_radius: Optional[float] = None,
        direction: Direction = "forward",
        closure: Closure = "leading-edge",
        lateral_force: Optional[float] = None,
        theory: Optional[TheoryName] = None,
        method: Optional[MethodName] = None,
        sidewall: Optional[SidewallName] = None,
        scale: float = 5.0,
        resolution: tuple[int, int] = (360, 41),
    ) -> Shape:
        """The deformed sidewall of a steady state."""
    def simulate(
        self,
        scenario: Union[str, os.PathLike[str], dict[str, Any]],
        *,
        nodes: Optional[int] = None,
        dt: Optional[float] = None,
        damping: Optional[float] = None,
        duration: Optional[float] = None,
        output_interval: Optional[float] = None,
        sidewall: Optional[SidewallName] = None,
        progress: Optional[bool] = None,
    ) -> Simulation:
        """A scenario of the time-domain model (built-in name, file, or dict of its keys)."""

class SteadyState:
    """The keys of `tyre steady --json` as attributes; `shape` and `contact_reactions` as dicts
    of NumPy arrays."""

    alpha1: float
    alpha2: float
    d1: float
    d2: float
    d3: float
    F1: float
    F2: float
    P: float
    M2: float
    M3: float
    delta: Optional[float]
    delta1: Optional[float]
    spin_ratio: Optional[float]
    contact_length_m: float
    contact_centre_shift_m: float
    deflection_m: float
    tyre: str
    reading: Reading
    method: str
    operating_point: dict[str, Any]
    edge_reactions: list[dict[str, Any]]
    contact_reactions: dict[str, FloatArray]
    shape: dict[str, npt.NDArray[Any]]
    warnings: list[dict[str, Any]]
    def to_dict(self) -> dict[str, Any]:
        """The JSON object of `tyre steady --json`."""
    def __getattr__(self, name: str) -> Any: ...

class Shape:
    positions: FloatArray
    undeformed: FloatArray
    displacement_magnitude: FloatArray
    in_contact: npt.NDArray[np.bool_]
    triangles: npt.NDArray[np.uint32]
    alpha: FloatArray
    psi: FloatArray
    resolution: tuple[int, int]
    scale: float
    centre_height: float
    def write(self, path: Union[str, os.PathLike[str]]) -> None:
        """`.vtu` (VTK XML) or `.glb` (binary glTF) by the extension."""

class Simulation:
    runs: list[dict[str, Any]]
    scenario: str
    nodes: int
    dt: float
    def to_dict(self) -> dict[str, Any]:
        """The JSON summary of `tyre simulate --json`."""
