"""Override-timing verification and the linear analysis of the shared-control loop.

Two parts:

1. :func:`run_profiles` / :func:`timing_report`: the real :class:`hil.hmi.Arbiter`
   (gate + blend + modes) driven at a fixed control rate by a set of joystick
   profiles (single touch, hold, release, re-touch during phase-out, flicker at
   the threshold, loss of signal), with the measured figures checked against
   the schedule's formula: human weight >= 0.5 at the first active sample, full
   override ``T`` after the first touch, phase-out ``T`` after the release,
   autonomy back ``2 T`` after the release, loss of signal reverting through
   phase-out, and no step of ``tau_d`` beyond the ramp outside the joystick's
   own edges.

2. :func:`shared_heading_analysis`: the heading loop under shared control,
   linearised with python-control. The plant is the hull's N -> psi transfer
   function (sway-yaw coupled, linearised at the anomaly speed) with the
   first-order thrust lag; autonomy is the heading PID of
   :class:`guidance.HeadingController` (gains from the model); the operator is
   a proportional steerer ``N_h = K_h e_psi`` with a reaction delay (2nd-order
   Pade). For each alpha the loop is ``L = ((1 - a) C_m + (0.5 + 0.5 a) C_h) G``;
   we report closed-loop poles, gain and phase margins and stability.

3. :func:`transient_runs`: the vessel's LOS transit at the anomaly speed
   (1 kn) and the nominal speed (2 kn) on the project's closed loop (:class:`hil.loop.HmiClosedLoop`) while the
   blend switches, one run per closed-loop joystick profile, and the
   transient after the operator hands back (:func:`handback_figures`:
   heading excursion, cross-track overshoot, settling time) against
   :data:`HANDBACK_LIMITS`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path as FilePath

import numpy as np

from guidance import HeadingController, MotionDesign
from guidance.tuning import hull_statespace
from hil.hmi import (
    Arbiter,
    BlendConfig,
    DockingOperator,
    JoystickSample,
    ScriptedProfile,
    joystick_full_scale,
)
from hil.loop import HmiClosedLoop
from hil.loop.scenario import Scenario
from hil.views import roc_view
from hil.views.handback import plot_handback
from hil.views.plots import pyplot, save_figure
from vessel_model import Vessel
from vessel_model.files import atomic_write_text
from vessel_model.params import milliampere

__all__ = [
    "PROFILES",
    "ProfileRun",
    "make_profile",
    "run_profiles",
    "timing_report",
    "shared_heading_analysis",
    "HANDBACK_LIMITS",
    "TRANSIENT_PROFILES",
    "transient_profiles",
    "handback_figures",
    "handback_requirements",
    "transient_runs",
]

PROFILES = ("single_touch", "hold", "release", "retouch_phase_out", "flicker", "loss_of_signal")

#: Constant autonomy wrench used in the blend-only profiles [N, N, N m].
TAU_M = np.array([150.0, 0.0, 40.0])
#: Stick deflection of a deliberate push [-] (times the full-scale wrench).
STICK = np.array([0.5, 0.2, -0.3])


@dataclass
class ProfileRun:
    """Per-sample record of one profile through the arbiter (arrays of length n)."""

    name: str
    t: np.ndarray
    alpha: np.ndarray
    active: np.ndarray
    human_weight: np.ndarray
    tau_m: np.ndarray
    tau_h: np.ndarray
    tau_d: np.ndarray
    status: list
    events: list
    t_touch: float
    t_release: float | None


def make_profile(name: str, T: float, fs: np.ndarray, rng: np.random.Generator, threshold: float = 0.05):
    """Return ``(demand(t) -> tuple | None | NaNs, duration [s], t_touch, t_release)`` for a profile."""
    push = tuple(STICK * fs)
    zero = (0.0, 0.0, 0.0)
    t0 = 1.0
    if name == "single_touch":
        t1 = t0 + 0.3 * T
        return (lambda t: push if t0 <= t < t1 else zero), t1 + 3 * T, t0, t1
    if name == "hold":
        return (lambda t: push if t >= t0 else zero), t0 + 3 * T, t0, None
    if name == "release":
        t1 = t0 + 2 * T
        return (lambda t: push if t0 <= t < t1 else zero), t1 + 3 * T, t0, t1
    if name == "retouch_phase_out":
        t1 = t0 + 2 * T
        t2 = t1 + 1.5 * T  # halfway through the phase-out
        t3 = t2 + 2 * T
        return ((lambda t: push if (t0 <= t < t1 or t2 <= t < t3) else zero), t3 + 3 * T, t0, t1)
    if name == "flicker":
        # the stick hovers at the threshold: deflection 1 +- 15 % of tau_h_min, seeded noise
        cache = {}

        def demand(t, _cache=cache):
            if not (t0 <= t < t0 + 4 * T):
                return zero
            key = round(t, 9)
            if key not in _cache:
                _cache[key] = 1.0 + rng.uniform(-0.15, 0.15)
            return tuple(_cache[key] * threshold * fs * STICK / np.linalg.norm(STICK))

        return demand, t0 + 7 * T, t0, t0 + 4 * T
    if name == "loss_of_signal":
        t1 = t0 + 2 * T
        return (lambda t: push if t0 <= t < t1 else None), t1 + 3 * T, t0, t1
    raise ValueError(f"unknown profile {name!r}; expected one of {PROFILES}")


def run_profiles(config: BlendConfig, rate_hz: float, params=None, seed: int = 0) -> dict:
    """Drive the arbiter with every profile at ``rate_hz``; return name -> :class:`ProfileRun`."""
    dt = 1.0 / rate_hz
    rng = np.random.default_rng(seed)
    out = {}
    for name in PROFILES:
        arb = Arbiter(config, params)
        demand, duration, t_touch, t_rel = make_profile(name, config.transition_time_s, arb.full_scale, rng,
                                                        config.threshold)
        n = int(round(duration / dt)) + 1
        rec = {k: [] for k in ("t", "alpha", "active", "wh", "tm", "th", "td", "status")}
        for k in range(n):
            t = k * dt
            tau = demand(t)
            sample = None if tau is None else JoystickSample(t, tau, name)
            o = arb.step(t, dt, {"tau_m": TAU_M, "sample": sample, "alert_active": True})
            rec["t"].append(t)
            rec["alpha"].append(o["alpha"])
            rec["active"].append(o["joystick_active"])
            rec["wh"].append(o["human_weight"])
            rec["tm"].append(TAU_M.copy())
            rec["th"].append(np.array(o["tau_h"]))
            rec["td"].append(np.array(o["tau_d"]))
            rec["status"].append(o["gate_status"])
        out[name] = ProfileRun(name, np.array(rec["t"]), np.array(rec["alpha"]), np.array(rec["active"]),
                               np.array(rec["wh"]), np.array(rec["tm"]), np.array(rec["th"]),
                               np.array(rec["td"]), rec["status"], list(arb.events), t_touch, t_rel)
    return out


def _first(mask):
    idx = np.nonzero(mask)[0]
    return int(idx[0]) if idx.size else None


def _release_figures(run: ProfileRun, dt: float):
    """(phase-out start after release, autonomy after release) [s] for a run with one release."""
    k_rel = _first((run.t >= run.t_release - 1e-9) & ~run.active)
    if k_rel is None:
        return math.nan, math.nan
    t_rel = run.t[k_rel]
    after = np.arange(len(run.t)) >= k_rel
    falling = _first(after[1:] & (np.diff(run.alpha) < 0))
    zero = _first(after & (run.alpha <= 0.0))
    t_fall = run.t[falling] if falling is not None else math.nan  # last sample at the held value
    t_zero = run.t[zero] if zero is not None else math.nan
    return t_fall - t_rel, t_zero - t_rel


def timing_report(runs: dict, config: BlendConfig, rate_hz: float) -> dict:
    """Measured figures and pass/fail per requirement (the content of ``timing.json``)."""
    T = config.transition_time_s
    dt = 1.0 / rate_hz
    tol = dt + 1e-9
    figures = {}
    # 1. human weight at every first active sample of an episode (touch, re-touch, flicker)
    first_weights = []
    for run in runs.values():
        edges = np.nonzero(run.active & ~np.concatenate([[False], run.active[:-1]]))[0]
        first_weights += [float(run.human_weight[k]) for k in edges]
    hw_first = min(first_weights)
    # 2. time to full override (hold profile)
    hold = runs["hold"]
    k_touch = _first(hold.active)
    k_full = _first(hold.alpha >= 1.0)
    t_full = float(hold.t[k_full] - hold.t[k_touch]) if k_full is not None else math.nan
    # 3-4. release figures
    t_po, t_auto = _release_figures(runs["release"], dt)
    # 5. loss of signal: reverts through phase-out, alpha continuous, ends at 0
    los = runs["loss_of_signal"]
    los_po, los_auto = _release_figures(los, dt)
    los_rate = float(np.abs(np.diff(los.alpha)).max())
    lost_status = {s for s, a in zip(los.status, los.active) if not a and s != "released"}
    loss_ok = bool(los.alpha[-1] == 0.0 and los_rate <= dt / T + 1e-9 and abs(los_auto - 2 * T) <= tol
                   and lost_status & {"stale", "silent"})
    # 6. tau_d steps: the intended step at first touch, the human's own edges, everything else
    largest = 0.0
    bound = 0.0
    first_touch_step = math.nan
    expected_first = math.nan
    release_steps = []
    for run in runs.values():
        d = np.abs(np.diff(run.tau_d, axis=0)).max(axis=1)
        edge = run.active[1:] != run.active[:-1]
        dth = np.abs(np.diff(run.tau_h, axis=0)).max(axis=1)
        both = run.active[1:] & run.active[:-1]
        # ramp bound: dt/T (|tau_m| + 0.5 |tau_h|) + the human's own stick motion times its weight
        tm = np.abs(run.tau_m).max()
        th = np.abs(run.tau_h).max()
        b = dt / T * (tm + 0.5 * th) + np.where(both, run.human_weight[1:] * dth, 0.0)
        inner = ~edge
        if inner.any():
            largest = max(largest, float(d[inner].max()))
            bound = max(bound, float(b[inner].max()))
            if np.any(d[inner] > b[inner] * (1 + 1e-9) + 1e-9):
                bound = -abs(bound)  # mark a violation
        rises = np.nonzero(edge & run.active[1:])[0]
        falls = np.nonzero(edge & ~run.active[1:])[0]
        if run.name == "hold" and rises.size:
            first_touch_step = float(d[rises[0]])
            expected_first = float(np.abs(0.5 * run.tau_h[rises[0] + 1]).max())
        release_steps += [float(d[k]) for k in falls]
    step_ok = bound >= 0.0
    bound = abs(bound)
    # a little slack: the schedule also moves alpha by dt/T during the touch sample
    first_ok = abs(first_touch_step - expected_first) <= dt / T * (np.abs(TAU_M).max() + expected_first) + 1e-6
    figures.update({
        "transition_time_s": T,
        "rate_hz": rate_hz,
        "control_period_s": dt,
        "threshold": config.threshold,
        "joystick_timeout_s": config.joystick_timeout_s,
        "human_weight_first_active_sample": hw_first,
        "time_to_full_override_s": t_full,
        "phase_out_starts_after_release_s": t_po,
        "time_to_autonomy_after_release_s": t_auto,
        "loss_of_signal_reverts": loss_ok,
        "loss_of_signal_time_to_autonomy_s": los_auto,
        "largest_tau_d_step": largest,
        "largest_tau_d_step_bound": bound,
        "first_touch_tau_d_step": first_touch_step,
        "first_touch_tau_d_step_expected": expected_first,
        "release_tau_d_step_max": max(release_steps) if release_steps else 0.0,
        "largest_alpha_rate_per_s": max(float(np.abs(np.diff(r.alpha)).max()) / dt for r in runs.values()),
    })
    req = {
        "human_weight_first_active_sample": {"value": hw_first, "expected": ">= 0.5", "pass": hw_first >= 0.5},
        "time_to_full_override_s": {"value": t_full, "expected": T, "tolerance": dt,
                                    "pass": bool(abs(t_full - T) <= tol)},
        "phase_out_starts_after_release_s": {"value": t_po, "expected": T, "tolerance": dt,
                                             "pass": bool(abs(t_po - T) <= tol)},
        "time_to_autonomy_after_release_s": {"value": t_auto, "expected": 2 * T, "tolerance": dt,
                                             "pass": bool(abs(t_auto - 2 * T) <= tol)},
        "loss_of_signal_reverts": {"value": loss_ok, "expected": True, "pass": loss_ok},
        "largest_tau_d_step": {"value": largest, "expected": f"<= {bound:.6g} (ramp dt/T plus the human's own "
                                                            "stick motion), outside joystick edges",
                               "pass": bool(step_ok)},
        "first_touch_tau_d_step": {"value": first_touch_step, "expected": expected_first,
                                   "pass": bool(first_ok)},
        "alpha_rate_limit": {"value": figures["largest_alpha_rate_per_s"], "expected": f"<= {1 / T:.6g}",
                             "pass": figures["largest_alpha_rate_per_s"] <= 1 / T + 1e-6},
    }
    figures["requirements"] = req
    figures["all_pass"] = all(bool(r["pass"]) for r in req.values())
    figures["profiles"] = {name: {"events": run.events, "duration_s": float(run.t[-1])} for name, run in runs.items()}
    return figures


# --------------------------------------------------------------------------- linear analysis

def shared_heading_analysis(params=None, speed_m_s: float | None = None, human_gain: float | None = None,
                            reaction_delay_s: float = 0.4, alphas=None, design=None, full_scale=None,
                            human_rate_gain: float = 0.0) -> dict:
    """Poles and margins of the heading loop under shared control for alpha in [0, 1].

    Parameters
    ----------
    params : VesselParams, optional
    speed_m_s : float, optional
        Surge speed of the linearisation [m/s]; default the anomaly speed.
    human_gain : float, optional
        Operator's proportional gain K_h [N m / rad]; default: the docking
        operator model's heading gain (stick per rad) times the full-scale yaw
        moment of the joystick.
    reaction_delay_s : float
        Operator reaction delay [s] (2nd-order Pade approximation).
    human_rate_gain : float
        Optional yaw-rate feedback of the operator K_r [N m s / rad]
        (``N_h = K_h e_psi - K_r r``); 0 is the pure proportional steerer.
    alphas : sequence of float, optional
        Alpha grid; default 0, 0.1, ..., 1.
    design : MotionDesign, optional
        Heading loop design of the autonomy.

    Returns
    -------
    dict
        ``alpha`` list and per alpha: ``poles`` (real, imag pairs), ``stable``,
        ``gain_margin_db``, ``phase_margin_deg``, ``crossover_rad_s``;
        plus the models' parameters.
    """
    import control

    p = params or milliampere()
    U = p.speeds.anomaly_m_s if speed_m_s is None else float(speed_m_s)
    # trim: the surge force that holds U (pure surge, from the model's damping)
    xdot = Vessel(p).derivatives(np.array([0, 0, 0, U, 0, 0.0]), np.zeros(3))
    X_trim = -float(xdot[3]) * p.hull.m11  # pure surge: m11 u_dot = X - d11(u) u
    ss = hull_statespace(p, x0=[0, 0, 0, U, 0, 0], tau0=[X_trim, 0, 0])
    G = control.ss2tf(ss[2, 2])  # N -> psi
    s = control.tf("s")
    Tt = p.thrusters.thrust_time_constant_s
    G = G / (Tt * s + 1)
    d = design or MotionDesign()
    hc = HeadingController(p, d.heading, d.heading_reference)
    Tf = 0.5  # derivative filter [s]
    C_m = hc.kp + hc.ki / s + hc.kd * s / (Tf * s + 1)
    fs = joystick_full_scale(p) if full_scale is None else np.asarray(full_scale, dtype=float)
    if human_gain is None:
        human_gain = DockingOperator.heading_gain * float(fs[2])
    num, den = control.pade(reaction_delay_s, 2)
    C_h = (float(human_gain) + float(human_rate_gain) * s / (Tf * s + 1)) * control.tf(num, den)
    grid = np.linspace(0.0, 1.0, 11) if alphas is None else np.asarray(alphas, dtype=float)
    rows = []
    for a in grid:
        C = (1.0 - a) * C_m + (0.5 + 0.5 * a) * C_h
        L = control.minreal(C * G, verbose=False)
        cl = control.feedback(L, 1)
        poles = np.asarray(cl.poles())
        gm, pm, wg, wc = control.margin(L)
        rows.append({
            "alpha": float(a),
            "human_weight": float(0.5 + 0.5 * a),
            "autonomy_weight": float(1.0 - a),
            "poles": [[float(z.real), float(z.imag)] for z in sorted(poles, key=lambda z: (z.real, z.imag))],
            "stable": bool(np.all(poles.real < 0.0)),
            "slowest_pole_real": float(poles.real.max()),
            "gain_margin_db": float(20 * np.log10(gm)) if np.isfinite(gm) and gm > 0 else None,
            "phase_margin_deg": float(pm) if np.isfinite(pm) else None,
            "crossover_rad_s": float(wc) if np.isfinite(wc) else None,
        })
    return {
        "loop": "heading (N -> psi, sway-yaw coupled, thrust lag)",
        "speed_m_s": U,
        "autonomy_pid": {"kp": hc.kp, "ki": hc.ki, "kd": hc.kd, "derivative_filter_s": Tf},
        "human_gain_nm_per_rad": float(human_gain),
        "human_rate_gain_nms_per_rad": float(human_rate_gain),
        "reaction_delay_s": float(reaction_delay_s),
        "rows": rows,
        "all_stable": all(r["stable"] for r in rows),
    }


# --------------------------------------------------------------------------- outputs

def write_json_atomic(path, obj) -> None:
    """Write ``obj`` as JSON to ``path`` through a temporary name and a rename."""
    import json

    atomic_write_text(path, json.dumps(obj, indent=2, default=_json_default) + "\n")


def _json_default(o):
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, np.bool_):
        return bool(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    if hasattr(o, "value"):
        return o.value
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


def plot_profiles(runs: dict, config: BlendConfig, path) -> None:
    """Alpha, human weight and one wrench axis per profile (one panel each)."""
    plt = pyplot()

    T = config.transition_time_s
    names = list(runs)
    fig, axes = plt.subplots(len(names), 1, figsize=(9, 2.1 * len(names)), sharex=False)
    for ax, name in zip(np.atleast_1d(axes), names):
        r = runs[name]
        ax.fill_between(r.t, 0, 1, where=r.active, color="tab:orange", alpha=0.15, step="post",
                        label="joystick active")
        ax.plot(r.t, r.alpha, color="k", lw=1.6, label="alpha")
        ax.plot(r.t, np.where(r.active, r.human_weight, 0.0), color="tab:blue", lw=1.2, ls="--",
                label="human weight")
        ax.plot(r.t, 1 - r.alpha, color="tab:red", lw=1.2, ls="--", label="autonomy weight")
        ax2 = ax.twinx()
        ax2.plot(r.t, r.tau_d[:, 0], color="tab:green", lw=1.0, alpha=0.8, label="tau_d X")
        ax2.set_ylabel("tau_d X [N]", color="tab:green", fontsize=8)
        ax2.tick_params(axis="y", labelsize=7, colors="tab:green")
        if r.t_release is not None:
            ax.axvline(r.t_release, color="0.4", lw=0.8, ls=":")
            ax.axvline(r.t_release + T, color="0.6", lw=0.8, ls=":")
        ax.set_ylim(-0.05, 1.1)
        ax.set_title(name.replace("_", " "), fontsize=9, loc="left")
        ax.set_ylabel("weight [-]", fontsize=8)
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[0].legend(loc="upper right", fontsize=7, ncol=4)
    np.atleast_1d(axes)[-1].set_xlabel("time [s]")
    fig.suptitle(f"Override blend against joystick profiles (T = {T:g} s, threshold {config.threshold:g})",
                 fontsize=10)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


def plot_linear(analyses: dict, path) -> None:
    """Phase margin, gain margin and slowest closed-loop pole vs alpha, per operator model."""
    plt = pyplot()

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for label, an in analyses.items():
        a = [r["alpha"] for r in an["rows"]]
        pm = [np.nan if r["phase_margin_deg"] is None else r["phase_margin_deg"] for r in an["rows"]]
        gm = [np.nan if r["gain_margin_db"] is None else r["gain_margin_db"] for r in an["rows"]]
        sp = [r["slowest_pole_real"] for r in an["rows"]]
        axes[0].plot(a, pm, "o-", label=label)
        axes[1].plot(a, gm, "o-", label=label)
        axes[2].plot(a, sp, "o-", label=label)
    for ax, title, unit in zip(axes, ("phase margin", "gain margin", "slowest closed-loop pole"),
                               ("[deg]", "[dB]", "Re [1/s]")):
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xlabel("alpha")
        ax.set_ylabel(unit)
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("Heading loop under shared control: (1-a) PID + (0.5+0.5a) operator, reaction delay "
                 f"{next(iter(analyses.values()))['reaction_delay_s']:g} s", fontsize=10)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


# --------------------------------------------------------------------------- closed-loop transients and hand-back

#: Bounds of the hand-back transient at the anomaly speed (issue 16): heading excursion [deg], cross-track
#: overshoot [m], settling time [s] into the band |e| < ``settle_band_m``.
HANDBACK_LIMITS = {"heading_excursion_deg": 5.0, "cross_track_overshoot_m": 0.3, "settling_time_s": 30.0,
                   "settle_band_m": 0.1}

#: The closed-loop joystick profiles of :func:`transient_runs` (the blend profiles with a hand-back).
TRANSIENT_PROFILES = ("push_release", "single_touch", "retouch", "flicker", "loss_of_signal")


def transient_profiles(T: float, full_scale, threshold: float, seed: int = 0, t0: float = 10.0) -> dict:
    """Closed-loop operator profiles as :class:`hil.hmi.ScriptedProfile` segment lists.

    The push is a sideways nudge to starboard with a little turn
    (``[0, 0.1, 0.04]`` times the full-scale wrench), from ``t0``:
    ``push_release`` held ``T + 2`` s (full override reached, then held);
    ``single_touch`` for ``0.3 T``; ``retouch``: the push again halfway
    through the phase-out; ``flicker``: for ``4 T`` the stick hovers at the
    threshold (deflection 1 +- 15 % of ``threshold``, seeded, a new value
    every 0.1 s); ``loss_of_signal``: the link drops at the release time of
    ``push_release``.

    Returns
    -------
    dict
        name -> (segments, t_release [s])
    """
    fs = np.asarray(full_scale, dtype=float)
    stick = np.array([0.0, 0.1, 0.04])
    push = (stick * fs).tolist()
    t_rel = t0 + T + 2.0
    rng = np.random.default_rng(seed)
    flicker = []
    t_end = t0 + 4 * T
    k = 0
    while t0 + 0.1 * k < t_end - 1e-9:
        s = 1.0 + rng.uniform(-0.15, 0.15)
        a, b = t0 + 0.1 * k, min(t0 + 0.1 * (k + 1), t_end)
        flicker.append({"start_s": a, "end_s": b, "tau_h": (s * threshold * stick / np.linalg.norm(stick) * fs).tolist()})
        k += 1
    return {
        "push_release": ([{"start_s": t0, "end_s": t_rel, "tau_h": push}], t_rel),
        "single_touch": ([{"start_s": t0, "end_s": t0 + 0.3 * T, "tau_h": push}], t0 + 0.3 * T),
        "retouch": ([{"start_s": t0, "end_s": t_rel, "tau_h": push},
                     {"start_s": t_rel + 1.5 * T, "end_s": t_rel + 2.5 * T, "tau_h": push}], t_rel),
        "flicker": (flicker, t_end),
        "loss_of_signal": ([{"start_s": t0, "end_s": t_rel, "tau_h": push},
                            {"start_s": t_rel, "end_s": 1e9, "signal": "lost"}], t_rel),
    }


def handback_figures(t, psi, cross_track, course, events, limits: dict | None = None) -> dict:
    """The transient after the operator's last hand-back, measured on the true track.

    The hand-back instant ``t_h`` is the start of the last phase-out (the
    ``phase_out_start_s`` of the last ``released`` event): from there the
    autonomy's weight grows back and it keeps authority to the end of the
    run. With ``dpsi = wrap(psi - course)`` the heading relative to the path
    and ``e`` the cross-track error (positive to starboard):

    - ``heading_excursion_deg``: how far ``dpsi`` leaves, after ``t_h``, the
      interval between its value at ``t_h`` and 0 (the turn from where the
      operator left the bow back to the path course is the recovery itself;
      a swing past the course, or further away than the operator left it, is
      the excursion);
    - ``cross_track_overshoot_m``: the largest crossing to the far side of
      the path after the largest |e| since ``t_h`` (0 if it never crosses);
    - ``settling_time_s``: from ``t_h`` to the last sample with |e| >=
      ``settle_band_m``; None if |e| is still outside the band in the last
      10 s of the run (not settled).

    Parameters
    ----------
    t, psi, cross_track, course : ndarray, shape (n,)
        Time [s], true heading [rad], LOS cross-track error [m] and the
        active leg's course [rad] per sample.
    events : list of dict
        The arbiter's events.
    limits : dict, optional
        :data:`HANDBACK_LIMITS` by default.

    Returns
    -------
    dict
        The figures above, ``t_handback_s``, the values at ``t_h``, ``peak_cross_track_m``,
        ``max_heading_deviation_deg``, ``t_autonomy_resumed_s``, per-figure ``pass`` and ``all_pass``;
        ``{"handback": None}`` when the run has no hand-back.
    """
    lim = dict(HANDBACK_LIMITS if limits is None else limits)
    rel = [e for e in events if e["event"] == "released"]
    if not rel:
        return {"handback": None, "reason": "no release in this run"}
    t_h = float(rel[-1].get("phase_out_start_s", rel[-1]["t"]))
    resumed = [e["t"] for e in events if e["event"] == "autonomy_resumed" and e["t"] >= t_h - 1e-9]
    k = np.asarray(t) >= t_h - 1e-9
    tt = np.asarray(t)[k]
    dpsi = np.degrees(np.angle(np.exp(1j * (np.asarray(psi)[k] - np.asarray(course)[k]))))
    e = np.asarray(cross_track)[k]
    a = float(dpsi[0])
    excursion = max(0.0, float(dpsi.max()) - max(a, 0.0), min(a, 0.0) - float(dpsi.min()))
    kp = int(np.argmax(np.abs(e)))
    side = math.copysign(1.0, e[kp]) if e[kp] != 0 else 1.0
    overshoot = max(0.0, float((-side * e[kp:]).max()))
    outside = np.nonzero(np.abs(e) >= lim["settle_band_m"])[0]
    if outside.size == 0:
        settle = 0.0
    elif tt[outside[-1]] >= tt[-1] - 10.0:
        settle = None
    else:
        settle = float(tt[outside[-1] + 1] - t_h)
    out = {
        "t_handback_s": t_h,
        "handbacks_s": [float(r.get("phase_out_start_s", r["t"])) for r in rel],
        "t_autonomy_resumed_s": float(resumed[0]) if resumed else None,
        "heading_deviation_at_handback_deg": a,
        "cross_track_at_handback_m": float(e[0]),
        "peak_cross_track_m": float(e[kp]),
        "max_heading_deviation_deg": float(np.abs(dpsi).max()),
        "heading_excursion_deg": excursion,
        "cross_track_overshoot_m": overshoot,
        "settling_time_s": None if settle is None else round(settle, 6),
        "settle_band_m": lim["settle_band_m"],
        "observed_after_handback_s": float(tt[-1] - t_h),
    }
    ok = {"heading_excursion_deg": excursion <= lim["heading_excursion_deg"],
          "cross_track_overshoot_m": overshoot <= lim["cross_track_overshoot_m"],
          "settling_time_s": settle is not None and settle <= lim["settling_time_s"]}
    out["limits"] = {key: lim[key] for key in ok}
    out["pass"] = ok
    out["all_pass"] = all(ok.values())
    return out


def speed_key(speed_kn: float) -> str:
    """Name of a speed in the reports: ``"1kn"``, ``"2kn"``, ``"1.5kn"``."""
    return f"{float(speed_kn):g}kn"


def transient_runs(config: BlendConfig, rate_hz: float, out_dir, params=None, design=None,
                   profiles=TRANSIENT_PROFILES, seed: int = 0, limits: dict | None = None,
                   speeds_kn=None) -> dict:
    """LOS transit while the blend switches, at each speed; hand-back figures and plots.

    One run of :class:`hil.loop.HmiClosedLoop` (plant, navigation, LOS,
    allocation, the real arbiter; no scene, no alert) per profile of
    :func:`transient_profiles` and speed, on a straight path north. Per run:
    the events, the largest cross-track error and heading deviation, the
    cross-track error when autonomy resumed, the largest step of tau_d
    outside the joystick's edges, and the hand-back figures of
    :func:`handback_figures` under ``"handback"``. The bounds ``limits``
    hold at every speed: the anomaly speed (1 kn, below the DP hand-over
    speed) and the nominal transit speed (2 kn, above it), the defaults of
    ``speeds_kn``. Writes ``transients_los.png`` (the whole runs at the
    first speed), ``transients_los_<speed>.png`` for the others and
    ``handback.png`` (the transient after the hand-back against its bounds,
    one column per speed) to ``out_dir``.

    Returns
    -------
    dict
        ``runs`` (speed key -> profile -> figures; keys of :func:`speed_key`),
        ``handback`` (per speed key: worst figure over the profiles and
        pass/fail against ``limits``), ``speeds_kn``, ``plots``,
        ``speed_m_s`` (of the first speed), ``push_tau_h``.
    """
    p = params or milliampere()
    lim = dict(HANDBACK_LIMITS if limits is None else limits)
    speeds = [float(v) for v in ((p.speeds.anomaly_kn, p.speeds.nominal_kn) if speeds_kn is None else speeds_kn)]
    speeds_key = [speed_key(v) for v in speeds]
    if not speeds or not all(math.isfinite(v) and v > 0 for v in speeds) or len(set(speeds_key)) != len(speeds):
        raise ValueError(f"speeds_kn: expected distinct positive speeds in kn, got {speeds_kn!r}")
    dt = 1.0 / rate_hz
    T = config.transition_time_s
    fs = Arbiter(config, p).full_scale
    t0 = 10.0
    table = transient_profiles(T, fs, config.threshold, seed=seed, t0=t0)
    unknown = [n for n in profiles if n not in table]
    if unknown:
        raise ValueError(f"unknown transient profile(s) {unknown}; expected some of {list(table)}")
    duration = t0 + 8 * T + 90.0

    def scenario(speed_kn):
        u0 = speed_kn * p.speeds.anomaly_m_s / p.speeds.anomaly_kn
        return Scenario.from_dict({
            "name": "override_transient", "duration_s": duration, "dt_s": dt, "seed": 1,
            "initial": {"north_m": 0.0, "east_m": 0.0, "heading_deg": 0.0, "u_m_s": u0},
            "control": {"mode": "path", "waypoints": [[0.0, 0.0], [u0 * duration + 50.0, 0.0]],
                        "speed_kn": speed_kn}}, source="override-timing transient")

    out_dir = FilePath(out_dir)
    results, logs, courses, summaries = {}, {}, {}, {}
    plots = []
    for kn, key in zip(speeds, speeds_key):
        sc = scenario(kn)
        results[key], logs[key], courses[key] = {}, {}, {}
        for name in profiles:
            segs, t_rel = table[name]
            arb = Arbiter(config, p)
            loop = HmiClosedLoop(sc, arb, operator=ScriptedProfile.from_list(segs, "override-timing"), params=p,
                                 design=design)
            loop.run(progress=False)
            log = loop.log
            td = np.column_stack([log["tau_d_x"], log["tau_d_y"], log["tau_d_n"]])
            ev = {e["event"]: e["t"] for e in reversed(arb.events)}
            t = log["t"]
            course = np.asarray(loop.motion.path.leg_angles)[np.clip(log["wp_index"].astype(int) - 1, 0, None)]
            res = {"events": arb.events, "speed_kn": kn,
                   "max_cross_track_m": float(np.nanmax(np.abs(log["cross_track_m"]))),
                   "max_heading_deviation_deg": float(np.degrees(np.abs(np.unwrap(log["psi"]))).max()),
                   "t_release_s": t_rel}
            if "autonomy_resumed" in ev:
                after = t >= ev["autonomy_resumed"]
                e_after = np.abs(log["cross_track_m"][after])
                res["cross_track_at_autonomy_resumed_m"] = float(e_after[0]) if e_after.size else None
            d = np.abs(np.diff(td, axis=0)).max(axis=1)
            edge = np.diff(log["joystick_active"]) != 0
            inner = ~edge & (t[1:] >= 0.5 * t0)  # after the autopilots' start-up transient
            res["largest_tau_d_step_outside_edges"] = float(d[inner].max()) if inner.any() else 0.0
            res["handback"] = handback_figures(t, log["psi"], log["cross_track_m"], course, arb.events, lim)
            logs[key][name] = (log, arb.events)
            courses[key][name] = course
            results[key][name] = res
        path = out_dir / ("transients_los.png" if key == speeds_key[0] else f"transients_los_{key}.png")
        roc_view.plot_transients(logs[key], config, path, speed_kn=kn)
        plots.append(path.name)
        figs = [r["handback"] for r in results[key].values() if r["handback"].get("handback", True) is not None]
        worst = {}
        for fig_key in ("heading_excursion_deg", "cross_track_overshoot_m", "settling_time_s"):
            vals = [f[fig_key] for f in figs]
            worst[fig_key] = None if any(v is None for v in vals) else (max(vals) if vals else None)
        summaries[key] = {"speed_kn": kn,
                          "limits": {k: lim[k] for k in ("heading_excursion_deg", "cross_track_overshoot_m",
                                                         "settling_time_s")},
                          "settle_band_m": lim["settle_band_m"], "worst": worst,
                          "all_pass": bool(figs) and all(f["all_pass"] for f in figs)}
    plot_handback(logs, courses, results, lim, out_dir / "handback.png")
    plots.append("handback.png")
    return {"runs": results, "handback": summaries, "speeds_kn": speeds, "plots": plots,
            "speed_m_s": speeds[0] * p.speeds.anomaly_m_s / p.speeds.anomaly_kn,
            "push_tau_h": table["push_release"][0][0]["tau_h"]}


def handback_requirements(transients: dict) -> dict:
    """The hand-back bounds as ``timing.json`` requirements, one per figure and speed (worst over the profiles).

    Keys ``handback_<speed>_<figure>``, e.g. ``handback_2kn_heading_excursion_deg``.
    """
    req = {}
    for key, s in transients["handback"].items():
        for fig_key, unit in (("heading_excursion_deg", "deg"), ("cross_track_overshoot_m", "m"),
                              ("settling_time_s", "s")):
            worst = s["worst"][fig_key]
            fails = [n for n, r in transients["runs"][key].items()
                     if r["handback"].get("pass") is not None and not r["handback"]["pass"][fig_key]]
            req[f"handback_{key}_{fig_key}"] = {
                "value": worst,
                "expected": f"<= {s['limits'][fig_key]:g} {unit} after the hand-back at {s['speed_kn']:g} kn "
                            "in every closed-loop profile",
                "pass": not fails and worst is not None, "failing_profiles": fails}
    return req
