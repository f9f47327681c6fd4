"""Campaign report: ``report.md`` and plots from the rows of ``cases.csv``.

For the ok cases:

- ``plots/metric_<name>.png``: the metric against each varied key, a
  scatter for a numeric key, a box per value for a categorical one (one
  panel per key);
- sensitivity of each metric to each varied key, two measures side by side:
  the first-order variance share S1 = Var(E[y | x]) / Var(y) (x binned in
  up to 8 quantile bins when it has more distinct values; 0 = no effect, 1 =
  the key explains all of the variance alone) and, for numeric keys, the
  Spearman rank correlation rho (monotone trend and its sign). Keys are
  ranked by S1; ``plots/sensitivity.png`` is the S1 heat map (metrics x keys);
- for each pass/fail metric (a boolean in the summaries) the failure map
  ``plots/failure_<name>.png``: the share of failing cases over the two most
  influential keys for that metric (cells = their values or bins, each
  annotated with its share and case count; only for metrics that fail
  somewhere).

Constant metrics appear in the tables only; at most :data:`MAX_METRIC_PLOTS`
metric figures are drawn.

Failed cases are listed with their one-line errors; incomplete ones are counted.
"""
from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np

from vessel_model.files import atomic_path, atomic_write_text

__all__ = ["write_report", "sensitivity", "first_order_share", "spearman"]

MAX_BINS = 8
#: Metric-against-key figures drawn at most (the rest are in the tables).
MAX_METRIC_PLOTS = 12


def _num(v):
    if isinstance(v, bool):
        return float(v)
    if isinstance(v, (int, float)) and math.isfinite(v):
        return float(v)
    return math.nan


def _is_numeric_key(values) -> bool:
    vals = [v for v in values if v is not None]
    return bool(vals) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals)


def _codes(values):
    """Integer group codes of ``values`` (bins for many distinct numbers) and the group labels."""
    vals = list(values)
    if _is_numeric_key(vals):
        x = np.array([float(v) for v in vals])
        uniq = np.unique(x)
        if len(uniq) <= MAX_BINS:
            return np.searchsorted(uniq, x), [f"{u:g}" for u in uniq]
        edges = np.quantile(x, np.linspace(0, 1, MAX_BINS + 1))
        edges = np.unique(edges)
        idx = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, len(edges) - 2)
        return idx, [f"{edges[i]:.3g}..{edges[i + 1]:.3g}" for i in range(len(edges) - 1)]
    labels = []
    for v in vals:
        s = str(v)
        if s not in labels:
            labels.append(s)
    return np.array([labels.index(str(v)) for v in vals]), labels


def first_order_share(x_values, y) -> float:
    """S1 = Var(E[y | x]) / Var(y) with ``x`` grouped by value or quantile bin (nan if y is constant)."""
    y = np.asarray(y, dtype=float)
    ok = np.isfinite(y)
    if ok.sum() < 2:
        return math.nan
    codes, _ = _codes([v for v, k in zip(x_values, ok) if k])
    y = y[ok]
    var = y.var()
    if var <= 0:
        return math.nan
    means = np.array([y[codes == c].mean() for c in codes])
    share = float(np.clip(means.var() / var, 0.0, 1.0))
    return 0.0 if share < 1e-12 else share  # round-off of a key without effect


def _ranks(a: np.ndarray) -> np.ndarray:
    """Ranks 1..n with ties given their average rank."""
    order = np.argsort(a, kind="mergesort")
    s = a[order]
    ranks = np.empty(len(a))
    i = 0
    while i < len(s):
        j = i
        while j + 1 < len(s) and s[j + 1] == s[i]:
            j += 1
        ranks[order[i:j + 1]] = 0.5 * (i + j) + 1.0
        i = j + 1
    return ranks


def spearman(x, y) -> float:
    """Spearman rank correlation: Pearson's r of the (tie-averaged) ranks; nan when undefined."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 3 or np.ptp(x[ok]) == 0 or np.ptp(y[ok]) == 0:
        return math.nan
    return float(np.corrcoef(_ranks(x[ok]), _ranks(y[ok]))[0, 1])


def sensitivity(rows: list, keys: list, metric: str) -> list:
    """``[(key, S1, rho)]`` for one metric over the ok rows, most influential first."""
    ok = [r for r in rows if r["status"] == "ok"]
    y = [_num(r.get(metric)) for r in ok]
    out = []
    for k in keys:
        xv = [r.get(k) for r in ok]
        s1 = first_order_share(xv, y)
        rho = spearman([_num(v) for v in xv], y) if _is_numeric_key(xv) else math.nan
        out.append((k, s1, rho))
    return sorted(out, key=lambda t: (-(t[1] if math.isfinite(t[1]) else -1.0), t[0]))


def _fmt(v) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    if isinstance(v, float):
        return f"{v:.3g}"
    return str(v)


def _save(fig, path: Path) -> None:
    import matplotlib.pyplot as plt
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=90)
    plt.close(fig)


def _plot_metric(path: Path, rows, keys, metric) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in rows if r["status"] == "ok"]
    n = len(keys)
    cols = min(n, 3)
    nrow = int(math.ceil(n / cols))
    fig, axes = plt.subplots(nrow, cols, figsize=(4.2 * cols, 3.2 * nrow), squeeze=False)
    for ax, k in zip(axes.ravel(), keys):
        xv = [r.get(k) for r in ok]
        y = np.array([_num(r.get(metric)) for r in ok])
        if _is_numeric_key(xv):
            ax.scatter([float(v) for v in xv], y, s=14, alpha=0.7)
        else:
            codes, labels = _codes(xv)
            data = [y[(codes == i) & np.isfinite(y)] for i in range(len(labels))]
            ax.boxplot(data, showmeans=True)
            ax.set_xticks(range(1, len(labels) + 1), labels, rotation=20)
        ax.set_xlabel(k)
        ax.set_ylabel(metric)
        ax.grid(alpha=0.3)
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    fig.suptitle(f"{metric} ({len(ok)} ok cases)")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # tight_layout on long labels
        fig.tight_layout()
    _save(fig, path)


def _plot_sensitivity(path: Path, table: dict, keys: list) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    metrics = list(table)
    S = np.array([[dict((k, s) for k, s, _ in table[m]).get(k, math.nan) for k in keys] for m in metrics])
    fig, ax = plt.subplots(figsize=(1.6 + 1.3 * len(keys), 1.0 + 0.42 * len(metrics)))
    im = ax.imshow(np.nan_to_num(S, nan=0.0), vmin=0, vmax=1, cmap="viridis", aspect="auto")
    for i in range(len(metrics)):
        for j in range(len(keys)):
            ax.text(j, i, _fmt(S[i, j]), ha="center", va="center", fontsize=8,
                    color="white" if not (S[i, j] > 0.6) else "black")
    ax.set_xticks(range(len(keys)), keys, rotation=20, ha="right")
    ax.set_yticks(range(len(metrics)), metrics)
    fig.colorbar(im, ax=ax, label="first-order variance share S1")
    ax.set_title("sensitivity of each metric to each varied key")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fig.tight_layout()
    _save(fig, path)


def _plot_failure_map(path: Path, rows, metric, k1, k2) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in rows if r["status"] == "ok" and isinstance(r.get(metric), bool)]
    c1, l1 = _codes([r.get(k1) for r in ok])
    fail = np.array([not r[metric] for r in ok], dtype=float)
    if k2 is None:
        c2, l2 = np.zeros(len(ok), dtype=int), [""]
    else:
        c2, l2 = _codes([r.get(k2) for r in ok])
    share = np.full((len(l2), len(l1)), np.nan)
    count = np.zeros_like(share)
    for i in range(len(l2)):
        for j in range(len(l1)):
            m = (c2 == i) & (c1 == j)
            if m.any():
                share[i, j] = fail[m].mean()
                count[i, j] = m.sum()
    fig, ax = plt.subplots(figsize=(1.5 + 0.8 * len(l1), 1.3 + 0.5 * len(l2)))
    im = ax.imshow(share, vmin=0, vmax=1, cmap="RdYlGn_r", origin="lower", aspect="auto")
    for i in range(len(l2)):
        for j in range(len(l1)):
            if count[i, j]:
                ax.text(j, i, f"{share[i, j]:.0%}\n({int(count[i, j])})", ha="center", va="center", fontsize=7)
    ax.set_xticks(range(len(l1)), l1, rotation=30, ha="right")
    ax.set_xlabel(k1)
    ax.set_yticks(range(len(l2)), l2)
    if k2 is not None:
        ax.set_ylabel(k2)
    fig.colorbar(im, ax=ax, label="share of cases failing")
    ax.set_title(f"failure map: {metric}")
    fig.tight_layout()
    _save(fig, path)


def write_report(out_dir, spec, rows: list, metrics: list, info: dict) -> dict:
    """Write ``report.md`` and ``plots/*.png``; returns the file names written (relative to ``out_dir``)."""
    out = Path(out_dir)
    plots = out / "plots"
    plots.mkdir(parents=True, exist_ok=True)
    keys = list(spec.keys)
    ok = [r for r in rows if r["status"] == "ok"]
    counts = {s: sum(1 for r in rows if r["status"] == s) for s in ("ok", "failed", "incomplete")}
    numeric = [m for m in metrics if any(math.isfinite(_num(r.get(m))) for r in ok)]
    passfail = [m for m in metrics if ok and all(isinstance(r.get(m), bool) for r in ok if r.get(m) is not None)
                and any(isinstance(r.get(m), bool) for r in ok)]
    varying = [m for m in numeric if len({_num(r.get(m)) for r in ok} - {math.nan}) > 1]
    plotted = [m for m in varying if m not in passfail][:MAX_METRIC_PLOTS]
    failing = [m for m in passfail if any(r.get(m) is False for r in ok)]
    written = []
    table = {}
    for m in varying:
        table[m] = sensitivity(rows, keys, m)
    lines = [f"# Campaign {spec.name}", ""]
    if spec.description:
        lines += [spec.description, ""]
    lines += [f"- runner: `{spec.runner}`; base: `{spec.base_file or '(in code)'}`",
              f"- sampling: {spec.sampling}" + (f", n = {spec.n}, seed = {spec.seed}" if spec.sampling != "grid" else
                                                f" ({len(rows)} cases)"),
              f"- varied keys: {', '.join(f'`{k}`' for k in keys)}",
              f"- cases: {len(rows)}: {counts['ok']} ok, {counts['failed']} failed, {counts['incomplete']} incomplete"
              + ("" if counts["incomplete"] == 0 else " (PARTIAL: rerun the same command to finish)"),
              f"- executed on: {info.get('scheduler')} ({info.get('workers')} workers); started {info.get('started')}",
              ""]
    if not ok:
        lines += ["No case finished ok: nothing to plot.", ""]
    if ok and numeric:
        lines += ["## Metrics over the ok cases", "", "| metric | min | median | max |", "|---|---|---|---|"]
        for m in numeric:
            y = np.array([_num(r.get(m)) for r in ok])
            y = y[np.isfinite(y)]
            lines.append(f"| `{m}` | {_fmt(float(y.min()))} | {_fmt(float(np.median(y)))} | {_fmt(float(y.max()))} |"
                         if y.size else f"| `{m}` | - | - | - |")
        lines.append("")
    if passfail:
        lines += ["## Pass/fail metrics", "", "| metric | pass | fail | pass share |", "|---|---|---|---|"]
        for m in passfail:
            v = [r[m] for r in ok if isinstance(r.get(m), bool)]
            lines.append(f"| `{m}` | {sum(v)} | {len(v) - sum(v)} | {sum(v) / len(v):.0%} |")
        lines.append("")
    if table and len(ok) >= 2:
        lines += ["## Sensitivity", "",
                  "First-order variance share S1 = Var(E[y | x]) / Var(y) of each varied key (x grouped by value, "
                  f"or in up to {MAX_BINS} quantile bins), and the Spearman rank correlation rho for numeric keys. "
                  "Keys ranked by S1 per metric.", "",
                  "| metric | ranking (S1, rho) |", "|---|---|"]
        for m, ranked in table.items():
            lines.append(f"| `{m}` | " + "; ".join(f"`{k}` ({_fmt(s)}, {_fmt(r)})" for k, s, r in ranked) + " |")
        lines.append("")
        _plot_sensitivity(plots / "sensitivity.png", table, keys)
        written.append("plots/sensitivity.png")
        lines += ["![sensitivity](plots/sensitivity.png)", ""]
    if plotted:
        lines += ["## Metric against each varied key", ""]
        skipped = [m for m in varying if m not in passfail and m not in plotted]
        if skipped:
            lines += [f"(plots for the first {MAX_METRIC_PLOTS} varying metrics; not plotted: "
                      + ", ".join(f"`{m}`" for m in skipped) + ")", ""]
        for m in plotted:
            name = f"plots/metric_{_safe(m)}.png"
            _plot_metric(out / name, rows, keys, m)
            written.append(name)
            lines += [f"![{m}]({name})", ""]
    if failing:
        lines += ["## Failure maps", ""]
        for m in failing:
            ranked = sensitivity(rows, keys, m)
            top = [k for k, _, _ in ranked[:2]]
            k1, k2 = top[0], (top[1] if len(top) > 1 else None)
            name = f"plots/failure_{_safe(m)}.png"
            _plot_failure_map(out / name, rows, m, k1, k2)
            written.append(name)
            lines += [f"`{m}` over `{k1}`" + (f" and `{k2}`" if k2 else "") + " (its most influential keys):", "",
                      f"![failure map {m}]({name})", ""]
    failed = [r for r in rows if r["status"] == "failed"]
    if failed:
        lines += ["## Failed cases", "", "| case | " + " | ".join(keys) + " | error |",
                  "|---|" + "---|" * len(keys) + "---|"]
        for r in failed[:50]:
            lines.append(f"| `{r['case_id']}` | " + " | ".join(_fmt(r.get(k)) for k in keys)
                         + f" | {str(r.get('error', '')).replace('|', '/')} |")
        if len(failed) > 50:
            lines.append(f"| ... {len(failed) - 50} more in cases.csv | |")
        lines.append("")
    atomic_write_text(out / "report.md", "\n".join(lines))
    return {"report": "report.md", "plots": written}


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name)
