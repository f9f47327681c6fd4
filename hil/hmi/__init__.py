"""Human in the loop: override blend, alpha schedule, operator inputs and modes.

Public API::

    from hil.hmi import (BlendConfig, OverrideBlend, AlphaSchedule, BlendPhase, blend_wrench,
                         joystick_full_scale, Arbiter, Mode, ModeLog, classify,
                         JoystickSample, JoystickGate, ScriptedProfile, DockingOperator,
                         UdpJoystick, encode_datagram)

:class:`hil.hmi.joystick.PygameJoystick` needs the optional ``joystick`` extra
and is imported from its module.
"""
from hil.hmi.arbiter import Arbiter
from hil.hmi.blend import (
                     AlphaSchedule,
                     BlendConfig,
                     BlendPhase,
                     OverrideBlend,
                     blend_wrench,
                     joystick_full_scale,
)
from hil.hmi.inputs import (
                     DockingOperator,
                     GateStatus,
                     JoystickGate,
                     JoystickSample,
                     NullInput,
                     ProfileSegment,
                     ScriptedProfile,
)
from hil.hmi.modes import Mode, ModeLog, ModeTransition, classify
from hil.hmi.udp import DatagramError, UdpJoystick, decode_datagram, encode_datagram

__all__ = [
    "Arbiter", "AlphaSchedule", "BlendConfig", "BlendPhase", "OverrideBlend", "blend_wrench",
    "joystick_full_scale", "DockingOperator", "GateStatus", "JoystickGate", "JoystickSample", "NullInput",
    "ProfileSegment", "ScriptedProfile", "Mode", "ModeLog", "ModeTransition", "classify",
    "DatagramError", "UdpJoystick", "decode_datagram", "encode_datagram",
]
