"""Poincaré sections in the Andoyer–Deprit angle g (Section 2.3): the section event, the
paper's cylinder coordinates, and the records of a run (:class:`Section`, :class:`FirstReturn`).

The planes g = g0 of the Andoyer–Deprit angle g (see :mod:`symtop.bodies.canonical`): with
S = γ1M2 − γ2M1 and C = M3(γ1M1 + γ2M2) − (M1² + M2²)γ3, sin g = |M| S/(RQ) and
cos g = C/(RQ) (R = √(M1² + M2²), Q = √(|M|² − c²)), so the section g = g0 crossed with g
increasing is the zero of  E = |M| S cos g0 − C sin g0  with Ė > 0 and
|M| S sin g0 + C cos g0 > 0.  For g0 = π/2 (E = −C, S > 0) and g0 = π (E = −S, C < 0) the
event is polynomial.  A section point is written in the paper's cylindrical coordinates
(l, L/G) = (atan2(M1, M2) mod 2π, M3/|M|).  The integrators are in :mod:`symtop.bodies.flows`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["FirstReturn", "Section", "cylinder", "section_event", "section_side"]

# --- sections in the Andoyer–Deprit angle g -------------------------------------------------


def _section_parts(y) -> tuple[float, float, float]:
    M1, M2, M3, g1, g2, g3 = y[:6]
    S = g1 * M2 - g2 * M1
    C = M3 * (g1 * M1 + g2 * M2) - (M1 * M1 + M2 * M2) * g3
    G = math.sqrt(M1 * M1 + M2 * M2 + M3 * M3)
    return S, C, G


def section_event(y, g0: float) -> float:
    """E = |M| S cos g0 − C sin g0 (∝ sin(g − g0)); its zero with Ė > 0 is the section g = g0."""
    S, C, G = _section_parts(y)
    return G * S * math.cos(g0) - C * math.sin(g0)


def section_side(y, g0: float) -> float:
    """|M| S sin g0 + C cos g0 (∝ cos(g − g0)): positive on the half-plane g = g0 (not g0 + π)."""
    S, C, G = _section_parts(y)
    return G * S * math.sin(g0) + C * math.cos(g0)


def cylinder(y) -> tuple[float, float]:
    """The paper's section coordinates (l, L/G) = (atan2(M1, M2) mod 2π, M3/|M|)."""
    M1, M2, M3 = y[0], y[1], y[2]
    G = math.sqrt(M1 * M1 + M2 * M2 + M3 * M3)
    return math.atan2(M1, M2) % (2 * math.pi), M3 / G


@dataclass
class Section:
    """Crossings of a section: times, states, cylinder coordinates, the drift of each integral."""

    times: np.ndarray
    states: np.ndarray
    points: np.ndarray  # (n, 2): l, L/G
    drift: dict[str, float]
    t_end: float
    method: str
    seconds: float
    steps: int = 0


@dataclass(frozen=True)
class FirstReturn:
    """The first return to the section of a point on it: the image in (l, L/G), the time, the
    distance to the start, and (with ``jacobian=True``) the 2×2 Jacobian of the return map in
    (l, L/G) by central differences along the level, its trace and determinant."""

    start: tuple[float, float]
    image: tuple[float, float]
    time: float
    distance: float
    jacobian: tuple[tuple[float, float], tuple[float, float]] | None = None

    @property
    def trace(self) -> float | None:
        if self.jacobian is None:
            return None
        return self.jacobian[0][0] + self.jacobian[1][1]

    @property
    def det(self) -> float | None:
        if self.jacobian is None:
            return None
        (a, b), (c, d) = self.jacobian
        return a * d - b * c

    @property
    def kind(self) -> str | None:
        """'elliptic' (|tr| < 2), 'hyperbolic' (|tr| > 2) or 'parabolic' (|tr| = 2 within 1e-6)."""
        tr = self.trace
        if tr is None:
            return None
        if abs(abs(tr) - 2) < 1e-6:
            return "parabolic"
        return "elliptic" if abs(tr) < 2 else "hyperbolic"


def _angle_diff(a: float, b: float) -> float:
    return (a - b + math.pi) % (2 * math.pi) - math.pi
