"""The figures' legibility rules: labels that do not overlap, no azimuth wrap lines, ring labels off the curves."""
from __future__ import annotations

import math

import numpy as np
import pytest

from hil.studies.capability.report import plot_capability
from hil.views.plots import break_wraps, place_labels, pyplot


def _overlap(a, b) -> bool:
    return not (a[2] < b[0] or a[0] > b[2] or a[3] < b[1] or a[1] > b[3])


def test_place_labels_never_overlap_a_tight_fan():
    """Fifteen endpoints of a fan within a few metres (the demo's candidates at the map's scale)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(4, 4))
    ang = np.radians(np.linspace(-60, 60, 15))
    pts = np.column_stack([8 * np.sin(ang), 150 + 8 * np.cos(ang)])
    ax.plot(pts[:, 0], pts[:, 1], ".")
    ax.set_xlim(-30, 30)
    ax.set_ylim(130, 190)
    ax.set_aspect("equal")
    fig.canvas.draw()
    boxes = place_labels(ax, pts, [str(i) for i in range(1, 16)], fontsize=6)
    plt.close(fig)
    assert len(boxes) == 15
    clashes = [(i, j) for i in range(15) for j in range(i + 1, 15) if _overlap(boxes[i], boxes[j])]
    assert clashes == []


def test_break_wraps_cuts_the_curve_at_a_wrap():
    a = np.array([170.0, 178.0, -179.0, -175.0, -170.0, 175.0])
    b = break_wraps(a)
    assert np.isnan(b[2]) and np.isnan(b[5])
    assert np.count_nonzero(np.isnan(b)) == 2
    assert np.all(np.abs(np.diff(b[np.isfinite(b)][:2])) < 180)


@pytest.fixture()
def capability_rows():
    rows = []
    for cond, scale in (("intact", 1.0), ("thruster_1_lost", 0.8), ("thruster_2_lost", 0.78),
                        ("thruster_3_lost", 0.7), ("thruster_4_lost", 0.75)):
        for d in range(0, 360, 10):
            v = scale * (12.0 + 10.0 * abs(math.cos(math.radians(d))))
            rows.append({"condition": cond, "level": 1, "direction_deg": float(d), "max_wind_m_s": v})
    return rows


def test_capability_plot_failures_distinct_and_ring_labels_off_the_curves(capability_rows, tmp_path, monkeypatch):
    import matplotlib.pyplot as plt

    captured = {}
    real_close = plt.close

    def keep(fig=None):
        captured["fig"] = fig
    monkeypatch.setattr(plt, "close", keep)
    plot_capability(tmp_path / "c.png", capability_rows, "test", {"current_m_s": 0.2, "utilisation": 0.8})
    fig = captured["fig"]
    ax = fig.axes[0]
    lines = [ln for ln in ax.get_lines() if ln.get_label() and not ln.get_label().startswith("_")]
    failures = [ln for ln in lines if "lost" in ln.get_label()]
    assert len(failures) == 4
    looks = {(ln.get_color(), str(ln.get_linestyle()), ln.get_dashes() if hasattr(ln, "get_dashes") else None)
             for ln in failures}
    assert len({ln.get_color() for ln in failures}) == 4, looks           # every failure its own colour
    texts = [t for t in ax.texts if t.get_text().startswith("Bf") or t.get_text().endswith("m/s")]
    assert len(texts) >= 5
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    label_boxes = [t.get_window_extent(renderer) for t in texts]
    for i in range(len(label_boxes)):                                       # labels clear of each other
        for j in range(i + 1, len(label_boxes)):
            assert not label_boxes[i].overlaps(label_boxes[j]), (texts[i].get_text(), texts[j].get_text())
    hits = 0
    for t, box in zip(texts, label_boxes):                                  # and of the curves
        for ln in lines:
            xy = ax.transData.transform(np.column_stack(ln.get_data()))
            dense = np.vstack([np.linspace(xy[k], xy[k + 1], 20) for k in range(len(xy) - 1)])
            inside = ((dense[:, 0] > box.x0) & (dense[:, 0] < box.x1) & (dense[:, 1] > box.y0)
                      & (dense[:, 1] < box.y1))
            hits += int(inside.any())
    real_close(fig)
    assert hits == 0


# ------------------------------------------------------------------ thrusters.png
def _keep_figure(monkeypatch):
    """Capture the figure a plot function closes (and close it at the end of the test)."""
    import matplotlib.pyplot as plt

    captured = {}
    monkeypatch.setattr(plt, "close", lambda fig=None: captured.setdefault("fig", fig))
    return captured


def test_thrusters_plot_breaks_at_the_wrap_and_marks_every_thruster(tmp_path, monkeypatch):
    from hil.views.plots import plot_thrusters
    from vessel_model.params import milliampere

    params = milliampere()
    t = np.arange(0.0, 20.0, 0.05)
    log = {"t": t}
    for i in range(1, params.thrusters.n + 1):
        log[f"f{i}"] = 100.0 * np.sin(0.3 * t + i)
        log[f"f_cmd{i}"] = log[f"f{i}"] + 1.0
        log[f"a{i}"] = np.radians(180.0 + (1 if i % 2 else -1) * (2.0 * t - 20.0 + i))   # crosses +-180 deg
    captured = _keep_figure(monkeypatch)
    plot_thrusters(log, params, tmp_path / "thrusters.png")
    fig = captured["fig"]
    assert (tmp_path / "thrusters.png").stat().st_size > 10_000
    azimuth_ax = fig.axes[1]
    wraps = 0
    for ln in azimuth_ax.get_lines():
        y = np.asarray(ln.get_ydata(), dtype=float)
        if len(y) != len(t):
            continue
        finite_pairs = np.isfinite(y[1:]) & np.isfinite(y[:-1])
        assert np.all(np.abs(np.diff(y)[finite_pairs]) < 90.0), ln.get_label()      # no vertical wrap line
        wraps += int(np.count_nonzero(np.isnan(y)))
        assert np.all((y[np.isfinite(y)] >= -180.0) & (y[np.isfinite(y)] < 180.0))
    assert wraps >= params.thrusters.n                # every azimuth crossed +-180 deg and was cut there
    hull = fig.axes[2]
    marks = [(float(ln.get_xdata()[0]), float(ln.get_ydata()[0])) for ln in hull.get_lines()
             if ln.get_marker() == "o"]
    want = [(float(y), float(x)) for x, y in params.thrusters.positions_m]          # (starboard, forward)
    assert sorted(marks) == sorted(want)
    numbers = sorted(tx.get_text() for tx in hull.texts if tx.get_text().isdigit())
    assert numbers == [str(i) for i in range(1, params.thrusters.n + 1)]
    import matplotlib.pyplot as plt
    plt.close("all")


# ------------------------------------------------------------------ handback.png
def _handback_case(shift: float, excursion: float, overshoot: float):
    t = np.arange(0.0, 40.0, 0.1)
    psi = np.radians(3.0 * np.exp(-t / 5.0) * np.cos(t / 3.0) + shift)
    e = 0.5 * np.exp(-t / 6.0) * np.cos(t / 4.0) + shift
    log = {"t": t, "psi": psi, "cross_track_m": e}
    hb = {"t_handback_s": 2.0, "heading_excursion_deg": excursion, "cross_track_overshoot_m": overshoot,
          "settling_time_s": 12.0}
    return log, np.zeros_like(t), {"handback": hb}


def test_handback_plot_every_curve_visible_and_says_what_it_measures(tmp_path, monkeypatch):
    from hil.views.handback import plot_handback

    cases = {"steady_push": _handback_case(0.0, 1.2, 0.1), "flicker": _handback_case(0.0, 1.2, 0.1),
             "loss_of_signal": _handback_case(0.3, 2.0, 0.2)}
    logs = {k: (v[0], None) for k, v in cases.items()}
    courses = {k: v[1] for k, v in cases.items()}
    results = {k: v[2] for k, v in cases.items()}
    limits = {"settle_band_m": 0.1, "settling_time_s": 30.0, "heading_excursion_deg": 5.0,
              "cross_track_overshoot_m": 0.3}
    captured = _keep_figure(monkeypatch)
    plot_handback(logs, courses, results, limits, tmp_path / "handback.png")
    fig = captured["fig"]
    top, bottom = fig.axes[:2]
    curves = [ln for ln in top.get_lines() if len(ln.get_xdata()) > 10]
    assert len(curves) == 2                                         # the coinciding pair drawn once ...
    labels = [ln.get_label() for ln in curves]
    assert any("steady push = flicker" in lb for lb in labels), labels   # ... and named together
    assert len({(ln.get_color(), str(ln.get_linestyle())) for ln in curves}) == 2
    for lb in labels:
        assert "excursion" in lb and "overshoot" in lb and "settled" in lb
    title = top.get_title()
    assert "excursion <= 5 deg" in title and "overshoot <= 0.3 m" in title and "30 s" in title
    # the markers show where each metric is measured: one excursion and one overshoot marker per curve
    assert len([ln for ln in top.get_lines() if ln.get_marker() in ("^", "v") and len(ln.get_xdata()) == 1]) == 2
    assert len([ln for ln in bottom.get_lines() if ln.get_marker() == "X" and len(ln.get_xdata()) == 1]) == 2
    legend = " ".join(tx.get_text() for tx in bottom.get_legend().get_texts())
    assert "overshoot" in legend and "settling bound 30 s" in legend
    import matplotlib.pyplot as plt
    plt.close("all")


# ------------------------------------------------------------------ ROC frames
class _Render:
    def __init__(self, image, hazards):
        self.image = image
        self.pose = np.array([0.0, 0.0, 0.0])
        self.camera = None
        self.hazards = hazards


def _row():
    return {"t": 30.0, "mode": 1, "alpha": 0.0, "human_weight": 0.5, "autonomy_weight": 1.0,
            "joystick_active": False, "order": 0, "speed_m_s": 0.5, "choice_id": None}


@pytest.mark.parametrize("bbox", [(0, 0, 1279, 719), (-20, 300, 40, 400), (1250, -10, 1300, 60)])
def test_roc_hazard_box_drawn_whole_at_the_image_edge(bbox):
    """A hazard box at or past the image edge: all four sides of its frame are inside the camera image."""
    from hil.views.roc_view import annotate_frame

    H, W = 720, 1280
    hz = {"kind": "fire", "position_body": np.array([40.0, 5.0]), "position_n": np.array([40.0, 5.0]),
          "bbox": bbox, "visible": True}
    out = annotate_frame(_Render(np.zeros((H, W, 3), np.uint8), [hz]), _row())
    bh = int(84 * W / 1280.0)
    cam = out[bh:bh + H]
    red = (cam[..., 0] > 200) & (cam[..., 1] < 90) & (cam[..., 2] < 90)
    u0, v0 = max(bbox[0] - 4, 0), max(bbox[1] - 4, 0)
    u1, v1 = min(bbox[2] + 4, W - 1), min(bbox[3] + 4, H - 1)
    rows, cols = np.nonzero(red)
    assert rows.size
    # each side has red pixels within a few pixels of where it belongs, none cut off by the border
    assert abs(rows.min() - v0) <= 4 and abs(rows.max() - v1) <= 4
    assert abs(cols.min() - u0) <= 4 and abs(cols.max() - u1) <= 4
    for side in (red[:, cols.min()], red[:, cols.max()], red[rows.min(), :], red[rows.max(), :]):
        assert np.count_nonzero(side) > 5


def test_roc_decision_frame_ranges_from_the_pose_at_the_decision():
    """The decision frame keeps the alert's image but measures the hazard's distance from where the
    vessel is at the decision (and says so)."""
    from hil.views.roc_view import _hazards_at

    hz = {"kind": "fire", "position_n": np.array([100.0, 0.0]), "position_body": np.array([100.0, 0.0]),
          "bbox": (600, 300, 680, 380), "visible": True}
    pose_now = np.array([60.0, 0.0, 0.0])                    # 40 m closer than at the alert
    moved = _hazards_at([hz], pose_now)[0]
    assert np.hypot(*moved["position_body"]) == pytest.approx(40.0)
    assert moved["bbox"] == hz["bbox"]                         # the box stays the image's
    np.testing.assert_allclose(moved["range_pose"], pose_now)
    turned = _hazards_at([hz], np.array([0.0, 0.0, math.pi / 2]))[0]
    assert math.degrees(math.atan2(turned["position_body"][1], turned["position_body"][0])) == pytest.approx(-90.0)


def test_handback_plot_one_column_per_speed(tmp_path, monkeypatch):
    """speed key -> profile -> ...: a column per speed, each titled with its speed and its own curves."""
    from hil.views.handback import plot_handback

    logs, courses, results = {}, {}, {}
    for key, kn, shift in (("1kn", 1.0, 0.0), ("2kn", 2.0, 0.2)):
        cases = {"push_release": _handback_case(shift, 1.0, 0.1), "retouch": _handback_case(shift + 0.1, 1.5, 0.1)}
        logs[key] = {k: (v[0], None) for k, v in cases.items()}
        courses[key] = {k: v[1] for k, v in cases.items()}
        results[key] = {k: dict(v[2], speed_kn=kn) for k, v in cases.items()}
    limits = {"settle_band_m": 0.1, "settling_time_s": 30.0, "heading_excursion_deg": 5.0,
              "cross_track_overshoot_m": 0.3}
    captured = _keep_figure(monkeypatch)
    plot_handback(logs, courses, results, limits, tmp_path / "handback.png")
    fig = captured["fig"]
    assert len(fig.axes) == 4
    tops = [ax for ax in fig.axes if ax.get_title()]
    assert [t.get_title() for t in tops] == ["Hand-back at 1 kn", "Hand-back at 2 kn"]
    sup = fig._suptitle.get_text()                      # the bounds once, above both columns
    assert "excursion <= 5 deg" in sup and "overshoot <= 0.3 m" in sup and "30 s" in sup
    for ax in tops:
        assert len([ln for ln in ax.get_lines() if len(ln.get_xdata()) > 10]) == 2
    import matplotlib.pyplot as plt
    plt.close("all")
