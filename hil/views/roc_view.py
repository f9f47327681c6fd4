"""The ROC view of the demo and its plots.

ROC frames (what a remote operator would see): the camera image rendered at
the vessel's true pose, with

- a persistent mode/authority banner on top (mode name in its colour, the
  operator's and the autonomy's weights, the current order, time and speed);
- the numbered candidate overlay at the alert, the highlighted choice when
  the decision arrives, and afterwards the chosen corridor (the frozen world
  polyline, widened by the beam, projected into the current view);
- a label at each hazard with its kind, distance and bearing (relative to
  the bow, and true), or an edge arrow when the hazard is out of view;
- an authority bar (alpha) at the bottom.

Frames are taken at the run's events (a handful, not a video) and written as
PNGs plus one animated GIF (imageio).

Plots: map (voyage plan, frozen candidates, fallback path, track coloured by
mode, hazards, quays, dock), alpha and the three wrenches over time, and the
thrusters (:func:`hil.views.plots.plot_thrusters`).
"""
from __future__ import annotations

import math
from pathlib import Path as FilePath

import cv2
import numpy as np

from hil.loop import MODE_CODES
from hil.loop.log import MODE_CODES as MOTION_CODES
from hil.supervisor import ORDER_CODE as ORDER_CODES
from hil.supervisor import Order
from hil.supervisor.bev_mode import side_by_side
from hil.views.plots import place_labels, plot_thrusters, pyplot, save_figure, vessel_outline
from lookout.camera import world_to_body
from lookout.overlay import draw_choice, draw_overlay
from lookout.scenes import render_scene
from vessel_model import KNOT, milliampere
from vessel_model.files import atomic_path

__all__ = ["MODE_COLOURS", "write_demo_plots", "write_roc_frames", "plot_transients", "annotate_frame",
           "frame_times"]

#: RGB colours of the modes (banner and plots)
MODE_COLOURS = {"AUTONOMY": (40, 150, 70), "FALLBACK": (230, 150, 20), "SHARED": (40, 110, 210),
                "MANUAL": (200, 40, 40)}
MODE_NAMES = tuple(m.value for m, _ in sorted(MODE_CODES.items(), key=lambda mc: mc[1]))  # by code
ORDER_TEXT = {ORDER_CODES[Order.VOYAGE]: "voyage plan",
              ORDER_CODES[Order.HOLD_AT_ALERT]: "holding station: selector deciding",
              ORDER_CODES[Order.FALLBACK_PATH]: "fallback path",
              ORDER_CODES[Order.FALLBACK_STATION]: "fallback: station keeping",
              ORDER_CODES[Order.HOLD_AT_RELEASE]: "holding where the operator released"}


def _save_png(path, rgb) -> None:
    with atomic_path(path) as tmp:
        if not cv2.imwrite(tmp, cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)):
            raise OSError(f"could not write {path}")


def _mpl(c):
    return tuple(v / 255.0 for v in c)


# --------------------------------------------------------------------------- plots

def _mode_spans(t, codes):
    """Contiguous (t0, t1, code) spans of a mode-code series."""
    spans = []
    if len(t) == 0:
        return spans
    k0 = 0
    for k in range(1, len(t) + 1):
        if k == len(t) or codes[k] != codes[k0]:
            spans.append((t[k0], t[min(k, len(t) - 1)], int(codes[k0])))
            k0 = k
    return spans


def _draw_piers_and_boats(ax, scene) -> None:
    """Piers (widened centre lines) and moored boats (hull outlines) of ``scene`` on a map axis (east, north)."""
    from matplotlib.patches import Polygon

    for pr in scene.piers:
        s, e = np.asarray(pr.start), np.asarray(pr.end)
        d = (e - s) / max(np.linalg.norm(e - s), 1e-9)
        nrm = np.array([-d[1], d[0]]) * pr.width_m / 2
        poly = np.array([s + nrm, e + nrm, e - nrm, s - nrm])
        ax.add_patch(Polygon(poly[:, ::-1], closed=True, fc=(0.62, 0.5, 0.38), ec="0.4", lw=0.6, zorder=1))
    for b in scene.boats:
        o = vessel_outline(b.position[0], b.position[1], b.heading, b.length_m, b.beam_m)
        ax.fill(o[:, 0], o[:, 1], color="0.6", zorder=2)


def plot_map(loop, setup, supervisor, events, path) -> None:
    """Map in {n}: voyage plan, candidates, fallback path, track by mode, hazards, quays, dock."""
    plt = pyplot()
    from matplotlib.patches import Circle, Polygon

    log = loop.log
    scene = setup.scene
    fig, ax = plt.subplots(figsize=(8.5, 8.5))
    for q in scene.quays:
        poly = np.asarray(q.polygon)
        ax.add_patch(Polygon(poly[:, ::-1], closed=True, fc="0.82", ec="0.55", lw=0.8, zorder=1))
    _draw_piers_and_boats(ax, scene)
    avoid = scene.ground_truth.avoid_radius_m
    for h in scene.hazards:
        ax.plot(h.position[1], h.position[0], marker="*", ms=18, color="tab:red", mec="k", zorder=6)
        ax.annotate(h.kind.value.upper(), (h.position[1], h.position[0]), xytext=(8, -14),
                    textcoords="offset points", color="tab:red", fontsize=9, weight="bold")
        if avoid:
            ax.add_patch(Circle((h.position[1], h.position[0]), avoid, fill=False, ls=":", ec="tab:red",
                                lw=1.0, zorder=3))
    wp = np.asarray(setup.scenario.path.waypoints)
    ax.plot(wp[:, 1], wp[:, 0], "k--", lw=1.3, label="voyage plan (unchanged)", zorder=4)
    ax.plot(wp[:, 1], wp[:, 0], "ko", ms=4, zorder=4)
    p = supervisor.perception
    if p is not None:
        first = True
        for cid, poly in p.plan.paths.items():
            ax.plot(poly[:, 1], poly[:, 0], "-", color="0.55", lw=0.7, alpha=0.8, zorder=3,
                    label="frozen candidates" if first else None)
            first = False
        for j, e in enumerate(e for e in events if e["event"] in ("fallback_started", "fallback_replaced")):
            if e["event"] == "fallback_replaced" and e.get("path"):
                fw = np.asarray(e["path"])
                ax.plot(fw[:, 1], fw[:, 0], "--", color="tab:purple", lw=1.4, alpha=0.7, zorder=4,
                        label="re-decided fallback paths" if j == 1 else None)
        for e in events:
            if e["event"] == "fallback_replaced":
                k = min(int(round(e["t"] / loop.dt)), len(log["t"]) - 1)
                ax.plot(log["east"][k], log["north"][k], "D", color="tab:purple", ms=5, zorder=7)
                ax.annotate(f"re-decision {e['t']:.0f} s: {e['choice_id']}", (log["east"][k], log["north"][k]),
                            xytext=(6, 4), textcoords="offset points", fontsize=6.5, color="tab:purple", zorder=8)
        started = next((e for e in events if e["event"] == "fallback_started"), None)
        if started is not None and started.get("path"):
            fw = np.asarray(started["path"])
            ax.plot(fw[:, 1], fw[:, 0], "-", color="tab:purple", lw=3.0, alpha=0.8, zorder=4,
                    label=f"fallback path (choice {p.decision.choice_id})")
        elif p.decision.choice_id == 0 or started is not None:
            sp = p.plan.station_point
            ax.plot(sp[1], sp[0], "P", color="tab:purple", ms=12,
                    label="fallback: station keeping" if p.decision.choice_id == 0
                    else f"fallback: turn to look (choice {p.decision.choice_id})")
    t = log["t"]
    codes = log["hmi_mode"].astype(int)
    east, north = log["east"], log["north"]
    seen = set()
    for t0, t1, c in _mode_spans(t, codes):
        sel = (t >= t0) & (t <= t1)
        name = MODE_NAMES[c]
        ax.plot(east[sel], north[sel], "-", color=_mpl(MODE_COLOURS[name]), lw=2.2, zorder=5,
                label=f"track: {name}" if name not in seen else None)
        seen.add(name)
    h = setup.scenario.params().hull
    n = len(t)
    if n:
        for k in list(range(0, n, max(1, n // 14))) + [n - 1]:
            o = vessel_outline(north[k], east[k], log["psi"][k], h.length_m, h.beam_m)
            ax.plot(o[:, 0], o[:, 1], color="k", lw=0.6, alpha=0.6, zorder=5)
    dock = setup.operator.get("dock")
    if dock is not None:
        ax.plot(dock[1], dock[0], "s", mfc="none", mec="tab:blue", ms=11, mew=2, zorder=6, label="operator's dock")
    marks = {"alert": "alert", "decision": "decision", "override_started": "override",
             "released": "released", "autonomy_resumed": "autonomy back"}
    done = set()
    offsets = [(-62, 6), (10, -22), (10, 10), (-62, -24), (-62, 10)]
    for e in events:
        lab = marks.get(e["event"])
        if lab is None or e["event"] in done:
            continue
        k = min(int(round(e["t"] / loop.dt)), n - 1)
        off = offsets[len(done) % len(offsets)]
        done.add(e["event"])
        ax.plot(east[k], north[k], "o", color="k", ms=5, zorder=7)
        ax.annotate(f"{lab}\n{e['t']:.0f} s", (east[k], north[k]), xytext=off, textcoords="offset points",
                    fontsize=7.5, zorder=8, bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="0.6", alpha=0.85))
    pts = [np.column_stack([east, north])]
    pts += [np.array([[hz.position[1], hz.position[0]]]) for hz in scene.hazards]
    pts.append(wp[:, ::-1])
    allp = np.vstack(pts)
    lo, hi = allp.min(axis=0) - 25, allp.max(axis=0) + 25
    centre, half = 0.5 * (lo + hi), 0.5 * float(np.max(hi - lo))
    ax.set_xlim(centre[0] - half, centre[0] + half)  # a square window: equal axes fill the figure
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_aspect("equal", adjustable="box")
    if p is not None:
        # the candidates' numbers are in the zoom (at this scale 15 labels would cover each other):
        # only the choice is numbered here
        chosen = p.plan.paths.get(p.decision.choice_id)
        if chosen is not None:
            ax.figure.canvas.draw()      # the final axes box, so that the label is placed in real pixels
            place_labels(ax, [(chosen[-1, 1], chosen[-1, 0])], [p.decision.choice_id], fontsize=7,
                         color="tab:purple", avoid=[(hz.position[1], hz.position[0]) for hz in scene.hazards])
        _fallback_inset(ax, loop, setup, supervisor, p)
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    sel_name = p.decision.selector if p is not None else "none"
    ax.set_title(f"{setup.scenario.name}: alert -> fallback -> override (selector: {sel_name})", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=7.5, framealpha=0.9)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


def _fallback_inset(ax, loop, setup, supervisor, p) -> None:
    """Zoom on the alert: frozen candidates, the choice, the hazards and the track around them."""
    from matplotlib.patches import Circle

    log = loop.log
    scene = setup.scene
    ins = ax.inset_axes([0.07, 0.58, 0.40, 0.40])
    _draw_piers_and_boats(ins, scene)
    avoid = scene.ground_truth.avoid_radius_m
    for h in scene.hazards:
        ins.plot(h.position[1], h.position[0], marker="*", ms=13, color="tab:red", mec="k", zorder=6)
        if avoid:
            ins.add_patch(Circle((h.position[1], h.position[0]), avoid, fill=False, ls=":", ec="tab:red", lw=0.8))
    ins.plot(p.pose[1], p.pose[0], "o", color="k", ms=4, zorder=7)
    for cid, poly in p.plan.paths.items():
        ins.plot(poly[:, 1], poly[:, 0], "-", color="0.6", lw=0.7)
    if supervisor.fallback is not None:
        fw = supervisor.fallback.waypoints
        ins.plot(fw[:, 1], fw[:, 0], "-", color="tab:purple", lw=3.0, alpha=0.8)
    sp = p.plan.station_point
    ins.plot(sp[1], sp[0], "P", color="tab:purple", ms=9)
    t = log["t"]
    codes = log["hmi_mode"].astype(int)
    for t0, t1, c in _mode_spans(t, codes):
        sel = (t >= t0) & (t <= t1)
        ins.plot(log["east"][sel], log["north"][sel], "-", color=_mpl(MODE_COLOURS[MODE_NAMES[c]]), lw=2.0)
    pts = np.vstack([np.asarray(v) for v in p.plan.paths.values()] + [sp[None]]
                    + [np.asarray(h.position, dtype=float)[None] for h in scene.hazards])
    lo, hi = pts.min(axis=0) - 6, pts.max(axis=0) + 6
    c, half = 0.5 * (lo + hi), 0.5 * float(np.max(hi - lo))
    ins.set_xlim(c[1] - half, c[1] + half)
    ins.set_ylim(c[0] - half, c[0] + half)
    ins.set_aspect("equal", adjustable="box")
    ins.figure.canvas.draw()
    place_labels(ins, [(poly[-1, 1], poly[-1, 0]) for poly in p.plan.paths.values()], list(p.plan.paths),
                 fontsize=6, color="0.3", avoid=[(h.position[1], h.position[0]) for h in scene.hazards])
    ins.tick_params(labelsize=6)
    ins.set_title(f"at the alert: K = {p.candidates.K} candidates (numbered), choice {p.decision.choice_id}",
                  fontsize=7)
    ins.grid(alpha=0.3)


def plot_hmi(loop, setup, events, path) -> None:
    """alpha and weights, then X, Y, N of tau_m, tau_h and tau_d, with mode shading."""
    plt = pyplot()
    log = loop.log
    t = log["t"]
    fig, axs = plt.subplots(4, 1, figsize=(10, 10), sharex=True)
    codes = log["hmi_mode"].astype(int)
    for ax in axs:
        for t0, t1, c in _mode_spans(t, codes):
            ax.axvspan(t0, t1, color=_mpl(MODE_COLOURS[MODE_NAMES[c]]), alpha=0.10, lw=0)
    a = log["alpha"]
    axs[0].plot(t, a, "k", lw=1.8, label="alpha")
    axs[0].plot(t, log["human_weight"], "--", color="tab:blue", lw=1.3, label="human weight 0.5+0.5a (active)")
    axs[0].plot(t, log["autonomy_weight"], "--", color="tab:red", lw=1.3, label="autonomy weight 1-a")
    axs[0].fill_between(t, 0, 1.05, where=log["joystick_active"] > 0.5, step="post", color="tab:orange",
                        alpha=0.25, label="joystick active")
    axs[0].set_ylim(-0.05, 1.1)
    axs[0].set_ylabel("[-]")
    for ax, axis, unit in zip(axs[1:], "xyn", ("X [N]", "Y [N]", "N [N m]")):
        tm = log[f"tau_m_{axis}"]
        weighted = log["autonomy_weight"] > 0.0
        ax.plot(t, np.where(weighted, tm, np.nan), color="tab:red", lw=1.0, label="tau_m (autonomy)")
        ax.plot(t, np.where(weighted, np.nan, tm), color="tab:red", lw=0.6, alpha=0.3,
                label="tau_m at zero weight")
        ax.plot(t, log[f"tau_h_{axis}"], color="tab:blue", lw=1.0, label="tau_h (operator, gated)")
        ax.plot(t, log[f"tau_d_{axis}"], color="k", lw=1.4, label="tau_d (blend)")
        ax.plot(t, log[f"tau_alloc_{axis}"], ":", color="tab:green", lw=1.0, label="allocated")
        # scale to what acts (tau_m at zero weight may be saturated and would hide the rest)
        vis = np.concatenate([tm[weighted], log[f"tau_h_{axis}"], log[f"tau_d_{axis}"]])
        vis = vis[np.isfinite(vis)]
        if vis.size:
            lo, hi = float(vis.min()), float(vis.max())
            pad = 0.12 * max(hi - lo, 1.0)
            ax.set_ylim(lo - pad, hi + pad)
        ax.set_ylabel(unit)
    done, marks = set(), []
    for e in events:
        if e["event"] in ("alert", "decision", "override_started", "full_override", "released",
                          "autonomy_resumed") and e["event"] not in done:
            done.add(e["event"])
            for ax in axs:
                ax.axvline(e["t"], color="0.3", lw=0.7, ls=":")
            marks.append((float(e["t"]), e["event"].replace("_", " ")))
    # event labels in a strip above the top panel (never over the curves or the legend), horizontal,
    # stacked on more rows where events are close in time
    span = max(float(t[-1]) - float(t[0]), 1e-9) if len(t) else 1.0
    rows_end = []                     # right end (in s) of the last label on each row
    for tm, text in sorted(marks):
        width = (len(text) * 4.2 + 6) / 72 / (fig.get_size_inches()[0] * 0.85) * span   # ~7 pt font
        row = next((i for i, end in enumerate(rows_end) if tm - width / 2 > end), len(rows_end))
        if row == len(rows_end):
            rows_end.append(-math.inf)
        rows_end[row] = tm + width / 2
        axs[0].annotate(text, xy=(tm, 1.0), xycoords=("data", "axes fraction"), xytext=(0, 3 + 10 * row),
                        textcoords="offset points", fontsize=7, ha="center", va="bottom", annotation_clip=False,
                        arrowprops=None)
    for ax in axs:
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", fontsize=7, ncol=4)
    axs[0].legend(loc="center left", fontsize=7, ncol=2)   # the upper band holds alpha = 1 and the events
    axs[-1].set_xlabel("t [s]")
    axs[0].set_title(f"Override blend (T = {setup.blend.transition_time_s:g} s): "
                     "shading AUTONOMY green, FALLBACK amber, SHARED blue, MANUAL red", fontsize=9,
                     pad=8 + 10 * max(len(rows_end), 1))
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


def write_demo_plots(out, loop, setup, supervisor, events) -> dict:
    """Write map.png, hmi_wrenches.png and thrusters.png; returns name -> path."""
    out = FilePath(out)
    paths = {"map": out / "map.png", "hmi_wrenches": out / "hmi_wrenches.png", "thrusters": out / "thrusters.png"}
    plot_map(loop, setup, supervisor, events, paths["map"])
    plot_hmi(loop, setup, events, paths["hmi_wrenches"])
    plot_thrusters(loop.log, setup.scenario.params(), paths["thrusters"])
    return paths


def plot_transients(logs: dict, config, path, speed_kn: float = 1.0) -> None:
    """Cross-track error, heading, alpha and tau_d of each transient run (LOS transit at ``speed_kn``)."""
    plt = pyplot()
    fig, axs = plt.subplots(4, 1, figsize=(10, 9), sharex=True)
    styles = ("-", "--", "-.", ":")
    for i, (name, (log, events)) in enumerate(logs.items()):
        t = log["t"]
        line, = axs[0].plot(t, log["cross_track_m"], lw=1.4, ls=styles[i % 4], label=name.replace("_", " "))
        c = line.get_color()
        axs[1].plot(t, np.degrees(np.unwrap(log["psi"])), lw=1.2, color=c)
        axs[2].plot(t, log["alpha"], lw=1.4, color=c)
        axs[2].fill_between(t, 0, 1, where=log["joystick_active"] > 0.5, step="post", color=c, alpha=0.08)
        axs[3].plot(t, log["tau_d_n"], lw=1.0, color=c)
        for e in events:
            if e["event"] in ("released", "autonomy_resumed"):
                axs[2].axvline(e["t"], color=c, lw=0.6, ls=":")
    axs[0].set_ylabel("cross-track [m]")
    axs[1].set_ylabel("heading [deg]")
    axs[2].set_ylabel("alpha [-]")
    axs[3].set_ylabel("tau_d N [N m]")
    axs[3].set_xlabel("t [s]")
    for ax in axs:
        ax.grid(alpha=0.3)
    axs[0].legend(fontsize=8)
    axs[0].set_title(f"LOS transit at {speed_kn:g} kn while the blend switches (T = {config.transition_time_s:g} s)",
                     fontsize=10)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


# --------------------------------------------------------------------------- ROC frames

def frame_times(events, duration_s: float, dt: float) -> list:
    """A handful of (t, label) frame times from the run's events."""
    first = {}
    for e in events:
        first.setdefault(e["event"], e["t"])
    want = [("alert", 0.0, "alert: candidates"), ("decision", 0.0, "decision"),
            ("fallback_started", 1.0, "fallback path ahead"), ("fallback_started", 16.0, "fallback maneuver"), ("override_started", 0.5, "operator touches"),
            ("full_override", 1.0, "full override"), ("released", -6.0, "manual approach"),
            ("released", 0.0, "released"), ("autonomy_resumed", 1.0, "autonomy back")]
    out = [(min(5.0, duration_s), "nominal transit")]
    for ev, off, label in want:
        if ev in first:
            out.append((float(np.clip(first[ev] + off, 0.0, duration_s - dt)), label))
    for e in [e for e in events if e["event"] == "fallback_replaced"][:4]:  # receding-horizon re-decisions
        out.append((float(np.clip(e["t"] + 1.0, 0.0, duration_s - dt)), f"re-decision: choice {e['choice_id']}"))
    out.append((duration_s - dt, "end"))
    out.sort(key=lambda x: x[0])
    dedup = []
    for t, lab in out:
        if not dedup or t - dedup[-1][0] > 0.9:
            dedup.append((t, lab))
    return dedup


def _text(img, text, org, scale, colour=(255, 255, 255), thick=2, outline=(0, 0, 0), box=False):
    """Text with a dark outline (offset copies, so the glyph advance matches) and an optional backing box."""
    thick = max(1, int(thick))
    if box:
        (w, h), base = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, scale, thick)
        x, y = org
        layer = img.copy()
        cv2.rectangle(layer, (x - 6, y - h - 8), (x + w + 6, y + base + 4), (15, 15, 20), -1)
        cv2.addWeighted(layer, 0.6, img, 0.4, 0, dst=img)
    if outline is not None:
        r = 1 + thick // 2
        for dx, dy in ((-r, 0), (r, 0), (0, -r), (0, r), (-r, -r), (r, r), (-r, r), (r, -r)):
            cv2.putText(img, text, (org[0] + dx, org[1] + dy), cv2.FONT_HERSHEY_SIMPLEX, scale, outline, thick,
                        cv2.LINE_AA)
    cv2.putText(img, text, org, cv2.FONT_HERSHEY_SIMPLEX, scale, colour, thick, cv2.LINE_AA)


def _corridor(img, camera, poly_n, pose, half_width, colour):
    """Draw a world polyline widened by ``half_width`` [m] as a translucent band in the view."""
    poly = np.asarray(poly_n, dtype=float)
    if len(poly) < 2:
        return
    seg = np.linspace(0, 1, 40)
    dense = poly[0] + seg[:, None] * (poly[-1] - poly[0]) if len(poly) == 2 else poly
    d = np.gradient(dense, axis=0)
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    nrm = np.column_stack([-d[:, 1], d[:, 0]]) * half_width
    left_b = world_to_body(dense + nrm, pose)
    right_b = world_to_body(dense - nrm, pose)
    centre_b = world_to_body(dense, pose)
    lp, _ = camera.project(left_b)
    rp, _ = camera.project(right_b)
    cp, _ = camera.project(centre_b)
    # Points on the water ahead of the camera project to finite pixels even outside the image: draw the
    # band from all of them (OpenCV clips), so the part beside or below the frame still shapes it.
    h, w = img.shape[:2]
    lim = np.array([[-4.0 * w, -4.0 * h], [5.0 * w, 5.0 * h]])
    x_near = float(camera.r_cb[0]) + 1.0  # 1 m ahead of the camera
    ok = (left_b[:, 0] > x_near) & (right_b[:, 0] > x_near) & np.isfinite(lp).all(1) & np.isfinite(rp).all(1)
    if ok.sum() >= 2:
        lpx = np.clip(lp[ok], lim[0], lim[1]).astype(np.int32)
        rpx = np.clip(rp[ok], lim[0], lim[1]).astype(np.int32)
        layer = img.copy()
        cv2.fillPoly(layer, [np.vstack([lpx, rpx[::-1]])], colour, cv2.LINE_AA)
        cv2.addWeighted(layer, 0.35, img, 0.65, 0, dst=img)
        cv2.polylines(img, [lpx], False, colour, 2, cv2.LINE_AA)
        cv2.polylines(img, [rpx], False, colour, 2, cv2.LINE_AA)
    okc = (centre_b[:, 0] > x_near) & np.isfinite(cp).all(1)
    if okc.sum() >= 2:
        cv2.polylines(img, [np.clip(cp[okc], lim[0], lim[1]).astype(np.int32)], False, (255, 255, 255), 1,
                      cv2.LINE_AA)


def annotate_frame(render, row: dict, corridor=None, beam: float | None = None, label: str = "") -> np.ndarray:
    """ROC annotations on one rendered frame (see the module docstring).

    Parameters
    ----------
    render : SceneRender
        Frame (``image`` may already carry the candidate overlay).
    row : dict
        ``t``, ``mode`` (code), ``alpha``, ``human_weight``, ``autonomy_weight``,
        ``joystick_active``, ``order`` (code), ``speed_m_s``, ``choice_id``, optional
        ``motion_mode`` (the motion controller's code: 1 = station keeping),
        ``fallback_speed_m_s`` (speed on the fallback path [m/s]; 1 kn if missing), optional
        ``clearance_m`` (the hull's signed clearance to the nearest scene object [m]),
        ``clearance_object`` (its scene key) and ``clearance_margin_m``: the clearance readout,
        amber below the margin, red with a red frame around the camera image in contact (< 0).
    corridor : ndarray (n, 2), optional
        Chosen world polyline [N, E] to draw as a corridor.
    beam : float, optional
        Vessel beam [m] the corridor is widened by (default: milliAmpere1's hull).
    label : str
        Event label written in the banner.
    """
    if beam is None:
        beam = milliampere().hull.beam_m
    img = np.ascontiguousarray(render.image.copy())
    H, W = img.shape[:2]
    s = W / 1280.0
    pose = np.asarray(render.pose, dtype=float)
    if corridor is not None:
        _corridor(img, render.camera, corridor, pose, beam / 2 + 1.0, (170, 60, 220))
    # hazards: label with distance and bearing
    for hz in render.hazards:
        pb = np.asarray(hz["position_body"], dtype=float)
        rng = float(np.hypot(*pb))
        rel = math.degrees(math.atan2(pb[1], pb[0]))
        pn = np.asarray(hz["position_n"], dtype=float)
        at = np.asarray(hz.get("range_pose", pose), dtype=float)     # where the range is measured from
        true_brg = math.degrees(math.atan2(pn[1] - at[1], pn[0] - at[0])) % 360.0
        side = "stbd" if rel >= 0 else "port"
        text = f"{hz['kind'].upper()}  {rng:.0f} m  {abs(rel):.0f} deg {side}  (brg {true_brg:03.0f})"
        if hz.get("range_note"):
            text += f"  {hz['range_note']}"
        if hz.get("bbox") is not None and hz.get("visible"):
            u0, v0, u1, v1 = [int(round(v)) for v in hz["bbox"]]
            lw = max(2, int(2 * s))
            m = lw // 2 + 1                 # the whole frame inside the image: a box at the edge is not cut
            cv2.rectangle(img, (max(u0 - 4, m), max(v0 - 4, m)), (min(u1 + 4, W - 1 - m), min(v1 + 4, H - 1 - m)),
                          (255, 40, 40), lw, cv2.LINE_AA)
            tx = int(np.clip(u0 - 60 * s, 5, W - 520 * s))
            ty = int(np.clip(v0 - 16 * s, 40 * s, H - 70 * s))  # above the box: the sky is free of candidates
            _text(img, text, (tx, ty), 0.62 * s, (255, 210, 200), max(1, int(2 * s)), box=True)
        else:
            # out of view: arrow at the image edge pointing toward it
            x = W - 40 * s if rel > 0 else 40 * s
            y = 0.42 * H
            tip = (int(x + (25 * s if rel > 0 else -25 * s)), int(y))
            cv2.arrowedLine(img, (int(x - (30 * s if rel > 0 else -30 * s)), int(y)), tip, (255, 40, 40),
                            max(3, int(4 * s)), cv2.LINE_AA, tipLength=0.5)
            tx = int(W - 540 * s) if rel > 0 else int(20 * s)
            _text(img, text + " (out of view)", (tx, int(y + 40 * s)), 0.58 * s, (255, 210, 200), max(1, int(2 * s)),
                  box=True)
    # banner above and status strip below the camera image (nothing of the camera view is covered)
    bh, fh = int(84 * s), int(62 * s)
    canvas = np.full((bh + H + fh, W, 3), (22, 26, 32), np.uint8)
    canvas[bh:bh + H] = img
    mode = MODE_NAMES[int(row["mode"])]
    col = MODE_COLOURS[mode]
    cv2.rectangle(canvas, (int(10 * s), int(10 * s)), (int(250 * s), bh - int(10 * s)), col, -1)
    _text(canvas, mode, (int(22 * s), int(56 * s)), 1.05 * s, (255, 255, 255), max(2, int(3 * s)), outline=col)
    hw = float(row["human_weight"]) if row["joystick_active"] else 0.0
    # two blend weights, each on its own wrench (0.5 + 0.5 a and 1 - a): they are gains, not shares of 100 %
    _text(canvas, f"OPERATOR x{hw:.2f}   AUTONOMY x{float(row['autonomy_weight']):.2f}   (weights, not shares)",
          (int(270 * s), int(38 * s)), 0.58 * s, (255, 255, 255), max(1, int(2 * s)))
    order = ORDER_TEXT.get(int(row["order"]), "")
    if int(row["order"]) == ORDER_CODES[Order.FALLBACK_PATH]:
        kn = f"{row.get('fallback_speed_m_s', KNOT) / KNOT:.2g} kn"
        if row.get("choice_id") is None:
            order = f"fallback path at {kn}"
        elif row.get("motion_mode") == MOTION_CODES["station_keeping"]:  # the path follower reached its end
            order = f"fallback path {row['choice_id']} done: holding its end"
        else:
            order = f"fallback path {row['choice_id']} at {kn}"
    _text(canvas, f"autonomy: {order}", (int(270 * s), int(70 * s)), 0.6 * s, (220, 220, 220), max(1, int(2 * s)))
    _text(canvas, f"t = {row['t']:6.1f} s   {row['speed_m_s'] / KNOT:.1f} kn", (int(W - 300 * s), int(38 * s)),
          0.7 * s, (255, 255, 255), max(1, int(2 * s)))
    if label:
        _text(canvas, label, (int(W - 300 * s), int(70 * s)), 0.6 * s, (255, 235, 160), max(1, int(2 * s)))
    # authority bar (alpha) and the decision line
    y0 = bh + H + int(10 * s)
    y1 = y0 + int(14 * s)
    x0, x1 = int(130 * s), W - int(20 * s)
    cv2.rectangle(canvas, (x0, y0), (x1, y1), (50, 50, 50), -1)
    xa = int(x0 + float(row["alpha"]) * (x1 - x0))
    cv2.rectangle(canvas, (x0, y0), (xa, y1), MODE_COLOURS["MANUAL"], -1)
    cv2.rectangle(canvas, (x0, y0), (x1, y1), (230, 230, 230), 1)
    _text(canvas, f"alpha {float(row['alpha']):.2f}", (int(20 * s), y1), 0.55 * s, (255, 255, 255), 1)
    if row.get("decision_text"):
        _text(canvas, row["decision_text"], (int(20 * s), bh + H + int(50 * s)), 0.55 * s, (210, 230, 255), 1)
    _clearance_readout(canvas, row, bh, H, W, s)
    img = canvas
    return img


#: Colours of the clearance readout: clear, below the margin, contact (RGB).
CLEARANCE_COLOURS = {"clear": (200, 235, 200), "below": (255, 190, 60), "contact": (255, 40, 40)}


def _clearance_readout(canvas, row, bh, H, W, s) -> None:
    """The hull's clearance in the banner's right column; a contact in red, the camera image framed red."""
    c = row.get("clearance_m")
    if c is None or not math.isfinite(float(c)):
        return
    c = float(c)
    obj = row.get("clearance_object") or ""
    margin = float(row.get("clearance_margin_m", 1.0))
    if c < 0.0:
        col, text = CLEARANCE_COLOURS["contact"], f"CONTACT {obj}  depth {-c:.2f} m"
        cv2.rectangle(canvas, (0, bh), (W - 1, bh + H - 1), col, max(4, int(6 * s)))
    else:
        col = CLEARANCE_COLOURS["below" if c < margin else "clear"]
        text = f"clearance {c:.1f} m  {obj}"
    _text(canvas, text, (int(W - 520 * s), bh + H + int(50 * s)), 0.6 * s, col, max(1, int(2 * s)), box=True)


def clearance_at(loop, k: int) -> dict:
    """``clearance_m``, ``clearance_object`` and ``clearance_margin_m`` of log row ``k`` ({} when not measured)."""
    watch = getattr(loop, "contacts", None)
    if watch is None or "clearance_m" not in loop.log.columns:
        return {}
    obj = watch.objects[k] if k < len(watch.objects) else ""
    return {"clearance_m": float(loop.log["clearance_m"][k]), "clearance_object": obj,
            "clearance_margin_m": watch.margin_m}


def write_roc_frames(out, loop, setup, supervisor, events) -> dict:
    """Render and annotate the ROC frames; write PNGs and an animated GIF."""
    import imageio.v3 as iio

    out = FilePath(out)
    fdir = out / "roc"
    fdir.mkdir(parents=True, exist_ok=True)
    for old in fdir.glob("frame_*.png"):  # frames of an earlier run in the same directory
        old.unlink()
    log = loop.log
    n = len(log)
    p = supervisor.perception
    choice = int(p.decision.choice_id)
    corridor = None if supervisor.fallback is None else np.asarray(supervisor.fallback.waypoints)
    beam = setup.scenario.params().hull.beam_m
    times = frame_times(events, n * loop.dt, loop.dt)
    first = {}
    for e in events:
        first.setdefault(e["event"], e["t"])
    first_latency = next((e.get("latency_s", 0.0) for e in events if e["event"] == "decision"), 0.0)
    # the order in force over time: the first decision, then every receding-horizon replacement
    active = [(e["t"], int(e["choice_id"]), None if not e.get("path") else np.asarray(e["path"]), e["event"])
              for e in events if e["event"] in ("fallback_started", "fallback_replaced")]
    n_frames_redecided = sum(1 for e in events if e["event"] == "redecision")
    paths = []
    gif_frames = []
    for i, (t, label) in enumerate(times):
        k = int(np.clip(round(t / loop.dt), 0, n - 1))
        row = {c: float(log[c][k]) for c in ("t", "alpha", "human_weight", "autonomy_weight", "order")}
        row["mode"] = int(log["hmi_mode"][k])
        row["joystick_active"] = bool(log["joystick_active"][k] > 0.5)
        row["speed_m_s"] = float(np.hypot(log["u"][k], log["v"][k]))
        row["choice_id"] = choice
        row["motion_mode"] = int(log["mode"][k])
        row["fallback_speed_m_s"] = float(supervisor.fallback_speed_m_s)
        row.update(clearance_at(loop, k))
        if t >= first.get("decision", math.inf) - 1e-9:
            d = p.decision
            txt = f"decision: {'keep station (0)' if choice == 0 else f'path {choice}'} by {d.selector}, " \
                  f"latency {first_latency:.1f} s"
            if d.action:
                txt += f"  |  {d.action}"
            elif d.fallback_reason is not None:
                txt += f"  |  fallback: {getattr(d.fallback_reason, 'value', d.fallback_reason)}"
            row["decision_text"] = txt
        else:
            row["decision_text"] = "selector deciding..." if t >= first.get("alert", math.inf) else ""
        now = [a for a in active if a[0] <= t + 1e-9]
        replaced = now and now[-1][3] == "fallback_replaced"
        if replaced:
            ta, cid_now, path_now, _ = now[-1]
            row["choice_id"] = cid_now
            n_done = sum(1 for e in events if e["event"] == "redecision" and e["t"] <= t + 1e-9)
            row["decision_text"] = (f"re-decision at {ta:.0f} s: {'keep station (0)' if path_now is None else f'path {cid_now}'}"
                                    f" replaces the earlier choice ({n_done} of {n_frames_redecided} re-decisions so far)")
        if label.startswith("alert"):
            if p.bev_image is None:
                # the candidates as the operator reads them: a label that would sit on another line moves
                # clear of it, with a leader (the selector is sent p.overlay, labels at the endpoints)
                render = _with_image(p.render, draw_overlay(p.render.image, p.candidates, declutter=True))
            else:
                # bev mode: the overlay of the candidates in view and the numbered BEV map side by side
                render = _with_image(p.render, side_by_side(p.overlay, p.bev_image))
            img = annotate_frame(render, row, None, beam, label)
        elif label == "decision":
            # the image is the camera at the alert (what was decided on); the hazards' distance and
            # bearing are those at the decision, from the pose the vessel held then
            pose_now = np.array([log["north"][k], log["east"][k], log["psi"][k]])
            render = _with_image(p.render, draw_choice(p.render.image, p.candidates, choice),
                                 hazards=_hazards_at(p.render.hazards, pose_now))
            for hz in render.hazards:
                hz["range_note"] = f"at {t:.0f} s (image {first.get('alert', t):.0f} s)"
            img = annotate_frame(render, row, None, beam, label)
        else:
            pose = np.array([log["north"][k], log["east"][k], log["psi"][k]])
            render = render_scene(setup.scene, pose)
            show = corridor if (corridor is not None and t >= first.get("decision", math.inf)) else None
            if now:
                show = now[-1][2]  # the path in force at t (None: station keeping)
            img = annotate_frame(render, row, show, beam, label)
        if setup.roc.width != img.shape[1]:
            h = int(round(img.shape[0] * setup.roc.width / img.shape[1]))
            img = cv2.resize(img, (setup.roc.width, h), interpolation=cv2.INTER_AREA)
        name = f"frame_{i:02d}_{t:06.1f}s_{label.split(':')[0].replace(' ', '_')}.png"
        _save_png(fdir / name, img)
        paths.append(fdir / name)
        gw = setup.roc.gif_width
        gif_frames.append(cv2.resize(img, (gw, int(round(img.shape[0] * gw / img.shape[1]))),
                                     interpolation=cv2.INTER_AREA))
    gif = out / "roc.gif"
    with atomic_path(gif) as tmp:
        iio.imwrite(tmp, np.stack(gif_frames), extension=".gif", duration=int(round(1000 * setup.roc.frame_s)),
                    loop=0)
    res = {f"roc_frame_{i:02d}": pth for i, pth in enumerate(paths)}
    res["roc_gif"] = gif
    return res


class _Frame:
    """A SceneRender look-alike with another image (overlay drawn on the alert frame) and, optionally,
    its hazards seen from another pose."""

    def __init__(self, render, image, hazards=None):
        self.image = image
        self.pose = render.pose
        self.camera = render.camera
        self.hazards = render.hazards if hazards is None else hazards


def _with_image(render, image, hazards=None):
    return _Frame(render, image, hazards)


def _hazards_at(hazards, pose) -> list:
    """The hazard records with ``position_body`` and ``range_pose`` from ``pose`` (their box stays the image's)."""
    out = []
    for hz in hazards:
        pn = np.asarray(hz["position_n"], dtype=float)
        out.append(dict(hz, position_body=world_to_body(pn[None], pose)[0], range_pose=np.asarray(pose, dtype=float)))
    return out
