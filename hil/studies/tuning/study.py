"""Running a study: Optuna asks, the condition set runs as campaign cases on Dask, Optuna is told.

:func:`run_study` does, in order:

1. checks the output folder (``--resume`` continues the study stored there,
   ``--fresh`` removes it, neither refuses a folder that holds one);
2. connects the executor once for the whole study: in this process
   (``workers == 1``), a :class:`distributed.LocalCluster` of ``workers``
   one-thread processes, or a running scheduler;
3. evaluates the shipped defaults on the condition set (once; kept in
   ``DIR/shipped.json``): the reference of relative constraints and of the
   report;
4. asks Optuna for trials (TPE / CMA-ES / NSGA-II / random, seeded; storage
   ``DIR/study.journal``, Optuna's JournalStorage), a batch at a time so the
   workers stay busy; each trial's condition set is expanded with the
   campaign's sampling and validated by the runner
   (:func:`hil.studies.campaign.prepare_cases`), its cases run through
   :func:`hil.studies.campaign.execute_case` (never raises), and the
   aggregated objectives and constraint values are told to Optuna. A case
   that fails, a value the scenario rejects, or a metric that is missing
   makes a *failed* trial (its error kept), never a crash;
5. runs the best trial and the shipped defaults on the held-out condition
   set (never seen by the optimiser) and writes the outputs
   (:mod:`hil.studies.tuning.report`).

An interruption leaves every finished trial in the journal; trials that
were running are marked failed on ``--resume`` and their parameters asked
again first, so no finished trial is repeated.
"""
from __future__ import annotations

import json
import math
import os
import shutil
import sys
import time
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

import optuna
from optuna.storages import JournalStorage
from optuna.storages.journal import JournalFileBackend

from hil.studies.campaign import get_runner
from hil.studies.campaign.execute import jsonable
from hil.studies.tuning.evaluation import Evaluation, Executor, StudyError, evaluate, evaluate_many
from hil.studies.tuning.report import StudyResult, write_outputs
from hil.studies.tuning.spec import StudySpec
from vessel_model.files import atomic_write_text

__all__ = ["run_study", "StudyError", "StudyResult", "Evaluation", "evaluate", "Executor", "OWNED"]

JOURNAL = "study.journal"
#: Files and folders of a study folder (what --fresh removes).
OWNED = (JOURNAL, "study.json", "shipped.json", "held_out.json", "trials.csv", "best.yaml", "report.md",
         "convergence.png", "pareto.png", "importances.png", "importances.json", "best")
def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


# --------------------------------------------------------------------------- Optuna

def _sampler(spec: StudySpec):
    # constraints reach the samplers through Trial.set_constraint (see _tell)
    name = spec.sampler_name
    if name == "tpe":
        return optuna.samplers.TPESampler(seed=spec.seed, multivariate=True,
                                          n_startup_trials=min(10, max(4, spec.trials // 5)))
    if name == "cmaes":
        return optuna.samplers.CmaEsSampler(seed=spec.seed, warn_independent_sampling=False)
    if name == "nsga2":
        return optuna.samplers.NSGAIISampler(seed=spec.seed)
    return optuna.samplers.RandomSampler(seed=spec.seed)


def open_study(spec: StudySpec, out: Path, create: bool):
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    storage = JournalStorage(JournalFileBackend(str(out / JOURNAL)))
    directions = [o.direction for o in spec.objectives]
    if create:
        return optuna.create_study(study_name=spec.name, storage=storage, directions=directions,
                                   sampler=_sampler(spec))
    return optuna.load_study(study_name=spec.name, storage=storage, sampler=_sampler(spec))


def _check_out(out: Path, spec: StudySpec, resume: bool, fresh: bool) -> bool:
    """True when a study is to be created (False: resumed)."""
    if out.exists() and not out.is_dir():
        raise StudyError(f"--out {out}: exists and is not a directory")
    journal = out / JOURNAL
    if not journal.exists():
        if out.is_dir() and any(p.name not in OWNED for p in out.iterdir()):
            raise StudyError(f"--out {out}: not empty and holds no study; choose an empty or new folder")
        if resume:
            raise StudyError(f"--resume: {out} holds no study ({JOURNAL} missing); run without --resume")
        return True
    if fresh:
        return True
    info = {}
    try:
        info = json.loads((out / "study.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        pass
    if not resume:
        raise StudyError(f"--out {out}: holds study {info.get('name', '?')!r}; --resume to continue it or --fresh "
                         "to start over")
    if info.get("fingerprint") not in (None, spec.fingerprint()):
        raise StudyError(f"--resume: {out} holds study {info.get('name')!r} of another study file (parameters, "
                         "conditions, objectives or sampler changed); --fresh to start over or another --out")
    return False


def _clear(out: Path) -> None:
    for name in OWNED:
        p = out / name
        if p.is_dir():
            shutil.rmtree(p)
        elif p.exists():
            p.unlink()


def _write_json(path: Path, obj) -> None:
    atomic_write_text(path, json.dumps(jsonable(obj), indent=2, allow_nan=False) + "\n")


def _tell(study, trial, ev: Evaluation, spec: StudySpec) -> None:
    trial.set_user_attr("cases", jsonable(ev.cases))
    trial.set_user_attr("wall_s", ev.wall_s)
    if ev.constraints is not None:
        trial.set_user_attr("constraints", jsonable(ev.constraints))
        trial.set_user_attr("violations", jsonable(ev.violations))
        for c, v in zip(spec.constraints, ev.violations or []):
            trial.set_constraint(c.label, float(v))
    if not ev.ok:
        trial.set_user_attr("error", ev.error)
        study.tell(trial, state=optuna.trial.TrialState.FAIL)
        return
    study.tell(trial, ev.objectives if len(ev.objectives) > 1 else ev.objectives[0])


INTERRUPTED = "interrupted (asked again on --resume)"


def _recover(study) -> list:
    """Mark trials left running by an interruption as failed; return their parameters (asked again first).

    Their numbers are kept in the study's user attribute ``interrupted``: they do not count as finished.
    """
    again, lost = [], list(study.user_attrs.get("interrupted", []))
    for t in study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.RUNNING,)):
        study.tell(t.number, state=optuna.trial.TrialState.FAIL)
        lost.append(t.number)
        if t.params:
            again.append(dict(t.params))
    if lost:
        study.set_user_attr("interrupted", lost)
    for p in again:
        study.enqueue_trial(p, skip_if_exists=False)
    return again


def finished(study) -> list:
    """The trials that count: complete or failed, not interrupted."""
    lost = set(study.user_attrs.get("interrupted", []))
    return [t for t in study.get_trials(deepcopy=False)
            if t.state in (optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.FAIL) and t.number not in lost]


def run_study(spec: StudySpec, out_dir, *, trials: int | None = None, workers: int = 1, scheduler: str | None = None,
              resume: bool = False, fresh: bool = False, progress: bool = True, log=None, report: bool = True,
              held_out: bool = True) -> StudyResult:
    """Run ``spec`` until the study holds ``trials`` finished trials (default: the file's ``trials``).

    Parameters
    ----------
    spec : StudySpec
    out_dir : path
    trials : int, optional
        Total number of finished (complete or failed) trials the study should hold.
    workers : int
        1: in this process; more: a LocalCluster of that many processes.
    scheduler : str, optional
        A running Dask scheduler (``workers`` then ignored).
    resume, fresh : bool
        Continue the study in ``out_dir`` / remove it first.
    held_out : bool
        Evaluate best and shipped on the held-out set and write ``report.md``'s comparison.

    Raises
    ------
    StudyError, ConfigError
        Before anything runs.
    """

    say = log or (lambda msg: print(msg, file=sys.stderr))
    out = Path(out_dir)
    total = spec.trials if trials is None else trials
    if isinstance(total, bool) or not isinstance(total, int) or total < 1:
        raise StudyError(f"--trials: expected an integer >= 1, got {total!r}")
    if scheduler is None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise StudyError(f"--workers: expected an integer >= 1, got {workers!r}")
    create = _check_out(out, spec, resume, fresh)
    runner = get_runner(spec.runner, spec.source)
    executor = Executor(runner, workers, scheduler)
    t0 = time.perf_counter()
    try:
        if fresh:
            _clear(out)
        out.mkdir(parents=True, exist_ok=True)
        study = open_study(spec, out, create)
        again = [] if create else _recover(study)
        info = {**spec.to_json(), "status": "running", "started": _now(), "scheduler": executor.address,
                "workers": executor.n_workers, "trials_requested": total}
        _write_json(out / "study.json", info)
        if again:
            say(f"study {spec.name}: {len(again)} trial(s) interrupted earlier are asked again first")
        if spec.screen is not None:
            for ho, name in ((False, "condition set"), (True, "held-out set")):
                for v in spec.screened({}, ho)[1]:
                    say(f"study {spec.name}: {name}: {v.label} dropped (wind {v.wind_m_s:.2f} m/s > Level 1 limit "
                        f"{v.limit_m_s:.2f} m/s, {v.condition})")
        shipped = _shipped(spec, executor, out, say)
        shipped_ref = {c.label: v for c, v in zip(spec.constraints, shipped.constraints or [])}
        n_cases = max(1, len(shipped.cases))
        batch = max(1, math.ceil(2 * executor.n_workers / n_cases)) if executor.client is not None else 1
        done = len(finished(study))
        ran = 0
        bar = None
        if done < total:
            say(f"study {spec.name}: {total - done} of {total} trials to run ({spec.sampler_name}, {n_cases} "
                f"cases each) on {executor.address} ({executor.n_workers} worker"
                f"{'s' if executor.n_workers != 1 else ''})" + (f"; {done} finished earlier" if done else ""))
            if progress:
                from tqdm import tqdm
                bar = tqdm(total=total, initial=done, desc=spec.name, unit="trial", file=sys.stderr,
                           dynamic_ncols=True)
        dists = {p.key: p.distribution() for p in spec.parameters}
        interrupted = None
        try:
            while done < total:
                k = min(batch, total - done)
                asked = [study.ask(dists) for _ in range(k)]
                evs = evaluate_many(spec, executor, [dict(t.params) for t in asked], shipped=shipped_ref)
                for t, ev in zip(asked, evs):
                    _tell(study, t, ev, spec)
                done += k
                ran += k
                if bar is not None:
                    bar.update(k)
                    _postfix(bar, study)
        except KeyboardInterrupt as exc:
            interrupted = exc
        finally:
            if bar is not None:
                bar.close()
        res = write_outputs(spec, study, out, executor, shipped, shipped_ref, info, ran, held_out and
                            interrupted is None, say, report)
        res.info.update(status="interrupted" if interrupted else "complete", finished=_now(),
                        wall_s=time.perf_counter() - t0)
        _write_json(out / "study.json", res.info)
        if interrupted is not None:
            raise interrupted
        return res
    finally:
        executor.close()


def _postfix(bar, study) -> None:
    ts = study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))
    fails = len(study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.FAIL,)))
    if ts and len(study.directions) == 1:
        feas = [t for t in ts if all(v <= 0 for v in t.user_attrs.get("violations", []))]
        if feas:
            sign = 1 if study.direction == optuna.study.StudyDirection.MINIMIZE else -1
            best = min(feas, key=lambda t: sign * t.value)
            bar.set_postfix(best=f"{best.value:.4g}", failed=fails, refresh=False)
            return
    bar.set_postfix(failed=fails, refresh=False)


def _shipped(spec: StudySpec, executor: Executor, out: Path, say) -> Evaluation:
    """The shipped defaults on the condition set (cached in ``shipped.json``)."""
    p = out / "shipped.json"
    try:
        d = json.loads(p.read_text(encoding="utf-8"))
        if d.get("fingerprint") == spec.fingerprint() and not d["evaluation"].get("error"):
            return Evaluation.from_dict(d["evaluation"])
    except (OSError, ValueError, KeyError):
        pass
    say(f"study {spec.name}: the shipped defaults on the condition set")
    ev = evaluate(spec, executor, {}, reference=True)
    if ev.error:
        say(f"study {spec.name}: the shipped defaults fail the condition set: {ev.error}")
    _write_json(p, {"fingerprint": spec.fingerprint(), "evaluation": ev.as_dict()})
    return ev


def cpu_count() -> int:
    return os.cpu_count() or 1
