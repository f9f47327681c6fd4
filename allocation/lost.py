"""An allocator for a thruster lost: the azimuth allocator reconfigured on the others.

After a thruster failure the DP system allocates on the remaining thrusters
(:class:`allocation.AzimuthAllocator` built for them); the lost one gets thrust
0 and keeps the azimuth it had. :class:`LostThrusterAllocator` is that
allocator widened back to every thruster, so a closed loop and the plant keep
their thruster count. The Level 3 capability analysis, the tuning runner's
``tuning.thruster_lost`` and the compiled loop (whose native MotionControl
allocates on :attr:`LostThrusterAllocator.keep` the same way) use it.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from vessel_model.angles import wrap_angle

from .core import AllocationResult
from .qp import AzimuthAllocator

__all__ = ["LostThrusterAllocator"]


class LostThrusterAllocator:
    """:class:`~allocation.AzimuthAllocator` on every thruster but ``lost`` (0-based), widened back
    to all thrusters: the lost one gets thrust 0 and keeps its azimuth.

    Parameters
    ----------
    params : VesselParams
    dt : float
        Control step [s].
    lost : int
        The lost thruster (0-based).
    alpha0 : array_like, shape (n,)
        Azimuths at the start [rad]; the lost thruster keeps its own.
    **options
        Fields of :class:`~allocation.AllocatorOptions` for the allocator on the remaining thrusters.
    """

    #: the ``follow`` flag of ``AzimuthAllocator.allocate`` is not taken: every DP demand is station keeping's
    follow_aware = False

    def __init__(self, params, dt: float, lost: int, alpha0, **options):
        tp = params.thrusters
        self.n = tp.n
        if not 0 <= int(lost) < tp.n:
            raise ValueError(f"lost: expected a thruster index 0..{tp.n - 1}, got {lost!r}")
        self.keep = [i for i in range(tp.n) if i != lost]
        self.lost = int(lost)
        reduced = dataclasses.replace(
            tp, positions_m=tuple(tp.positions_m[i] for i in self.keep),
            transit_angles_rad=tuple(tp.transit_angles_rad[i] for i in self.keep))
        self.inner = AzimuthAllocator(dataclasses.replace(params, thrusters=reduced), dt, **options)
        self.reset(alpha0)

    def reset(self, alpha=None, f=None) -> None:
        alpha = np.zeros(self.n) if alpha is None else np.asarray(alpha, dtype=float)
        self.alpha_lost = float(wrap_angle(float(alpha[self.lost])))    # wrapped as the others are
        self.inner.reset(alpha=alpha[self.keep])

    def allocate(self, tau, mode="dp", dt=None) -> AllocationResult:
        r = self.inner.allocate(tau, mode, dt)
        f = np.zeros(self.n)
        f[self.keep] = r.f
        alpha = np.full(self.n, self.alpha_lost)
        alpha[self.keep] = r.alpha
        return AllocationResult(f=f, alpha=alpha, tau=r.tau, slack=r.slack, feasible=r.feasible, ok=r.ok,
                                message=r.message)
