"""The supervisor's BEV and runtime shield, and the bev-mode candidates (a part of :class:`hil.supervisor.Supervisor`).

:class:`BevShieldMixin` holds the methods of the supervisor that keep the BEV
fused (:class:`lookout.bev.BevPerception`), run the safety shield
(:mod:`hil.supervisor.shield`) on the order in force and, in
``perception.mode: bev``, make the frame's candidates all around the vessel
(:mod:`hil.supervisor.bev_mode`). The state they use is set up by
``Supervisor.__init__``; see that class for the flow.
"""
from __future__ import annotations

import dataclasses
import math
import time

import numpy as np

from hil.hmi.modes import Mode
from hil.supervisor.bev_mode import metric_candidate_set
from hil.supervisor.orders import Order
from hil.supervisor.shield import SafetyShield
from lookout.bev import BevPerception, generate_around, render_bev
from lookout.overlay import draw_overlay
from vessel_model.angles import wrap_angle

__all__ = ["BevShieldMixin"]


class BevShieldMixin:
    """BEV fusion, the shield's step and the bev-mode candidates of the supervisor (module docstring)."""

    def _bev_candidates(self, t, pose_true, render, mask):
        """bev mode: fuse this frame, gate the maneuvers all around the vessel on the BEV, number them in
        both images (:mod:`hil.supervisor.bev_mode`). An untrusted BEV offers no candidate (keep station)."""
        pc = self.perception_config
        self._bev_step(t, 0.0, pose_true, None, force=True)
        self.bev.step(t, 0.0, {"pose": pose_true, "image": render.image, "water_mask": mask, "camera": render.camera})
        mset = generate_around(self.bev.grid, self.hull, pose_true, pc.around)
        if not self.bev.trusted(t):
            self._event(t, "bev_untrusted", reason="no healthy range sensor within its stale time: keep station")
            mset = dataclasses.replace(mset, candidates=())
        cands, visible = metric_candidate_set(mset, render.camera)
        overlay = draw_overlay(render.image, visible)
        bev_img = render_bev(self.bev.grid, pose_true, self.hull, mset.candidates, size_px=render.image.shape[0])
        return cands, overlay, bev_img, mset

    # ------------------------------------------------------------------ BEV and shield
    @property
    def bev_mode(self) -> bool:
        return self.perception_config.mode == "bev"

    def _bev_step(self, t: float, dt: float, pose_true, mode, force: bool = False) -> None:
        """Fuse the range sensors (class docstring): in the background before an alert, at their rates while
        the autonomy handles one, not while the operator has full authority. ``force``: fuse now (a frame)."""
        if self._obstacles is None or not (self.config.shield or self.bev_mode):
            return
        handling = self._alert_active and self.order is not Order.VOYAGE and mode is not Mode.MANUAL
        if not handling and not force:
            if mode is Mode.MANUAL or t < self._next_background_t - 1e-9:
                return
            self._next_background_t = float(t) + self.perception_config.background_period_s
            if self.bev is not None:
                self.bev.reset()                   # the sensors' schedule restarts: one scan each, now
            self._bev_rate = False
        elif not self._bev_rate and self.bev is not None:
            self.bev.reset()                       # from the background to the sensors' own rates
            self._bev_rate = True
        if self.bev is None:
            self.bev = BevPerception(self.bev_config, self.hull, pose_true[:2], self._obstacles, seed=self.seed)
            self._bev_t0 = float(t)
            if self.config.shield:
                self.shield = SafetyShield(self.bev, self.hull, self.config.shield_config())
        elif t - self._bev_last > self.bev_config.stale_s:
            self._bev_t0 = float(t)                # fused again after a gap (the operator had it all)
        self._bev_last = float(t)
        out = self.bev.step(t, dt, {"pose": pose_true})
        for e in out["events"]:
            e = dict(e)
            self._event(e.pop("t_s"), e.pop("event"), **e)

    def _shield_step(self, t: float, pose, nu, mode) -> bool:
        """The shield's check of the order in force (:mod:`hil.supervisor.shield`); True when it stopped it.

        Not while the operator has full authority (MANUAL: the autonomy's share is zero and the BEV is
        not fused); a hold is not judged in the first second of the BEV (one scan is not yet "free").
        """
        sh = self.shield
        if (sh is None or not self._alert_active or self.order is Order.VOYAGE or mode is Mode.MANUAL
                or t < self._next_shield_t - 1e-9):
            return False
        self._next_shield_t = float(t) + sh.config.period_s
        # a station the shield set is a hold (its heading is the one of the stop, not a turn to look)
        own = self._shield_station is not None and self.station is self._shield_station
        turning = (self.order is Order.FALLBACK_STATION and self.station is not None and not own
                   and abs(float(wrap_angle(self.station[2] - pose[2]))) > math.radians(5.0))
        if self.order is Order.FALLBACK_PATH and self.path is not None:
            kind = "path"
        elif turning:
            kind = "turn"
        else:
            kind = "hold"
        c, s_ = math.cos(pose[2]), math.sin(pose[2])
        nu_xy = np.zeros(2) if self._nu is None else self._nu[:2]
        v_n = np.array([c * nu_xy[0] - s_ * nu_xy[1], s_ * nu_xy[0] + c * nu_xy[1]])
        t0, c0 = time.perf_counter(), time.thread_time()
        verdict = sh.check(t, pose, v_n, kind, waypoints=None if self.path is None else self.path.waypoints,
                           heading_rad=None if self.station is None else float(self.station[2]))
        sh.check_wall_s += time.perf_counter() - t0
        sh.check_cpu_s += time.thread_time() - c0
        if verdict.clear:
            return False
        info = dict(reason=verdict.reason, track=verdict.track, blocked_at_m=verdict.blocked_at_m,
                    min_clearance_m=verdict.min_clearance_m, stopping_distance_m=verdict.stopping_distance_m,
                    pose=np.asarray(pose).tolist(), speed_m_s=float(np.hypot(*nu_xy)))
        if kind == "hold":   # already holding: nothing safer to order; say it once per order
            if self._alarmed_order is not self.order and t - self._bev_t0 >= 1.0:
                self._alarmed_order = self.order
                self._event(t, "shield_alarm", order=self.order.value, **info)
            return False
        stopped = self.order.value
        self._set(Order.FALLBACK_STATION, None, np.array(pose, dtype=float))
        self._shield_station = self.station
        self._alarmed_order = self.order
        redecide = self.config.replan_period_s is not None and self._replan_pending is None
        if redecide:
            self._next_frame_t = float(t)          # a fresh frame at once: the re-decision
        self._event(t, "shield_stop", order=stopped, action="hold", redecision=redecide, **info)
        return True
