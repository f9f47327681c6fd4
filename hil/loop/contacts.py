"""Contacts measured in the closed loop: the hull against every scene object, every step.

:class:`ContactWatch` wraps :class:`lookout.geometry.ContactMonitor` (the
hull rectangle from the vessel parameters against the scene's quays,
buildings, piers, boats with the burning one, buoys and loose hazards) as the
loop's block: :class:`hil.loop.ClosedLoop` steps it on the *true* state of
every row (the plant's output at t_k, before anything else of the step), so
the log's ``clearance_m`` column and the events are the truth, not an
estimate.

Events (in the loop's event convention, ``t`` in seconds):

- ``contact`` (a water object: pier, boat, buoy, hazard) / ``grounding``
  (land: quay, building) when an overlap starts, with ``object`` (the
  scene key, e.g. ``boats[3]``), ``kind`` and ``depth_m`` (penetration);
- ``contact_end`` when it ends (``max_depth_m``, ``duration_s``);
- ``clearance_below`` when the signed clearance drops below the margin
  (default 1.0 m), again only after it has been back above.

:meth:`ContactWatch.summary` gives the keys :data:`CONTACT_KEYS` for
``summary.json``: ``min_clearance_m`` with ``min_clearance_object`` (and its
kind and time), ``contacts``, ``groundings``, ``time_in_contact_s``,
``max_depth_m``, ``contact_margin_m``; a contact or grounding never changes
``complete``, it is reported beside it.
"""
from __future__ import annotations

import math

from lookout.geometry import DEFAULT_MARGIN_M, ContactModel, ContactMonitor, hull_shape, obstacles_from_scene

__all__ = ["ContactWatch", "CONTACT_KEYS", "contact_watch"]

#: Keys :meth:`ContactWatch.summary` adds to ``summary.json``.
CONTACT_KEYS = ("min_clearance_m", "min_clearance_object", "min_clearance_kind", "min_clearance_t_s", "contacts",
                "groundings", "time_in_contact_s", "max_depth_m", "contact_margin_m")


class ContactWatch:
    """The contact monitor of one run (module docstring).

    Parameters
    ----------
    model : lookout.geometry.ContactModel
    margin_m : float
        Margin of the ``clearance_below`` event [m] (default 1.0).
    """

    def __init__(self, model: ContactModel, margin_m: float = DEFAULT_MARGIN_M):
        self.model = model
        self.monitor = ContactMonitor(model, margin_m=margin_m)
        self.events: list[dict] = []
        self.objects: list[str] = []         # the nearest object of every step (its scene key)
        self.last_clearance_m = math.inf

    @property
    def margin_m(self) -> float:
        return self.monitor.margin_m

    def step(self, t: float, dt: float, x) -> float:
        """Clearance [m] of the hull at the true state ``x`` (events kept in :attr:`events`)."""
        out = self.monitor.step(t, dt, {"x": x})
        for e in out["events"]:
            e = dict(e)
            e["t"] = float(e.pop("t_s"))
            self.events.append(e)
        self.last_clearance_m = float(out["clearance"].distance_m)
        self.objects.append(out["clearance"].name)
        return self.last_clearance_m

    def summary(self) -> dict:
        s = self.monitor.summary()
        out = {k: s[k] for k in CONTACT_KEYS if k in s}
        out["contact_margin_m"] = self.margin_m
        out["clearance_below_events"] = sum(1 for e in self.events if e["event"] == "clearance_below")
        return out


def contact_watch(scene, params, margin_m: float = DEFAULT_MARGIN_M) -> ContactWatch | None:
    """The :class:`ContactWatch` of a scene and the vessel ``params`` (None without a scene)."""
    if scene is None:
        return None
    return ContactWatch(ContactModel(obstacles_from_scene(scene), hull_shape(params)), margin_m=margin_m)
