"""Shared pieces of every allocator: modes, the result type, bounds and input checks.

Thrusters, their limits and the transit ("virtual rudder") layout come from
:class:`vessel_model.params.ThrusterParams`; nothing here repeats a number of
the model.

Azimuth bounds per step. With the previous command ``alpha0`` (rad), the rate
limit ``rate`` (rad/s) and the step ``dt`` (s), the change ``d = alpha - alpha0``
satisfies ``|d| <= rate * dt``. An allowed sector (centre ``c``, half-width
``h``) adds ``-h - delta <= d <= h - delta`` with ``delta = wrap(alpha0 - c)``.
When ``alpha0`` lies outside its sector (after a mode switch) the two intervals
do not meet; the thruster then walks towards the sector centre, the shorter
way round, at the rate limit (``d = clip(-delta, -rate dt, rate dt)``). These
bounds are computed inside the compiled allocation step
(:meth:`allocation.qp.QPProblem.prep`), the one place that holds them.
"""
from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field

import numpy as np

from vessel_model.angles import wrap_angle
from vessel_model.config import as_array
from vessel_model.dynamics import thrust_matrix

__all__ = [
    "RATE_MARGIN",
    "AllocationMode",
    "AllocationResult",
    "ModeLimits",
    "check_tau",
    "exact_wrench",
    "extended_thrust_matrix",
    "mode_limits",
    "parse_mode",
]

#: Fraction of the rate limit actually used, so that a command never exceeds
#: the limit by a rounding error after wrapping.
RATE_MARGIN = 1.0 - 1e-9


class AllocationMode(str, enum.Enum):
    """What the thrusters may do.

    ``DP``: free azimuths, thrust in [thrust_min_n, thrust_max_n].
    ``TRANSIT``: "virtual rudder": every azimuth within
    +-transit_sector_half_width_rad of its transit angle; thrusters whose
    transit angle points aft (cos < 0, the fore pair at pi) run reversed with
    thrust in [-thrust_max_n, -thrust_min_n], so they pull the hull forward.
    """

    DP = "dp"
    TRANSIT = "transit"


_MODE_LOOKUP = {m.value: m for m in AllocationMode}


def parse_mode(mode) -> AllocationMode:
    """Return the :class:`AllocationMode` for an Enum member or its string value.

    Raises
    ------
    ValueError
        For anything else, naming the accepted values.
    """
    try:
        hit = _MODE_LOOKUP.get(mode)  # fast path: a member or its exact value
    except TypeError:  # unhashable
        hit = None
    if hit is not None:
        return hit
    if isinstance(mode, str):
        try:
            return AllocationMode(mode.lower())
        except ValueError:
            pass
    accepted = ", ".join(repr(m.value) for m in AllocationMode)
    raise ValueError(f"unknown allocation mode {mode!r}; expected one of {accepted} "
                     "(or an AllocationMode member)")


#: The float64 dtype (``arr.dtype is _F64`` is the cheap test of the fast paths; another spelling of it
#: takes the general path, with the same result).
_F64 = np.dtype(np.float64)


def check_tau(tau) -> np.ndarray:
    """Validate a desired wrench: finite, shape (3,) [X N, Y N, N N m] in {b}.

    Raises
    ------
    vessel_model.config.ConfigError
        (a ``ValueError``) naming ``tau`` and what was expected.
    """
    # fast path (the sum is not finite if any entry is not; a huge finite one takes the slow path; the sum
    # of the list costs a fifth of ndarray.sum for three numbers)
    if type(tau) is np.ndarray and tau.dtype is _F64 and tau.shape == (3,) and math.isfinite(sum(tau.tolist())):
        return tau
    return as_array(tau, "tau (desired wrench [X, Y, N] in N, N, N m)", (3,))


@dataclass(frozen=True, eq=False)
class AllocationResult:
    """One allocation: the thruster command and what it achieves.

    Attributes
    ----------
    f : ndarray, shape (n,)
        Thrust command [N] (negative = reversed).
    alpha : ndarray, shape (n,)
        Azimuth command [rad] in [-pi, pi), 0 = pointing ahead, positive towards starboard.
    tau : ndarray, shape (3,)
        Wrench the command achieves, ``B(alpha) f`` evaluated exactly [N, N, N m] in {b}.
    slack : ndarray, shape (3,)
        Shortfall ``tau_d - tau`` [N, N, N m]: the part of the desired wrench
        the command does not produce (zero when feasible).
    feasible : bool
        True when the command meets the desired wrench (the Euclidean norm of
        ``slack`` within the allocator's tolerance, 1e-3 by default).
    ok : bool
        True when the solver returned a valid answer; False when this is the
        last valid command repeated after a failure.
    message : str
        Empty when all is well; otherwise what happened.
    """

    f: np.ndarray
    alpha: np.ndarray
    tau: np.ndarray
    slack: np.ndarray
    feasible: bool
    ok: bool
    message: str = ""

    def __post_init__(self):
        d = self.__dict__
        for name in ("f", "alpha", "tau", "slack"):
            arr = d[name]
            if type(arr) is np.ndarray and arr.dtype is _F64 and not arr.flags.writeable:
                continue  # already a read-only float array (the allocators' fast path)
            arr = np.array(arr, dtype=float)
            arr.flags.writeable = False
            d[name] = arr

    @classmethod
    def _trusted(cls, f, alpha, tau, slack, feasible: bool, ok: bool, message: str = "") -> "AllocationResult":
        """A result from arrays that are already read-only float64 (an allocator's own, checked by it):
        the same object as the constructor's, without its checks and conversions. ``feasible`` and ``ok``
        must be bools."""
        res = _new(cls)
        _set(res, "__dict__", {"f": f, "alpha": alpha, "tau": tau, "slack": slack, "feasible": feasible,
                               "ok": ok, "message": message})
        return res

    def __iter__(self):
        """Yield ``(f, alpha, tau)`` so ``f, alpha, tau = alloc.allocate(tau_d)`` works."""
        return iter((self.f, self.alpha, self.tau))


_new = object.__new__
_set = object.__setattr__


@dataclass(frozen=True)
class ModeLimits:
    """Per-thruster limits of one mode.

    Attributes
    ----------
    f_lo, f_hi : ndarray, shape (n,)
        Thrust bounds [N].
    sector_centre, sector_half_width : ndarray, shape (n,)
        Allowed azimuth interval [rad]; half-width >= pi means free.
    sign : ndarray, shape (n,)
        +1 where thrust is forward, -1 where it is reversed (used to
        linearise around a non-zero thrust).
    """

    f_lo: np.ndarray
    f_hi: np.ndarray
    sector_centre: np.ndarray
    sector_half_width: np.ndarray
    sign: np.ndarray = field(default=None)

    def __post_init__(self):
        if self.sign is None:
            object.__setattr__(self, "sign", np.where(self.f_hi > 0.0, 1.0, -1.0))


def sectors_from_intervals(intervals, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Allowed azimuth intervals ``[[lo, hi], ...]`` (rad, counter-clockwise from lo to hi,
    i.e. increasing angle) as (centre, half-width); ``None`` rows or ``None`` mean free."""
    centre = np.zeros(n)
    half = np.full(n, np.pi)
    if intervals is None:
        return centre, half
    if len(intervals) != n:
        raise ValueError(f"sectors: expected {n} rows of [lo, hi] rad (or None), got {len(intervals)}")
    for i, row in enumerate(intervals):
        if row is None:
            continue
        lo, hi = as_array(row, f"sectors[{i}] ([lo, hi] rad)", (2,))
        width = float(np.mod(hi - lo, 2.0 * np.pi))
        if width <= 0.0:
            raise ValueError(f"sectors[{i}]: expected an interval of positive width, got [{lo}, {hi}]")
        centre[i] = wrap_angle(lo + 0.5 * width)
        half[i] = 0.5 * width
    return centre, half


def mode_limits(thrusters, mode: AllocationMode, dp_sectors=None) -> ModeLimits:
    """Limits of ``mode`` read from :class:`~vessel_model.params.ThrusterParams`.

    Parameters
    ----------
    thrusters : ThrusterParams
    mode : AllocationMode
    dp_sectors : sequence of n ``[lo, hi]`` rows (rad) or None, optional
        Allowed azimuth intervals in DP (None = free).
    """
    n = thrusters.n
    lo = np.full(n, float(thrusters.thrust_min_n))
    hi = np.full(n, float(thrusters.thrust_max_n))
    if mode is AllocationMode.DP:
        centre, half = sectors_from_intervals(dp_sectors, n)
        return ModeLimits(lo, hi, centre, half, np.ones(n))
    centre = np.asarray(thrusters.transit_angles_rad, dtype=float)
    half = np.full(n, float(thrusters.transit_sector_half_width_rad))
    reversed_ = np.cos(centre) < 0.0
    f_lo = np.where(reversed_, -hi, lo)
    f_hi = np.where(reversed_, -lo, hi)
    return ModeLimits(f_lo, f_hi, centre, half, np.where(reversed_, -1.0, 1.0))


def exact_wrench(f, alpha, positions) -> np.ndarray:
    """``B(alpha) f`` [N, N, N m], the wrench a command produces (no linearisation)."""
    return thrust_matrix(alpha, positions) @ f


def extended_thrust_matrix(positions) -> np.ndarray:
    """Extended thrust configuration matrix, shape (3, 2n).

    With ``u = [fx_1, fy_1, ..., fx_n, fy_n]`` the force components of each
    thruster in {b} [N], the wrench is linear: ``tau = B_ext u`` (same
    geometry as :func:`vessel_model.dynamics.thrust_matrix`, with
    ``fx = f cos alpha``, ``fy = f sin alpha``).
    """
    positions = np.asarray(positions, dtype=float)
    n = positions.shape[0]
    lx, ly = positions[:, 0], positions[:, 1]
    B_ext = np.zeros((3, 2 * n))
    B_ext[0, 0::2] = 1.0
    B_ext[1, 1::2] = 1.0
    B_ext[2, 0::2] = -ly
    B_ext[2, 1::2] = lx
    return B_ext
