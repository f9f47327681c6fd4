"""Executing parameter sets: the executor (in process or Dask) and the evaluation of one set on a condition set.

An :class:`Evaluation` is one parameter set run on every case of the
condition set (or of the held-out set): the per-case metrics, the aggregated
objectives and constraint values, and the violations (Optuna's convention:
> 0 is violated). A case that fails, a value the scenario loader rejects or a
metric that is not a number leaves ``error`` set: a failed trial.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

from hil.studies.campaign import execute_case
from hil.studies.campaign.execute import LOCAL_CLUSTER_CONFIG, jsonable, single_threaded_worker
from hil.studies.campaign.runners import callable_ref, resolve_ref
from hil.studies.tuning.spec import StudySpec, aggregate
from vessel_model.config import ConfigError

__all__ = ["Executor", "Evaluation", "evaluate", "evaluate_many", "StudyError", "one_line", "CONNECT_TIMEOUT_S"]

CONNECT_TIMEOUT_S = 10.0


class StudyError(ValueError):
    """A study that cannot start or cannot be continued (exit status 2)."""


def one_line(msg, limit: int = 300) -> str:
    s = " ".join(str(msg).split())
    return s if len(s) <= limit else s[: limit - 3] + "..."


# --------------------------------------------------------------------------- executor

class Executor:
    """Runs lists of campaign cases: in this process, on a LocalCluster, or on a running scheduler.

    One executor serves the whole study (the cluster is started once).
    """

    def __init__(self, runner, workers: int = 1, scheduler: str | None = None):
        self.runner = runner
        self.ref = callable_ref(runner.fn)
        self.client = self.cluster = None
        if scheduler is None and workers == 1:
            if runner.warm is not None:
                resolve_ref(runner.warm)()
            self.n_workers, self.address = 1, "in-process"
            return
        # deferred: Dask is only started for more than one worker or a scheduler
        import logging

        import dask
        from distributed import Client, LocalCluster

        if scheduler:
            try:
                self.client = Client(scheduler, timeout=f"{CONNECT_TIMEOUT_S}s")
                self.client.wait_for_workers(1, timeout=CONNECT_TIMEOUT_S)
            except (OSError, TimeoutError) as exc:
                if self.client is not None:
                    self.client.close()
                raise StudyError(f"--scheduler {scheduler}: no scheduler with a worker within "
                                 f"{CONNECT_TIMEOUT_S:g} s ({one_line(exc, 160)})") from None
            self.address = scheduler
        else:
            # the campaign's quiet LocalCluster settings, glibc's own malloc trimming (see
            # hil.studies.campaign.execute), no dashboard
            environ = {k: v for k, v in (dask.config.get("distributed.nanny.pre-spawn-environ") or {}).items()
                       if k != "MALLOC_TRIM_THRESHOLD_"}
            with dask.config.set({**LOCAL_CLUSTER_CONFIG, "distributed.nanny.pre-spawn-environ": environ}):
                self.cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                            dashboard_address=None, silence_logs=logging.ERROR)
            self.client = Client(self.cluster)
            self.address = "local"
        if runner.warm is not None:
            try:
                self.client.run(_warm, runner.warm)
            except Exception as exc:
                self.close()
                raise StudyError(f"{self.address}: a worker cannot warm the runner {runner.name!r} (install "
                                 f"semantic-lookout on every worker): {one_line(exc, 200)}") from None
        self.n_workers = len(self.client.scheduler_info().get("workers", {})) or workers

    def run(self, jobs, options: dict) -> list:
        """Results of :func:`execute_case` for ``jobs`` (pairs of label and Case), in order."""
        if self.client is None:
            return [execute_case(self.ref, c.case_id, c.scenario, False, options) for _, c in jobs]
        futs = [self.client.submit(execute_case, self.ref, c.case_id, c.scenario, False, options, pure=False)
                for _, c in jobs]
        out = []
        for (_, case), f in zip(jobs, futs):
            try:
                out.append(f.result())
            except Exception as exc:  # a lost worker: the case failed
                out.append({"case_id": case.case_id, "status": "failed", "summary": {},
                            "error": one_line(f"{type(exc).__name__}: {exc}")})
        return out

    def close(self):
        try:
            if self.client is not None:
                self.client.close()
        finally:
            if self.cluster is not None:
                self.cluster.close()


def _warm(ref):
    """On each worker: one core's share (the campaign's worker settings), then the runner's warm-up."""
    single_threaded_worker()
    resolve_ref(ref)()


# --------------------------------------------------------------------------- evaluation

@dataclass
class Evaluation:
    """One parameter set on one condition set: per-case metrics, objectives, constraints."""

    values: dict
    labels: list = field(default_factory=list)
    cases: list = field(default_factory=list)        # per case: {"label", "status", "error", "metrics"}
    objectives: list | None = None
    constraints: list | None = None                  # aggregated constraint metric values
    violations: list | None = None
    error: str = ""
    wall_s: float = 0.0

    @property
    def ok(self) -> bool:
        return not self.error

    @property
    def feasible(self) -> bool:
        return self.ok and all(v <= 0 for v in (self.violations or []))

    def as_dict(self) -> dict:
        return jsonable({"values": self.values, "cases": self.cases, "objectives": self.objectives,
                         "constraints": self.constraints, "violations": self.violations, "error": self.error,
                         "feasible": self.feasible, "wall_s": self.wall_s})

    @classmethod
    def from_dict(cls, d) -> "Evaluation":
        return cls(values=d["values"], labels=[c["label"] for c in d["cases"]], cases=d["cases"],
                   objectives=d["objectives"], constraints=d["constraints"], violations=d["violations"],
                   error=d.get("error", ""), wall_s=d.get("wall_s", 0.0))


def _jobs(spec: StudySpec, values: dict, held_out: bool):
    return spec.cases(values, held_out)


def _metrics_of(spec: StudySpec) -> list:
    return list(dict.fromkeys([o.metric for o in spec.objectives] + [c.metric for c in spec.constraints]))


def evaluate_many(spec: StudySpec, executor: Executor, value_sets: list, held_out: bool = False,
                  shipped: dict | None = None, reference: bool = False) -> list:
    """:class:`Evaluation` of each parameter set (all their cases submitted together).

    ``shipped``: constraint label -> the shipped settings' value (the reference of relative constraints);
    ``reference``: these are the shipped settings themselves (relative constraints measured on themselves).
    """
    t0 = time.perf_counter()
    plans, jobs = [], []
    for values in value_sets:
        try:
            js = _jobs(spec, values, held_out)
        except ConfigError as exc:  # a value the scenario rejects: a failed trial
            plans.append((values, None, str(exc)))
            continue
        plans.append((values, (len(jobs), len(js)), ""))
        jobs.extend(js)
    results = executor.run(jobs, dict(spec.options)) if jobs else []
    wall = time.perf_counter() - t0
    out = []
    for values, span, err in plans:
        ev = Evaluation(values=dict(values), wall_s=wall)
        if span is None:
            ev.error = one_line(err)
            out.append(ev)
            continue
        a, n = span
        ev.labels = [jobs[a + i][0] for i in range(n)]
        _fill(spec, ev, jobs[a:a + n], results[a:a + n], shipped, reference)
        out.append(ev)
    return out


def evaluate(spec: StudySpec, executor: Executor, values: dict, held_out: bool = False,
             shipped: dict | None = None, reference: bool = False) -> Evaluation:
    return evaluate_many(spec, executor, [values], held_out, shipped, reference)[0]


def _fill(spec, ev: Evaluation, jobs, results, shipped, reference=False):
    names = _metrics_of(spec)
    errors = []
    for (label, case), res in zip(jobs, results):
        s = res.get("summary") or {}
        ev.cases.append({"label": label, "case_id": case.case_id, "conditions": case.params,
                         "status": res.get("status"), "error": res.get("error", ""),
                         "metrics": {m: s.get(m) for m in names}})
        if res.get("status") != "ok":
            errors.append(f"{label}: {res.get('error') or 'failed'}")
    if errors:
        ev.error = one_line(f"{len(errors)} of {len(jobs)} cases failed; {errors[0]}")
        return
    for m in names:
        bad = [c["label"] for c in ev.cases if not _number(c["metrics"][m])]
        if bad:
            ev.error = one_line(f"metric {m!r} is not a number in case {bad[0]} (the runner gave "
                                 f"{ev.cases[[c['label'] for c in ev.cases].index(bad[0])]['metrics'][m]!r})")
            return

    def agg(metric, how):
        return aggregate([c["metrics"][metric] for c in ev.cases], how)

    ev.objectives = [agg(o.metric, o.aggregate) for o in spec.objectives]
    ev.constraints = [agg(c.metric, c.aggregate) for c in spec.constraints]
    ev.violations = []
    for c, v in zip(spec.constraints, ev.constraints):
        ref = None
        if c.relative:
            ref = v if reference else (shipped or {}).get(c.label)
            if ref is None:
                ev.error = f"relative constraint {c.label}: the shipped defaults have no value"
                return
        ev.violations.append(c.violation(v, ref))


def _number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
