"""Options of the azimuth allocator: the formulation, the conic plugin and the tuning.

:class:`AllocatorOptions` holds every keyword of
:class:`allocation.qp.AzimuthAllocator` (frozen, checked at construction);
:data:`V1_OPTIONS` restores the plain linearised formulation, and
:data:`MEMORY_START` is the demand memory of a fresh allocator (the layout
the compiled step of :class:`allocation.problem.QPProblem` reads and writes).
"""
from __future__ import annotations

import enum
from dataclasses import dataclass

import casadi as ca
import numpy as np

__all__ = [
    "MEMORY_START",
    "N_MEMORY",
    "PLUGIN_OPTIONS",
    "SOLVER_PREFERENCE",
    "V1_OPTIONS",
    "AllocatorOptions",
    "Formulation",
    "parse_formulation",
    "pick_conic_plugin",
]

#: Conic plugins in order of preference (fastest reliable first, measured with
#: ``benchmarks/bench_allocation.py``). ``daqp`` is a dual active-set solver for
#: small dense strictly convex QPs, which is exactly this problem. Left out on
#: purpose: ``qrqp`` (returned points far outside the bounds on about a third of a
#: benchmark sequence) and ``highs`` (far too slow per call for 20 Hz control).
SOLVER_PREFERENCE = ("daqp", "qpoases", "proxqp", "osqp")

#: Options of each conic plugin (as CasADi's ``conic`` takes them).
PLUGIN_OPTIONS = {
    "daqp": {"daqp": {"primal_tol": 1e-9}},
    "qpoases": {"printLevel": "none", "sparse": False},
    "proxqp": {},
    "osqp": {"osqp": {"verbose": False, "eps_abs": 1e-9, "eps_rel": 1e-9, "max_iter": 20000}},
}


class Formulation(str, enum.Enum):
    """QP formulation of the allocation problem."""

    LINEARISED = "linearised"  #: thrust and azimuth change, azimuths linearised (iterated)
    EXTENDED = "extended"      #: force components per thruster, exact wrench, one QP


def parse_formulation(value) -> Formulation:
    """The :class:`Formulation` for a member or its name (``"linearised"``, ``"linearized"``, ``"extended"``).

    Raises
    ------
    ValueError
        For anything else, naming the accepted values.
    """
    if isinstance(value, Formulation):
        return value
    if isinstance(value, str):
        v = value.lower().replace("linearized", "linearised").replace("-", "_")
        for member in Formulation:
            if v in (member.value, member.value + "_azimuth"):
                return member
    accepted = ", ".join(repr(m.value) for m in Formulation)
    raise ValueError(f"unknown allocation formulation {value!r}; expected one of {accepted}")


def pick_conic_plugin(preferred: str = "auto") -> str:
    """Name of the conic plugin to use: ``preferred`` if given and available,
    otherwise the first available entry of :data:`SOLVER_PREFERENCE`.

    Raises
    ------
    ValueError
        When ``preferred`` names a plugin this CasADi build does not have.
    """
    if preferred != "auto":
        if preferred not in PLUGIN_OPTIONS or not ca.has_conic(preferred):
            usable = [p for p in SOLVER_PREFERENCE if ca.has_conic(p)]
            raise ValueError(f"solver {preferred!r} is not available; expected 'auto' or one of {usable}")
        return preferred
    for name in SOLVER_PREFERENCE:
        if ca.has_conic(name):
            return name
    raise RuntimeError("no usable conic plugin in this CasADi build")  # pragma: no cover


@dataclass(frozen=True)
class AllocatorOptions:
    """Tuning of :class:`AzimuthAllocator` (weights are on scaled variables).

    Attributes
    ----------
    formulation : Formulation or str
        ``"linearised"`` (default: thrust and azimuth change, iterated
        linearisation) or ``"extended"`` (force components per thruster, the
        wrench exact and linear, one QP per call; see :mod:`allocation.extended`).
        In the extended form ``n_iter``, ``trust_region`` and
        ``linearisation_floor`` are unused and ``azimuth_weight`` weighs the
        force component across the previous direction, ``(f/f_max)^2 sin^2(dalpha)``.
    solver : str
        Conic plugin, or ``"auto"`` for the first available in :data:`SOLVER_PREFERENCE`.
    n_iter : int
        Linearisations per call (>= 1). Later ones re-linearise around the
        previous iterate, so the achieved (exact) wrench matches the linearised
        one to a higher-order small error while azimuths turn.
    trust_region : float
        Linearisation k >= 1 may move each azimuth by at most
        ``trust_region**k * rate * dt`` from the previous iterate (in (0, 1]).
    converged_tol : float
        Linearisation k >= 2 is skipped (with every later one) when the last
        two iterates differ by no more than this in every scaled variable
        (thrust / f_max, rad) and their equality multipliers (which set the
        next QP's curvature) by no more than this relative to their size:
        the iteration has converged and the skipped QPs would move it by
        round-off. 0 = always run all ``n_iter``.
    feasibility_tol : float
        A wrench counts as met (``feasible``) when the Euclidean norm of
        ``tau_d - B(alpha) f`` is within this [N, N m].
    thrust_weight : float
        ``w_f``, weight on ``(f / f_max)^2`` (power); in transit, and in DP when
        ``dp_thrust_weight`` is None (the extended formulation uses it in both modes).
    dp_thrust_weight : float or None
        ``w_f`` of the linearised formulation in DP. The linearised QP knows how the
        wrench changes with the azimuths, so a heavier thrust weight turns them
        towards orientations that need less thrust (the spread's power cost).
    azimuth_weight : float
        ``w_d``, weight on the azimuth change per step [1/rad^2].
    pull_weight : float
        ``w_p`` scale of the DP pull towards the extended-thrust direction,
        multiplied per thruster by ``min(|u_i| / f_max, 1)^2``.
    slack_l1 : float
        ``q1``, exact-penalty weight on the scaled slack.
    slack_l2 : float
        ``q2``, quadratic weight on the scaled slack (shares an unreachable
        wrench between the degrees of freedom).
    slack_dof_weights : tuple of 3 floats
        Relative importance of X, Y, N when the wrench is out of reach.
    linearisation_floor : float
        ``f_floor / f_max``: thrust magnitude used to linearise a thruster whose
        previous thrust is smaller.
    dp_sectors : sequence of n [lo, hi] rows in rad (or None), or None
        Allowed azimuth intervals in DP mode; None = free.
    lookahead_s : float
        ``T_p`` [s]: the DP pull aims at the demand predicted this far ahead,
        ``tau + T_p * rate`` (``rate`` the filtered demand rate). 0 = the demand now.
    rate_filter_s : float
        Time constant [s] of the first-order filter on the demand rate.
    idle_pull_weight : float
        ``w_idle``: extra pull weight on an idle thruster (previous thrust below
        ``idle_thrust * f_max``), scaled by ``1 - |f0| / (idle_thrust f_max)``, so
        an idle thruster keeps turning towards its reference instead of freezing.
    follow_idle_pull_weight : float
        ``w_idle`` of a DP demand that is not autonomous station keeping
        (``allocate(..., follow=True)``): the operator's joystick, and path following
        with DP allocation (the DP hand-over and the hand-back recovery of a slow leg).
        1, the weight of before issue 25: ``idle_pull_weight`` 10 was tuned on
        station-keeping demand histories; on a joystick push it delivers the push with
        less thrust-lag shortfall, so the vessel carries more yaw rate into the
        hand-back (docs/allocation.md, "Idle pull").
    idle_thrust : float
        Thrust below which a thruster counts as (partly) idle, as a fraction of f_max.
    spread_n : float
        ``beta0`` [N]: orientation bias. Each thruster's reference force gets
        ``(a beta0 + min(a, 1) k |u_i|) e_i`` added, ``e_i`` its spread direction,
        ``u_i`` its minimum-norm force, ``a`` in [0, activity_max] the demand
        activity. 0 = no spread.
    spread_gain : float
        ``k``, the part of the spread that grows with the thruster's own demand
        (not beyond a = 1: near the thrust limits it costs capacity).
    spread_angle_rad : float
        Spread directions: the direction from the hull centre through the
        thruster, turned by +spread_angle (thrusters 1, 3, ...) or -spread_angle
        (2, 4, ...); pi/2 is tangential; the default 2.0 biases the fore pair
        aft and the aft pair forward (both outward). Diagonal pairs are opposite,
        so the pattern has no net wrench for any angle.
    activity_ref_n_s : float
        Demand activity ``a = min(activity_max, A / activity_ref_n_s)``, ``A``
        the norm of the demand rate through the activity filter [N/s, N m/s
        mixed] with a peak hold.
    activity_hold_s : float
        Decay time [s] of that peak hold.
    activity_max : float
        Largest activity: a demand that jumps (far above ``activity_ref_n_s``)
        gets up to this multiple of the constant spread ``beta0``.
    activity_filter_s : float
        Time constant [s] of the first-order filter on the demand rate that
        gives the activity (slower than ``rate_filter_s``: noise averages out).
    thrust_power : float
        ``q`` in (1, 2]: the thrust cost is ``w_f sum |f/f_max|^q`` near a
        fixed point (each thruster's quadratic weight scaled by
        ``max(|f0|/f_max, thrust_power_floor)^(q - 2)``, ``f0`` its previous
        thrust); 2 = the plain quadratic ``w_f |f/f_max|^2``. Shaft power grows
        as thrust^1.5, so ``q = 1.5`` spends thrust where it is
        cheapest. DP only (transit keeps the quadratic).
    thrust_power_floor : float
        Smallest ``|f0|/f_max`` in that scaling (caps a weight at
        ``floor^(q - 2)`` times ``w_f``).
    step_threshold : float
        Demand step: a change of the demand within one call larger than this,
        as the norm of the scaled change ``|S^-1 (tau - tau_prev)|``, sets the
        step level ``j`` to 1 (it decays with ``step_hold_s``); default 0.5, a
        change of 150 N in one call (a closed-loop DP demand moves a few N per
        step; a new order or a jump in the wind does more). A fresh allocator's
        first demand counts as a step from zero. 0 = no step strategy.
    step_hold_s : float
        Decay time [s] of the step level.
    step_pull_gain : float
        ``g_s``: after a demand step the DP pull weight is ``(1 + g_s j)`` times
        its own (and the idle pull's), so the azimuths turn straight towards the
        new demand's extended-thrust directions at the rate limit instead of
        following the slack's local gradient, and the step's shortfall is
        closed sooner.
    compiled : {"auto", "on", "off"}
        Run the step as machine code (:mod:`vessel_model.compiled`: CasADi's C
        code of it, compiled once per machine; the same numbers at half the
        cost): ``"auto"`` when a C compiler and DAQP are there (otherwise the
        CasADi function, the reason in ``AzimuthAllocator.compiled_note``),
        ``"on"`` or an error, ``"off"`` never. The linearised formulation on
        the ``daqp`` solver only (other plugins generate no C).
    """

    formulation: Formulation | str = Formulation.LINEARISED
    solver: str = "auto"
    n_iter: int = 4
    trust_region: float = 0.25
    converged_tol: float = 1e-12
    thrust_weight: float = 1.0
    dp_thrust_weight: float | None = 2.0
    azimuth_weight: float = 3.0
    pull_weight: float = 1.0
    slack_l1: float = 1.0e3
    slack_l2: float = 1.0e2
    slack_dof_weights: tuple = (1.0, 1.0, 1.0)
    linearisation_floor: float = 0.1
    feasibility_tol: float = 1e-3
    dp_sectors: object = None
    lookahead_s: float = 1.0
    rate_filter_s: float = 0.5
    idle_pull_weight: float = 10.0
    follow_idle_pull_weight: float = 1.0
    idle_thrust: float = 0.2
    spread_n: float = 80.0
    spread_gain: float = 0.5
    spread_angle_rad: float = 2.0
    activity_ref_n_s: float = 55.0
    activity_hold_s: float = 10.0
    activity_max: float = 2.0
    activity_filter_s: float = 3.0
    thrust_power: float = 2.0
    thrust_power_floor: float = 0.1
    step_threshold: float = 0.5
    step_hold_s: float = 2.0
    step_pull_gain: float = 100.0
    compiled: str = "auto"

    def __post_init__(self):
        object.__setattr__(self, "formulation", parse_formulation(self.formulation))
        if self.compiled not in ("auto", "on", "off"):
            raise ValueError(f"compiled: expected 'auto', 'on' or 'off', got {self.compiled!r}")
        if int(self.n_iter) != self.n_iter or self.n_iter < 1:
            raise ValueError(f"n_iter: expected an integer >= 1, got {self.n_iter!r}")
        if not (np.isfinite(self.converged_tol) and self.converged_tol >= 0.0):
            raise ValueError(f"converged_tol: expected a finite number >= 0, got {self.converged_tol!r}")
        if not (0.0 < self.trust_region <= 1.0):
            raise ValueError(f"trust_region: expected a number in (0, 1], got {self.trust_region!r}")
        if self.dp_thrust_weight is not None and not (np.isfinite(self.dp_thrust_weight)
                                                      and self.dp_thrust_weight > 0):
            raise ValueError(f"dp_thrust_weight: expected a positive finite number or None, "
                             f"got {self.dp_thrust_weight!r}")
        for name in ("thrust_weight", "slack_l1", "slack_l2", "linearisation_floor", "feasibility_tol"):
            if not (np.isfinite(getattr(self, name)) and getattr(self, name) > 0):
                raise ValueError(f"{name}: expected a positive finite number, got {getattr(self, name)!r}")
        for name in ("rate_filter_s", "idle_thrust", "activity_ref_n_s", "activity_hold_s", "activity_max",
                     "activity_filter_s", "step_hold_s"):
            if not (np.isfinite(getattr(self, name)) and getattr(self, name) > 0):
                raise ValueError(f"{name}: expected a positive finite number, got {getattr(self, name)!r}")
        if not np.isfinite(self.spread_angle_rad):
            raise ValueError(f"spread_angle_rad: expected a finite angle in rad, got {self.spread_angle_rad!r}")
        for name in ("azimuth_weight", "pull_weight", "lookahead_s", "idle_pull_weight", "spread_n", "spread_gain",
                     "step_threshold", "step_pull_gain", "follow_idle_pull_weight"):
            if not (np.isfinite(getattr(self, name)) and getattr(self, name) >= 0):
                raise ValueError(f"{name}: expected a finite number >= 0, got {getattr(self, name)!r}")
        if not (np.isfinite(self.thrust_power) and 1.0 < self.thrust_power <= 2.0):
            raise ValueError(f"thrust_power: expected a number in (1, 2], got {self.thrust_power!r}")
        if not (np.isfinite(self.thrust_power_floor) and 0.0 < self.thrust_power_floor <= 1.0):
            raise ValueError(f"thrust_power_floor: expected a number in (0, 1], got {self.thrust_power_floor!r}")
        w = np.asarray(self.slack_dof_weights, dtype=float)
        if w.shape != (3,) or not np.all(np.isfinite(w)) or np.any(w <= 0):
            raise ValueError(f"slack_dof_weights: expected 3 positive numbers, got {self.slack_dof_weights!r}")
        object.__setattr__(self, "slack_dof_weights", tuple(w.tolist()))


#: Demand memory of a fresh allocator: no previous demand (activity < 0 marks it).
MEMORY_START = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0])
#: Length of the demand memory: previous demand (3), filtered rate (3), activity (1),
#: the rate through the activity filter (3), the demand-step level (1).
N_MEMORY = len(MEMORY_START)

#: Keywords that switch the anticipation, idle pull, orientation spread, power-shaped thrust weight and step
#: strategy off and restore the DP thrust weight and the three linearisations: the linearised formulation as it was before them (kept
#: for comparison, e.g. ``AzimuthAllocator(params, dt, **V1_OPTIONS)``).
V1_OPTIONS = {"lookahead_s": 0.0, "idle_pull_weight": 0.0, "spread_n": 0.0, "spread_gain": 0.0,
              "dp_thrust_weight": None, "n_iter": 3, "thrust_power": 2.0, "step_threshold": 0.0,
              "step_pull_gain": 0.0, "follow_idle_pull_weight": 0.0}
