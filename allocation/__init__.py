"""Thrust allocation for the four azimuth thrusters of milliAmpere1.

``AzimuthAllocator(params, dt).allocate(tau, mode="dp")`` is the allocator the
closed loop uses; ``PseudoInverseAllocator`` and ``SLSQPAllocator`` are the
baselines it is compared against (see ``docs/allocation.md``).
"""
from .baselines import PseudoInverseAllocator, SLSQPAllocator
from .core import AllocationMode, AllocationResult, ModeLimits, extended_thrust_matrix, mode_limits
from .lost import LostThrusterAllocator
from .qp import (MEMORY_START, SOLVER_PREFERENCE, V1_OPTIONS, AllocatorOptions, AzimuthAllocator, Formulation,
                 pick_conic_plugin)

__all__ = [
           "MEMORY_START",
           "SOLVER_PREFERENCE",
           "V1_OPTIONS",
           "AllocationMode",
           "AllocationResult",
           "AllocatorOptions",
           "AzimuthAllocator",
           "Formulation",
           "LostThrusterAllocator",
           "ModeLimits",
           "PseudoInverseAllocator",
           "SLSQPAllocator",
           "extended_thrust_matrix",
           "mode_limits",
           "pick_conic_plugin",
]
