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
