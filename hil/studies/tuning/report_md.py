"""``report.md`` of a study: settings, the best trial, best vs shipped on the held-out set, importances."""
from __future__ import annotations

import math
import statistics

from hil.studies.tuning.evaluation import Evaluation

__all__ = ["report_md"]


def _f(v, digits: int = 4) -> str:
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        if not math.isfinite(v):
            return "-"
        return f"{v:.{digits}g}"
    return str(v)


def _change(new, old) -> str:
    if new is None or old is None or not old:
        return "-"
    return f"{100.0 * (new - old) / abs(old):+.1f} %"


def _table(spec, best, shipped) -> list:
    lines = ["| figure | shipped | tuned | change |", "|---|---|---|---|"]
    for i, o in enumerate(spec.objectives):
        a = shipped.objectives[i] if shipped.objectives else None
        b = best.objectives[i] if best.objectives else None
        lines.append(f"| objective: {o.label} ({o.direction}) | {_f(a)} | {_f(b)} | {_change(b, a)} |")
    for i, c in enumerate(spec.constraints):
        a = shipped.constraints[i] if shipped.constraints else None
        b = best.constraints[i] if best.constraints else None
        ok = "" if not best.violations else (" (met)" if best.violations[i] <= 0 else " (**violated**)")
        lines.append(f"| constraint: {c.label}{ok} | {_f(a)} | {_f(b)} | {_change(b, a)} |")
    return lines


def _per_case_summary(spec, metric, best, shipped) -> str:
    """``- metric: tuned better in k of n cases; median change per case x %`` (robust to one outlier case)."""
    o = next(o for o in spec.objectives if o.metric == metric)
    sign = 1 if o.direction == "minimize" else -1
    pairs = [(cs["metrics"][metric], cb["metrics"][metric]) for cb, cs in zip(best.cases, shipped.cases)]
    better = sum(sign * (t - sh) < 0 for sh, t in pairs)
    changes = [(t - sh) / abs(sh) for sh, t in pairs if sh]
    med = f"{100.0 * statistics.median(changes):+.1f} %" if changes else "-"
    return f"- {metric}: tuned better in {better} of {len(pairs)} cases; median change per case {med}"


def screen_lines(spec) -> list:
    """The ``within_capability`` screen: every dropped case with its mean wind and Level 1 limit."""
    if spec.screen is None:
        return ["Capability screen: off (`within_capability` not set); conditions beyond the vessel's Level 1 "
                "limit are not screened.", ""]
    L = [f"## Capability screen (`within_capability`, utilisation {spec.screen['utilisation']:g})", ""]
    for held_out, name in ((False, "condition set"), (True, "held-out set")):
        kept, dropped = spec.screened({}, held_out)
        if not dropped:
            L.append(f"- {name}: all {len(kept)} cases inside the Level 1 envelope")
            continue
        L.append(f"- {name}: {len(dropped)} case(s) outside the envelope dropped"
                 + (", refilled by further samples" if spec.screen["refill"] else "") + f"; {len(kept)} kept:")
        for v in dropped:
            cond = ", ".join(f"{k}={_f(x, 4)}" for k, x in v.conditions.items())
            L.append(f"  - {v.label}: wind {v.wind_m_s:.2f} m/s at {v.wind_rel_deg:+.0f} deg off the bow, "
                     f"{v.condition}: Level 1 limit {v.limit_m_s:.2f} m/s ({cond})")
    return L + [""]


def report_md(spec, res, imps: dict) -> str:
    """The Markdown report of :class:`hil.studies.tuning.report.StudyResult` ``res``."""
    info = res.info
    L = [f"# Tuning study `{spec.name}`", ""]
    if spec.description:
        L += [spec.description.strip(), ""]
    c = res.counts
    L += [f"- study file: `{spec.source}`; runner `{spec.runner}` {spec.options or ''}",
          f"- sampler: {spec.sampler_name} (seed {spec.seed}); trials: {c['complete'] + c['failed']} "
          f"({c['complete']} complete, {c['failed']} failed, {c['feasible']} feasible); this run: {res.ran}",
          f"- condition set: {len(res.shipped.cases) if res.shipped else '?'} cases "
          f"({len(spec.bases)} base scenario(s) x {spec.conditions.get('sampling', 'grid')} sample of "
          f"{', '.join(spec.conditions.get('vary') or {})}, seed {spec.conditions.get('seed', 0)}); held-out set: "
          f"seed {spec.held_out.get('seed')}",
          f"- executor: {info.get('scheduler')} ({info.get('workers')} worker(s))", "",
          *screen_lines(spec),
          "## Parameters", "", "| key | range | shipped | best |", "|---|---|---|---|"]
    defaults = spec.defaults()
    for p in spec.parameters:
        b = res.best.params.get(p.key) if res.best is not None else None
        L.append(f"| `{p.key}` | {p.describe()} | {_f(defaults.get(p.key))} | {_f(b)} |")
    L.append("")
    if res.best is None:
        L += ["## No trial meets the constraints", ""]
        if res.closest is not None:
            t = res.closest
            viol = t.user_attrs.get("violations", [])
            vals = t.user_attrs.get("constraints", [])
            L.append(f"Closest: trial {t.number} ({', '.join(f'{k}={_f(v)}' for k, v in t.params.items())}):")
            L.append("")
            for con, v, x in zip(spec.constraints, vals, viol):
                L.append(f"- {con.label}: {_f(v)} ({'met' if x <= 0 else f'misses by {_f(x)}'})")
        else:
            L.append("No trial completed.")
        L.append("")
    else:
        t = res.best
        L += ["## Best trial", "",
              f"Trial {t.number}: " + ", ".join(f"{o.label} = {_f(v)}" for o, v in zip(spec.objectives, t.values)),
              "", "`best.yaml` holds its parameters as an override file:", "",
              "```", "semantic-lookout simulate SCENARIO --override best.yaml --out DIR", "```", ""]
        if res.shipped is not None and res.shipped.objectives:
            bt = Evaluation(values=dict(t.params), objectives=list(t.values),
                            constraints=t.user_attrs.get("constraints"), violations=t.user_attrs.get("violations"))
            L += ["On the condition set the optimiser saw:", "", *_table(spec, bt, res.shipped), ""]
        ho = res.held_out
        if ho:
            b, s = ho["best"], ho["shipped"]
            L += ["## Held-out conditions (never seen by the optimiser)", ""]
            if b.ok and s.ok:
                objs = list(dict.fromkeys([o.metric for o in spec.objectives]))
                L += [f"{len(b.cases)} cases (seed {spec.held_out.get('seed')}):", "", *_table(spec, b, s), ""]
                L += [_per_case_summary(spec, m, b, s) for m in objs] + [""]
                L += ["Per case:", "", "| case | conditions | " + " | ".join(f"{m} shipped / tuned" for m in objs)
                      + " |", "|---|---|" + "---|" * len(objs)]
                for cb, cs in zip(b.cases, s.cases):
                    cond = ", ".join(f"{k}={_f(v, 3)}" for k, v in cb["conditions"].items())
                    L.append(f"| {cb['label']} | {cond} | " + " | ".join(
                        f"{_f(cs['metrics'][m])} / {_f(cb['metrics'][m])}" for m in objs) + " |")
                L.append("")
            else:
                L += [f"Held-out evaluation failed: best: {b.error or 'ok'}; shipped: {s.error or 'ok'}", ""]
    if imps:
        L += ["## Parameter importances (PED-ANOVA)", ""]
        for label, imp in imps.items():
            if "error" in imp:
                L.append(f"- {label}: not available ({imp['error']})")
                continue
            L.append(f"- {label}: " + ", ".join(f"`{k}` {v:.2f}" for k, v in imp.items()))
        L.append("")
    L += ["## Files", "", "`trials.csv` (every trial, per-case metrics), `best.yaml`, `best/<base>.yaml`, "
          "`convergence.png`" + (", `pareto.png`" if len(spec.objectives) > 1 else "")
          + ", `importances.json`/`.png`, `held_out.json`, `shipped.json`, `study.journal` (Optuna; `--resume`)."]
    return "\n".join(L) + "\n"
