"""``handback.png``: the transient after the operator hands back, per joystick profile (override timing)."""
from __future__ import annotations

import math

import numpy as np

from hil.views.plots import pyplot, save_figure
from vessel_model import KNOT

__all__ = ["plot_handback"]


def plot_handback(logs: dict, courses: dict, results: dict, limits: dict, path) -> None:
    """Heading relative to the path and cross-track error after the last hand-back, per profile.

    ``logs``, ``courses``, ``results``: profile -> ... for one speed, or speed key -> profile -> ...
    for several (one column per speed, e.g. ``{"1kn": {...}, "2kn": {...}}``).

    What the requirements measure is drawn on the curves: a marker where the heading leaves furthest
    the interval between its value at the hand-back and the path course (the *excursion*; the recovery
    inside that interval does not count), and one at the largest crossing to the far side of the path
    after the peak |e| (the *overshoot*). Profiles whose curves coincide are drawn once and named
    together; the others differ in colour and line style, so that every curve stays visible.
    """
    plt = pyplot()
    nested = bool(logs) and all(isinstance(v, dict) for v in logs.values())
    columns = [(logs[k], courses[k], results[k]) for k in logs] if nested else [(logs, courses, results)]
    fig, axs = plt.subplots(2, len(columns), figsize=(10 if len(columns) == 1 else 7.5 * len(columns), 7.2),
                            sharex=True, squeeze=False)
    for c, (clogs, ccourses, cresults) in enumerate(columns):
        _column(axs[0, c], axs[1, c], clogs, ccourses, cresults, limits, bounds_in_title=len(columns) == 1)
    if len(columns) > 1:            # the bounds once for all columns (each column's title names its speed)
        fig.suptitle(f"the transient once autonomy takes over again: {_bounds(limits)}\n{_RECOVERY}", fontsize=9)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


def _speed_kn(logs: dict, results: dict):
    """The speed of one column [kn]: the runs' ``speed_kn``, else the median surge speed of the logs."""
    for r in results.values():
        if r.get("speed_kn") is not None:
            return float(r["speed_kn"])
    u = []
    for log, _ in logs.values():
        try:
            u.append(float(np.median(np.asarray(log["u"], dtype=float))))
        except (KeyError, ValueError, IndexError):
            continue
    return round(float(np.median(u)) / KNOT, 1) if u else None


_RECOVERY = "(the return from where the operator left the vessel is the recovery, not an excursion)"


def _bounds(limits: dict) -> str:
    return (f"excursion <= {limits['heading_excursion_deg']:g} deg, overshoot <= "
            f"{limits['cross_track_overshoot_m']:g} m, settled within {limits['settling_time_s']:g} s")


def _column(ax_psi, ax_e, logs: dict, courses: dict, results: dict, limits: dict,
            bounds_in_title: bool = True) -> None:
    """One speed: the curves, the markers where the metrics are measured, the bounds."""
    axs = (ax_psi, ax_e)
    band = limits["settle_band_m"]
    curves = []
    for name, (log, _) in logs.items():
        hb = results[name]["handback"]
        if hb.get("handback", True) is None:
            continue
        t = log["t"]
        k = t >= hb["t_handback_s"] - 1e-9
        s = t[k] - hb["t_handback_s"]
        dpsi = np.degrees(np.angle(np.exp(1j * (log["psi"][k] - courses[name][k]))))
        e = np.asarray(log["cross_track_m"][k], dtype=float)
        for c in curves:                 # the same transient as an earlier profile: one curve, two names
            if len(c["s"]) == len(s) and np.allclose(c["dpsi"], dpsi, atol=1e-6) and np.allclose(c["e"], e, atol=1e-6):
                c["names"].append(name)
                break
        else:
            curves.append({"names": [name], "s": s, "dpsi": dpsi, "e": e, "hb": hb})
    styles = ("-", "--", "-.", (0, (5, 1.5, 1, 1.5, 1, 1.5)), ":")
    for i, c in enumerate(curves):
        hb, s, dpsi, e = c["hb"], c["s"], c["dpsi"], c["e"]
        names = " = ".join(n.replace("_", " ") for n in c["names"])
        settled = "never" if hb["settling_time_s"] is None else f"{hb['settling_time_s']:.0f} s"
        lbl = (f"{names}: excursion {hb['heading_excursion_deg']:.1f} deg, overshoot "
               f"{hb['cross_track_overshoot_m']:.2f} m, settled {settled}")
        line, = axs[0].plot(s, dpsi, lw=2.2 - 0.3 * i, ls=styles[i % len(styles)], label=lbl, zorder=3 + i)
        col = line.get_color()
        axs[1].plot(s, e, lw=2.2 - 0.3 * i, ls=styles[i % len(styles)], color=col, zorder=3 + i)
        # where the excursion is measured: the sample furthest outside [min(a, 0), max(a, 0)]
        a = float(dpsi[0])
        over_hi, over_lo = dpsi - max(a, 0.0), min(a, 0.0) - dpsi
        j = int(np.argmax(np.maximum(over_hi, over_lo)))
        if hb["heading_excursion_deg"] > 0:
            axs[0].plot(s[j], dpsi[j], "v" if over_lo[j] > over_hi[j] else "^", color=col, ms=7, mec="k",
                        zorder=10)
        kp = int(np.argmax(np.abs(e)))
        axs[1].plot(s[kp], e[kp], "o", color=col, ms=5, mec="k", zorder=10)
        if hb["cross_track_overshoot_m"] > 0:
            side = math.copysign(1.0, e[kp]) if e[kp] != 0 else 1.0
            jo = kp + int(np.argmax(-side * e[kp:]))
            axs[1].plot(s[jo], e[jo], "X", color=col, ms=7, mec="k", zorder=10)
    axs[0].axhline(0.0, color="0.3", lw=0.8)
    axs[1].axhline(0.0, color="0.3", lw=0.8)
    axs[1].axhspan(-band, band, color="tab:green", alpha=0.12, label=f"settled: |e| < {band:g} m")
    axs[1].axvline(limits["settling_time_s"], color="tab:red", lw=0.8, ls="--",
                   label=f"settling bound {limits['settling_time_s']:g} s")
    axs[1].plot([], [], "o", color="0.5", mec="k", label="peak |e| after the hand-back")
    axs[1].plot([], [], "X", color="0.5", mec="k", label="overshoot: furthest crossing past the path after the peak")
    axs[0].plot([], [], "v", color="0.5", mec="k",
                label="excursion: furthest outside [heading at hand-back, path course]")
    axs[0].set_ylabel("heading - path course [deg]")
    axs[1].set_ylabel("cross-track e [m] (+ starboard)")
    axs[1].set_xlabel("time since the hand-back (start of the phase-out) [s]")
    for ax in axs:
        ax.grid(alpha=0.3)
    axs[0].legend(fontsize=7, loc="upper right")
    axs[1].legend(fontsize=7, loc="upper right")
    kn = _speed_kn(logs, results)
    at = "" if kn is None else f" at {kn:g} kn"
    if bounds_in_title:
        axs[0].set_title(f"Hand-back{at}, the transient once autonomy takes over again: {_bounds(limits)}\n"
                         f"{_RECOVERY}", fontsize=9)
    else:
        axs[0].set_title(f"Hand-back{at}", fontsize=10)
