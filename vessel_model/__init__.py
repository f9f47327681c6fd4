"""3-DOF Fossen model of the milliAmpere1 ferry: parameters, dynamics, plant core."""
from .angles import wrap_angle
from .config import ConfigError
from .dynamics import HULL_PARAM_NAMES, hull_derivatives, thrust_matrix, thruster_wrench
from .params import KNOT, VesselParams, load_params, milliampere
from .vessel import Plant, PlantState, Vessel, casadi_plant_step

__all__ = ["wrap_angle", "ConfigError", "HULL_PARAM_NAMES", "hull_derivatives", "thrust_matrix",
           "thruster_wrench", "KNOT", "VesselParams", "load_params", "milliampere", "Plant",
           "PlantState", "Vessel", "casadi_plant_step"]
