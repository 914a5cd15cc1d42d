"""The Vil'ke–Dvornikov pneumatic-tyre model (PMM 62(3), 1998) in Python.

A tyre is a torus of sidewall under inflation pressure with an inextensible tread; everything
follows from its geometry and pressure. The numbers are those of the ``tyre`` command line
(the same Rust library): ``SteadyState.to_dict()`` is the object of ``tyre steady --json``.

Units are SI throughout (N, m, N·m, Pa, kg, s); slip angles are given in degrees
(``slip_angle_deg``) and returned in radians, as on the command line. Forces and moments are
those applied to the disc, with the paper's signs (2.8): x1 along the heading, x2 along the
axle, x3 vertical.

>>> import tyre
>>> t = tyre.Tyre.preset("passenger")
>>> s = t.steady(load=300, slip_angle_deg=1)
>>> round(s.P, 9)
300.0

Errors: bad input raises ``ValueError`` with the library's message (naming the field, the value
and the valid range); a steady state that cannot be found raises ``tyre.SolveError``.
"""

from ._results import CharacteristicsResult, SweepResult
from ._tyre import (
    Shape,
    Simulation,
    SolveError,
    SteadyState,
    Tyre,
    __version__,
    presets,
    scenarios,
)

__all__ = [
    "CharacteristicsResult",
    "Shape",
    "Simulation",
    "SolveError",
    "SteadyState",
    "SweepResult",
    "Tyre",
    "__version__",
    "presets",
    "scenarios",
]
