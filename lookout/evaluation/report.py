"""Output files of an evaluation run: CSV tables, JSON records, plots and ``report.md``.

Every file is written to a temporary name in the output folder and renamed
when complete.
"""
from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path

from vessel_model.files import atomic_write_text

from .alignment import ALL, AlignmentRow
from .tables import AwarenessRow, LatencyRow

__all__ = ["write_text", "write_csv", "write_json", "fmt"]


def write_text(path: Path, text: str) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, text)
    return path


def _cell(v):
    if isinstance(v, float):
        return "nan" if not math.isfinite(v) else f"{v:.6g}"
    return v


def write_csv(path: Path, columns, rows) -> Path:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow([_cell(v) for v in r])
    return write_text(path, buf.getvalue())


def _json_default(o):
    import numpy as np

    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


def write_json(path: Path, data, indent=1) -> Path:
    return write_text(path, json.dumps(data, indent=indent, default=_json_default) + "\n")


def fmt(v, digits=2) -> str:
    """A number for a Markdown table ('-' for nan)."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{digits}f}"


def alignment_markdown(rows, labels: dict) -> str:
    lines = ["| method | category | n | Accept@1 [95 % CI] | Best@1 [95 % CI] | latency mean [s] |",
             "|---|---|---:|---|---|---:|"]
    for r in rows:
        lines.append(f"| {labels.get(r.method, r.method)} | {r.category} | {r.n} | "
                     f"{fmt(r.accept_at_1)} [{fmt(r.accept_low)}, {fmt(r.accept_high)}] | "
                     f"{fmt(r.best_at_1)} [{fmt(r.best_low)}, {fmt(r.best_high)}] | {fmt(r.latency_mean_s, 3)} |")
    return "\n".join(lines)


def risk_markdown(summaries, labels: dict) -> str:
    if not summaries:
        return "_no method_"
    hz = summaries[0].horizons_s
    head = "| method | n | " + " | ".join(f"Delta d {h:g} s [m] mean [min, max]" for h in hz) + " |"
    lines = [head, "|---|---:|" + "---|" * len(hz)]
    for s in summaries:
        cells = [f"{fmt(s.mean_m[i], 1)} [{fmt(s.min_m[i], 1)}, {fmt(s.max_m[i], 1)}]" for i in range(len(hz))]
        lines.append(f"| {labels.get(s.method, s.method)} | {s.n} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def awareness_markdown(rows: list) -> str:
    lines = ["| method | category | calls | awareness mean [95 % CI] | H / I / A | call latency mean [95 % CI], median [s] |",
             "|---|---|---:|---|---|---|"]
    for r in rows:
        lines.append(f"| {r.method} | {r.category} | {r.n_calls} | {fmt(r.awareness_mean, 3)} "
                     f"[{fmt(r.awareness_low, 3)}, {fmt(r.awareness_high, 3)}] | "
                     f"{fmt(r.hazard_mean)} / {fmt(r.implication_mean)} / {fmt(r.action_mean)} | "
                     f"{fmt(r.latency_call_mean_s)} [{fmt(r.latency_call_low_s)}, {fmt(r.latency_call_high_s)}], "
                     f"{fmt(r.latency_call_median_s)} |")
    return "\n".join(lines)


def latency_markdown(rows: list, labels: dict) -> str:
    lines = ["| method | level | n | mean [95 % CI] [s] | median [s] |", "|---|---|---:|---|---:|"]
    for r in rows:
        if r.category != ALL:
            continue
        lines.append(f"| {labels.get(r.method, r.method)} | {r.level} | {r.n} | {fmt(r.mean_s, 4)} "
                     f"[{fmt(r.low_s, 4)}, {fmt(r.high_s, 4)}] | {fmt(r.median_s, 4)} |")
    return "\n".join(lines)


# re-exported for the writer in evaluate.py
CSV_ALIGNMENT = AlignmentRow.CSV_COLUMNS
CSV_AWARENESS = AwarenessRow.CSV_COLUMNS
CSV_LATENCY = LatencyRow.CSV_COLUMNS
