"""The outputs of a study: trials.csv, best.yaml, plots, importances, the held-out comparison, report.md.

- ``trials.csv``: one row per trial: number, state, the parameters, the
  objectives, the constraint values and ``feasible``, the error of a failed
  trial, and every case's objective/constraint metrics (``<case>.<metric>``);
- ``best.yaml``: the best feasible trial's parameters as a nested override
  file (``simulate SCENARIO --override best.yaml`` applies it); with several
  objectives, the Pareto-optimal feasible trial best in the first objective;
  ``best/<base>.yaml``: each base scenario with it applied;
- ``convergence.png`` (first objective per trial, the best so far, the shipped
  value), ``pareto.png`` (several objectives), ``importances.json`` and
  ``importances.png`` (Optuna's PED-ANOVA importances per objective);
- ``screened.json`` (with ``within_capability``): the cases dropped as outside the Level 1 envelope.
- ``held_out.json`` and ``report.md``: best vs shipped on the held-out
  condition set (the optimiser never saw it).

No feasible trial: no ``best.yaml``; ``report.md`` and the result name the
trial closest to feasible (smallest total violation).
"""
from __future__ import annotations

import json
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import optuna
import yaml

from hil.studies.campaign.execute import jsonable, write_cases_csv
from hil.studies.simulate import deep_merge
from hil.studies.tuning.evaluation import Evaluation, evaluate_many
from hil.studies.tuning.report_md import report_md
from hil.studies.tuning.spec import StudySpec, nested
from hil.views.plots import pyplot, save_figure
from vessel_model.files import atomic_write_text

__all__ = ["StudyResult", "write_outputs", "pick_best", "closest_trial", "trial_rows"]

COMPLETE = optuna.trial.TrialState.COMPLETE
FAIL = optuna.trial.TrialState.FAIL


@dataclass
class StudyResult:
    """What :func:`hil.studies.tuning.run_study` returns.

    Attributes
    ----------
    out_dir : Path
    study : optuna.Study
    ran : int
        Trials run by this call.
    counts : dict
        ``complete``, ``failed``, ``feasible`` trials of the study.
    best : optuna.trial.FrozenTrial or None
        The best feasible trial (None: no trial meets the constraints).
    closest : FrozenTrial or None
        Without a feasible trial: the complete trial with the smallest total violation.
    shipped : Evaluation
        The shipped defaults on the condition set.
    held_out : dict
        ``{"best": Evaluation, "shipped": Evaluation}`` on the held-out set (when run).
    info : dict
        The content of ``study.json``.
    """

    out_dir: Path
    study: object
    ran: int
    counts: dict
    best: object = None
    closest: object = None
    shipped: Evaluation | None = None
    held_out: dict = field(default_factory=dict)
    info: dict = field(default_factory=dict)

    @property
    def feasible(self) -> bool:
        return self.best is not None


def _trials(study, lost=()) -> list:
    return [t for t in study.get_trials(deepcopy=False) if t.state in (COMPLETE, FAIL) and t.number not in lost]


def _feasible(t) -> bool:
    return t.state == COMPLETE and all(v <= 0 for v in t.user_attrs.get("violations", []))


def _dominates(a, b, signs) -> bool:
    return all(s * x <= s * y for s, x, y in zip(signs, a, b)) and any(s * x < s * y for s, x, y in zip(signs, a, b))


def pareto_front(trials, signs) -> list:
    """The trials no other trial dominates (``signs``: +1 minimise, -1 maximise per objective)."""
    return [t for t in trials if not any(_dominates(o.values, t.values, signs) for o in trials if o is not t)]


def _signs(spec: StudySpec) -> list:
    return [1 if o.direction == "minimize" else -1 for o in spec.objectives]


def pick_best(spec: StudySpec, study, lost=()):
    """The best feasible trial (several objectives: the Pareto-optimal one best in the first), or None."""
    feas = [t for t in _trials(study, lost) if _feasible(t)]
    if not feas:
        return None
    signs = _signs(spec)
    front = pareto_front(feas, signs) if len(signs) > 1 else feas
    return min(front, key=lambda t: (signs[0] * t.values[0], t.number))


def closest_trial(study, lost=()):
    """The complete trial with the smallest total constraint violation (None without complete trials)."""
    done = [t for t in _trials(study, lost) if t.state == COMPLETE]
    if not done:
        return None
    return min(done, key=lambda t: (sum(max(0.0, v) for v in t.user_attrs.get("violations", [])), t.number))


def trial_rows(spec: StudySpec, study, lost=()) -> tuple:
    """``(columns, rows)`` of ``trials.csv``."""
    trials = _trials(study, lost)
    labels = []
    for t in trials:
        for c in t.user_attrs.get("cases", []):
            if c["label"] not in labels:
                labels.append(c["label"])
    metrics = list(dict.fromkeys([o.metric for o in spec.objectives] + [c.metric for c in spec.constraints]))
    obj_cols = [o.label for o in spec.objectives]
    con_cols = [c.label for c in spec.constraints]
    columns = (["trial", "state", *spec.keys, *obj_cols, *con_cols, "feasible", "error", "wall_s"]
               + [f"{lab}.{m}" for lab in labels for m in metrics])
    rows = []
    for t in trials:
        row = {"trial": t.number, "state": "complete" if t.state == COMPLETE else "failed",
               **{k: t.params.get(k) for k in spec.keys}, "feasible": _feasible(t),
               "error": t.user_attrs.get("error", ""), "wall_s": t.user_attrs.get("wall_s")}
        if t.state == COMPLETE:
            row.update(zip(obj_cols, t.values))
        row.update(zip(con_cols, t.user_attrs.get("constraints", [])))
        for c in t.user_attrs.get("cases", []):
            for m in metrics:
                row[f"{c['label']}.{m}"] = c["metrics"].get(m)
        rows.append(row)
    return columns, rows


def _write_json(path: Path, obj) -> None:
    atomic_write_text(path, json.dumps(jsonable(obj), indent=2, allow_nan=False) + "\n")


def _plain(v):
    return v.item() if hasattr(v, "item") else v


def write_best(spec: StudySpec, best, out: Path) -> None:
    """``best.yaml`` (nested override) and ``best/<base>.yaml`` (each base with it applied)."""
    params = {k: _plain(best.params[k]) for k in spec.keys}
    values = ", ".join(f"{o.label} {v:.6g}" for o, v in zip(spec.objectives, best.values))
    head = (f"# study {spec.name}: trial {best.number} ({values}) - an override file:\n"
            f"#   semantic-lookout simulate SCENARIO --override best.yaml --out DIR\n")
    atomic_write_text(out / "best.yaml", head + yaml.safe_dump(nested(params), sort_keys=False))
    (out / "best").mkdir(exist_ok=True)
    for base in spec.bases:
        camp = spec.campaign(base, {})
        sc = deep_merge(camp.absolute(camp.base), nested(params))
        name = Path(base).stem if isinstance(base, str) else "base"
        atomic_write_text(out / "best" / f"{name}.yaml",
                          f"# {name} with study {spec.name}'s trial {best.number}\n"
                          + yaml.safe_dump(jsonable(sc), sort_keys=False))


def _plots(spec: StudySpec, study, shipped: Evaluation, out: Path, lost) -> None:
    plt = pyplot()
    trials = _trials(study, lost)
    done = [t for t in trials if t.state == COMPLETE]
    signs = _signs(spec)
    o0 = spec.objectives[0]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    if done:
        feas = [t for t in done if _feasible(t)]
        infeas = [t for t in done if not _feasible(t)]
        ax.scatter([t.number for t in feas], [t.values[0] for t in feas], s=14, label="feasible trial")
        if infeas:
            ax.scatter([t.number for t in infeas], [t.values[0] for t in infeas], s=14, marker="x",
                       color="0.6", label="violates a constraint")
        xs, ys, best = [], [], None
        for t in sorted(done, key=lambda t: t.number):
            if _feasible(t) and (best is None or signs[0] * t.values[0] < signs[0] * best):
                best = t.values[0]
            if best is not None:
                xs.append(t.number)
                ys.append(best)
        if xs:
            ax.step(xs, ys, where="post", color="C3", label="best feasible so far")
    if shipped is not None and shipped.objectives:
        ax.axhline(shipped.objectives[0], color="k", ls="--", lw=0.9, label="shipped defaults")
    vals = [t.values[0] for t in done]
    if vals and min(vals) > 0 and max(vals) / min(vals) > 20:
        ax.set_yscale("log")             # a few wild early trials would flatten the rest
    ax.set_xlabel("trial")
    ax.set_ylabel(o0.label)
    ax.set_title(f"{spec.name}: convergence ({spec.sampler_name})")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, out / "convergence.png")
    plt.close(fig)
    if len(spec.objectives) > 1 and done:
        fig, ax = plt.subplots(figsize=(6.5, 5))
        feas = [t for t in done if _feasible(t)]
        ax.scatter([t.values[0] for t in done], [t.values[1] for t in done], s=10, color="0.7", label="trials")
        front = sorted(pareto_front(feas, signs), key=lambda t: t.values[0])
        if front:
            ax.plot([t.values[0] for t in front], [t.values[1] for t in front], "o-", color="C3", ms=4,
                    label="Pareto front (feasible)")
        if shipped is not None and shipped.objectives:
            ax.plot(shipped.objectives[0], shipped.objectives[1], "k*", ms=12, label="shipped defaults")
        ax.set_xlabel(spec.objectives[0].label)
        ax.set_ylabel(spec.objectives[1].label)
        ax.set_title(f"{spec.name}: Pareto front")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        save_figure(fig, out / "pareto.png")
        plt.close(fig)


def importances(spec: StudySpec, study) -> dict:
    """Optuna's PED-ANOVA importance of each parameter per objective (empty with fewer than 4 complete trials)."""
    done = study.get_trials(deepcopy=False, states=(COMPLETE,))
    if len(done) < 4 or len(spec.keys) < 1:
        return {}
    out = {}
    for i, o in enumerate(spec.objectives):
        sign = 1.0 if o.direction == "minimize" else -1.0   # PED-ANOVA ranks what makes the target low
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                imp = optuna.importance.get_param_importances(
                    study, target=(lambda t, i=i, s=sign: s * t.values[i]),
                    evaluator=optuna.importance.PedAnovaImportanceEvaluator())
        except (RuntimeError, ValueError) as exc:
            out[o.label] = {"error": str(exc)}
            continue
        out[o.label] = {k: float(v) for k, v in imp.items()}
    return out


def _importance_plot(imps: dict, out: Path) -> None:
    good = {k: v for k, v in imps.items() if "error" not in v}
    if not good:
        return
    plt = pyplot()
    fig, axes = plt.subplots(1, len(good), figsize=(5.5 * len(good), 0.5 + 0.45 * max(len(v) for v in good.values())),
                             squeeze=False)
    for ax, (label, imp) in zip(axes[0], good.items()):
        keys = list(imp)[::-1]
        ax.barh(keys, [imp[k] for k in keys])
        ax.set_xlabel("importance (PED-ANOVA)")
        ax.set_title(label, fontsize=9)
        ax.tick_params(axis="y", labelsize=8)
    fig.tight_layout()
    save_figure(fig, out / "importances.png")
    plt.close(fig)


def screen_json(spec) -> dict:
    """``screened.json``: the capability screen's settings and, per set, the kept labels and the dropped cases."""
    out = {"within_capability": spec.screen}
    for held_out, name in ((False, "conditions"), (True, "held_out")):
        kept, dropped = spec.screened({}, held_out)
        out[name] = {"kept": [lab for lab, _ in kept], "dropped": [jsonable(v.as_dict()) for v in dropped]}
    return out


def _held_out(spec, executor, best, out, say) -> dict:
    p = out / "held_out.json"
    key = {"fingerprint": spec.fingerprint(), "best_trial": best.number, "params": jsonable(best.params)}
    try:
        d = json.loads(p.read_text(encoding="utf-8"))
        if all(d.get(k) == v for k, v in key.items()) and not (d["best"]["error"] or d["shipped"]["error"]):
            return {k: Evaluation.from_dict(d[k]) for k in ("best", "shipped")}
    except (OSError, ValueError, KeyError):
        pass
    say(f"study {spec.name}: best (trial {best.number}) and shipped defaults on the held-out condition set")
    shipped = evaluate_many(spec, executor, [{}], held_out=True, reference=True)[0]
    ref = {c.label: v for c, v in zip(spec.constraints, shipped.constraints or [])}
    tuned = evaluate_many(spec, executor, [dict(best.params)], held_out=True, shipped=ref)[0]
    _write_json(p, {**key, "best": tuned.as_dict(), "shipped": shipped.as_dict()})
    return {"best": tuned, "shipped": shipped}


def write_outputs(spec: StudySpec, study, out: Path, executor, shipped: Evaluation, shipped_ref: dict, info: dict,
                  ran: int, do_held_out: bool, say, report: bool = True) -> StudyResult:
    """Every output file of the study in ``out``; returns the :class:`StudyResult`."""
    lost = set(study.user_attrs.get("interrupted", []))
    trials = _trials(study, lost)
    counts = {"complete": sum(t.state == COMPLETE for t in trials), "failed": sum(t.state == FAIL for t in trials),
              "feasible": sum(_feasible(t) for t in trials)}
    columns, rows = trial_rows(spec, study, lost)
    write_cases_csv(out / "trials.csv", columns, rows)
    if spec.screen is not None:
        _write_json(out / "screened.json", screen_json(spec))
    best = pick_best(spec, study, lost)
    res = StudyResult(out_dir=out, study=study, ran=ran, counts=counts, best=best, shipped=shipped, info=info)
    if best is None:
        res.closest = closest_trial(study, lost)
        for f in ("best.yaml",):
            if (out / f).exists():
                (out / f).unlink()
    else:
        write_best(spec, best, out)
        if do_held_out:
            res.held_out = _held_out(spec, executor, best, out, say)
    imps = {}
    if report:
        try:
            _plots(spec, study, shipped, out, lost)
            imps = importances(spec, study)
            _write_json(out / "importances.json", imps)
            _importance_plot(imps, out)
        except Exception as exc:  # the plots never hide the results
            say(f"study {spec.name}: plots not written: {type(exc).__name__}: {exc}")
    info.update(counts=counts, ran=ran, best_trial=None if best is None else best.number,
                best_params=None if best is None else jsonable(best.params),
                best_values=None if best is None else list(best.values),
                closest_trial=None if res.closest is None else res.closest.number)
    if report:
        atomic_write_text(out / "report.md", report_md(spec, res, imps))
    return res
