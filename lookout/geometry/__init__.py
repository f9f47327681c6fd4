"""Scene geometry for contacts: obstacles in {n}, the hull outline in {b}, signed clearance and contacts.

Public API::

    obstacles = obstacles_from_scene(scene)            # ObstacleMap: quays, buildings, piers, boats, buoys, hazards
    hull = hull_shape(milliampere())                   # HullShape from the vessel parameters
    model = ContactModel(obstacles, hull)
    model.clearance([N, E, psi])                       # Clearance: signed metres and the nearest object
    model.contacts([N, E, psi])                        # overlaps with their penetration depth
    monitor = ContactMonitor(model, margin_m=1.0)      # closed-loop block: events and summary
"""
from .contact import DEFAULT_MARGIN_M, Clearance, Contact, ContactModel, ContactMonitor
from .hull import HullShape, hull_shape
from .obstacles import LAND_KINDS, Obstacle, ObstacleKind, ObstacleMap, obstacles_from_scene
from .shapes import validate_polygon

__all__ = ["Obstacle", "ObstacleKind", "ObstacleMap", "obstacles_from_scene", "LAND_KINDS", "HullShape",
           "hull_shape", "Clearance", "Contact", "ContactModel", "ContactMonitor", "DEFAULT_MARGIN_M",
           "validate_polygon"]
