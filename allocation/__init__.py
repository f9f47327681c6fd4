"""Thrust allocation for the four azimuth thrusters of milliAmpere1."""
from .core import AllocationMode, AllocationResult, ModeLimits, mode_limits
from .qp import AllocatorOptions, AzimuthAllocator, Formulation

__all__ = ["AllocationMode", "AllocationResult", "ModeLimits", "mode_limits", "AllocatorOptions",
           "AzimuthAllocator", "Formulation"]
