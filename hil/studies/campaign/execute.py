"""Running a campaign: validation, the output folder, resume, Dask execution, failure isolation.

:func:`run_campaign` does, in order:

1. expands the spec into cases and validates every case with the runner's
   own scenario loader (a bad key or value raises ConfigError before any
   case runs and before ``out_dir`` is touched);
2. connects to the executor: ``workers == 1`` without a scheduler runs the
   cases in the calling process, one after the other (no Dask); otherwise
   a :class:`distributed.LocalCluster` with ``workers`` processes of one
   thread each, or the running Dask scheduler at ``scheduler``
   (unreachable within 10 s, no worker within 10 s, or workers that cannot
   import this package: :class:`CampaignError`);
3. prepares ``out_dir``: ``resume`` (default) keeps every case whose
   ``cases/<case_id>/summary.json`` is complete; ``fresh`` removes the
   outputs of an earlier campaign; ``campaign.json`` is written at once
   with ``status: incomplete``;
4. writes ``cases/<case_id>/scenario.yaml`` and submits the pending cases;
   each case runs :func:`execute_case` on a worker, which never raises: a
   runner exception becomes ``status: failed`` with its one-line error.
   The client writes the case's files and ``summary.json`` (last, atomic)
   as results arrive, in any order;
5. writes ``cases.csv`` (rows in case order), ``campaign.json`` (``status:
   complete`` once every case is ok or failed) and the report.

An interruption (SIGINT, a lost scheduler) or a lost worker leaves every
finished case in place, the cases not finished as ``incomplete`` in
``cases.csv`` and ``campaign.json`` with ``status: incomplete``; running the
same command again runs only those.
"""
from __future__ import annotations

import csv
import io
import json
import math
import os
import platform
import shutil
import sys
import tempfile
import time
import uuid
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from hil.studies.campaign.report import write_report
from hil.studies.campaign.runners import callable_ref, get_runner, resolve_ref
from hil.studies.campaign.spec import CampaignSpec, Case
from vessel_model import interrupt
from vessel_model.config import ConfigError
from vessel_model.files import INCOMPLETE_MARKER, atomic_write_text

__all__ = ["run_campaign", "prepare_cases", "execute_case", "CampaignResult", "CampaignError", "STATUSES",
           "VOLATILE_KEYS", "read_case", "jsonable", "single_threaded_worker"]

STATUSES = ("ok", "failed", "incomplete")
#: Summary keys that depend on the machine and the moment, not on the case (left out of the metrics).
VOLATILE_KEYS = frozenset({"wall_time_s", "real_time_factor", "demo_wall_time_s", "source", "outputs", "scene",
                           "complete", "run_complete", "steps", "dt_s"})
CONNECT_TIMEOUT_S = 10.0


class CampaignError(ValueError):
    """A campaign that cannot start (bad output folder, unreachable scheduler, ...): exit status 2."""


@dataclass
class CampaignResult:
    """What :func:`run_campaign` returns.

    Attributes
    ----------
    rows : list of dict
        One per case, in case order: ``case_id``, the varied keys, ``status``, ``error``, ``wall_s``,
        ``worker`` and the metrics (the columns of ``cases.csv``).
    columns : list of str
    counts : dict
        Cases by status.
    status : str
        ``complete`` (every case ok or failed) or ``incomplete``.
    out_dir : Path
    ran : int
        Cases run by this call (the rest were resumed).
    info : dict
        The content of ``campaign.json``.
    """

    rows: list
    columns: list
    counts: dict
    status: str
    out_dir: Path
    ran: int
    info: dict = field(default_factory=dict)

    def column(self, name: str) -> list:
        return [r.get(name) for r in self.rows]


# --------------------------------------------------------------------------- helpers

def jsonable(o):
    """A JSON-safe copy: numpy types to Python, non-finite floats to None, enums to their value."""
    if isinstance(o, dict):
        return {str(k): jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [jsonable(v) for v in o]
    if isinstance(o, np.ndarray):
        return jsonable(o.tolist())
    if isinstance(o, np.generic):
        o = o.item()
    if isinstance(o, float):
        return o if math.isfinite(o) else None
    if isinstance(o, (str, int, bool)) or o is None:
        return o
    if hasattr(o, "value"):
        return jsonable(o.value)
    return str(o)


def _one_line(msg: str, limit: int = 300) -> str:
    s = " ".join(str(msg).split())
    return s if len(s) <= limit else s[: limit - 3] + "..."


def _worker_name() -> str:
    try:
        from distributed import get_worker
        w = get_worker()
    except (ImportError, ValueError):
        return "in-process"
    return str(w.name if w.name is not None else w.address)


def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


def _scalar(v) -> bool:
    return isinstance(v, (bool, int, float)) and not (isinstance(v, float) and not math.isfinite(v))


def execute_case(runner, case_id: str, scenario: dict, keep_logs: bool = False, options: dict | None = None) -> dict:
    """Run one case (on a worker or in process); never raises.

    Parameters
    ----------
    runner : callable or str
        The runner function or its ``module:function``.
    case_id : str
    scenario : dict
        Resolved scenario.
    keep_logs : bool
        Give the runner a scratch directory and return the files it wrote.
    options : dict
        Runner options.

    Returns
    -------
    dict
        ``case_id``, ``status`` (ok | failed), ``error``, ``summary`` (the runner's dict, JSON-safe),
        ``wall_s``, ``cpu_s`` (CPU time of the worker process during the case), ``worker``, ``files``
        (name -> bytes, with ``keep_logs``).
    """
    t0 = time.perf_counter()
    c0 = time.process_time()
    worker = _worker_name()
    tmp = tempfile.mkdtemp(prefix=f"case-{case_id}-") if keep_logs else None
    status, error, summary, files = "ok", "", {}, {}
    try:
        fn = resolve_ref(runner)
        out = fn(scenario, Path(tmp) if tmp else None, bool(keep_logs), **(options or {}))
        if not isinstance(out, dict):
            raise TypeError(f"runner returned {type(out).__name__}, expected a dict of metrics")
        summary = jsonable(out)
        if out.get("complete") is False:
            status = "failed"
            error = _one_line(out.get("error") or out.get("incomplete_reason") or "run not complete")
    except Exception as exc:  # isolation: a case that raises is failed, the campaign goes on
        status, error = "failed", _one_line(f"{type(exc).__name__}: {exc}")
    finally:
        if tmp is not None:
            for p in sorted(Path(tmp).rglob("*")):
                if p.is_file() and p.name != "summary.json":
                    files[str(p.relative_to(tmp))] = p.read_bytes()
            shutil.rmtree(tmp, ignore_errors=True)
    return {"case_id": case_id, "status": status, "error": error, "summary": summary,
            "wall_s": time.perf_counter() - t0, "cpu_s": time.process_time() - c0, "worker": worker, "files": files}


# --------------------------------------------------------------------------- validation

def _format_params(params: dict) -> str:
    return ", ".join(f"{k}={v!r}" for k, v in params.items())


def prepare_cases(spec: CampaignSpec) -> tuple:
    """``(runner, cases)``: expand the spec and validate every case (ConfigError names the case and key)."""
    runner = get_runner(spec.runner, spec.source)
    runner.check_options(spec.options, spec.source)
    cases = spec.cases()
    src = spec.source
    # unknown dotted paths: keys the base lacks are added; the runner's loader must know them
    written, resolved, added = spec.resolve(cases[0].params)
    try:
        runner.validate(resolved, "scenario.yaml", spec.options)
    except ConfigError as exc:
        if exc.key and exc.key.startswith("options"):
            raise ConfigError(src, exc.key, exc.detail) from None
        bad = [k for k in added if exc.key and (k == exc.key or k.startswith(exc.key + ".")
                                                 or exc.key.startswith(k + "."))]
        if bad and "unknown key" in exc.detail:
            where = "vary" if bad[0] in spec.keys else "set"
            raise ConfigError(src, f"{where}.{bad[0]}", f"unknown key {exc.key!r} in a {runner.name} scenario; "
                                                        f"{exc.detail.replace('unknown key; ', '')}") from None
    for case in cases:
        try:
            runner.validate(case.scenario, "scenario.yaml", spec.options)
        except ConfigError as exc:
            key = exc.key or "?"
            raise ConfigError(src, "vary", f"case {case.index} ({_format_params(case.params)}): the {runner.name} "
                                           f"scenario rejects key {key!r}: {exc.detail}") from None
    return runner, cases


# --------------------------------------------------------------------------- the output folder

def _case_dir(out: Path, cid: str) -> Path:
    return out / "cases" / cid


def read_case(out: Path, cid: str):
    """The finished record of case ``cid`` in ``out`` (its ``summary.json``), or None."""
    p = _case_dir(out, cid) / "summary.json"
    try:
        rec = json.loads(p.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(rec, dict) or rec.get("case_id") != cid or rec.get("status") not in ("ok", "failed"):
        return None
    return rec


_OWNED = ("cases", "cases.csv", "campaign.json", "report.md", "plots")


def _check_out(out: Path, spec: CampaignSpec, fresh: bool) -> None:
    """Refuse an output folder that is not ours (nothing is changed)."""
    if out.exists() and not out.is_dir():
        raise CampaignError(f"--out {out}: exists and is not a directory")
    if not out.exists():
        return
    info = out / "campaign.json"
    entries = [p for p in out.iterdir() if p.name != INCOMPLETE_MARKER]
    if not info.is_file():
        if entries:
            raise CampaignError(f"--out {out}: not empty and holds no campaign.json (not a campaign folder); "
                                "choose an empty or new folder")
        return
    try:
        prev = json.loads(info.read_text(encoding="utf-8"))
    except ValueError:
        prev = {}
    if not fresh and prev.get("name") not in (None, spec.name):
        raise CampaignError(f"--out {out}: holds campaign {prev.get('name')!r}, not {spec.name!r}; "
                            "use --fresh to replace it or another --out")


def _clear_out(out: Path) -> None:
    """Remove the outputs of an earlier campaign (``--fresh``)."""
    if out.is_dir():
        for name in _OWNED:
            p = out / name
            if p.is_dir():
                shutil.rmtree(p)
            elif p.exists():
                p.unlink()


def _versions() -> dict:
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": platform.python_version()}
    for name in ("semantic-lookout", "numpy", "scipy", "casadi", "dask", "distributed"):
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = None
    return out


def _write_json(path: Path, obj) -> None:
    atomic_write_text(path, json.dumps(jsonable(obj), indent=2, allow_nan=False) + "\n")


def _write_scenario(path: Path, scenario: dict) -> None:
    import yaml
    atomic_write_text(path, yaml.safe_dump(jsonable(scenario), sort_keys=False, default_flow_style=None))


# --------------------------------------------------------------------------- rows and cases.csv

def _metric_names(spec: CampaignSpec, records: list) -> list:
    if spec.metrics:
        return list(spec.metrics)
    names = []
    seen = set()
    for rec in records:
        for k, v in (rec.get("summary") or {}).items():
            if k not in seen and k not in VOLATILE_KEYS and _scalar(v):
                seen.add(k)
                names.append(k)
    return names


def _row(case: Case, rec: dict | None, metrics: list) -> dict:
    row = {"case_id": case.case_id, **case.params}
    if rec is None:
        row.update(status="incomplete", error="", wall_s=None, worker=None)
        row.update({m: None for m in metrics})
        return row
    s = rec.get("summary") or {}
    row.update(status=rec["status"], error=rec.get("error", ""), wall_s=rec.get("wall_s"), worker=rec.get("worker"))
    row.update({m: s.get(m) for m in metrics})
    return row


def _csv_value(v) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ""
    if isinstance(v, (list, dict)):
        return json.dumps(v)
    return str(v)


def write_cases_csv(path: Path, columns: list, rows: list) -> None:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow([_csv_value(r.get(c)) for c in columns])
    atomic_write_text(path, buf.getvalue())


# --------------------------------------------------------------------------- executors

class _InProcess:
    """Runs the cases one after the other in this process (``--workers 1``)."""

    address = "in-process"
    dashboard = None
    n_workers = 1

    def __init__(self, warm=None):
        if warm is not None:
            resolve_ref(warm)()

    def run(self, runner_ref, cases, keep_logs, options):
        # SIGINT stops after the running case: a KeyboardInterrupt raised inside a case can be lost (a C
        # extension that clears a pending error while it tries overloads, as SWIG wrappers do), so the
        # first SIGINT is recorded and checked between cases; a second one raises at once.

        with interrupt.deferred("interrupt: stopping after the running case (Ctrl-C again to stop now)"):
            for case in cases:
                if interrupt.deferred_pending():
                    raise KeyboardInterrupt
                yield case, execute_case(runner_ref, case.case_id, case.scenario, keep_logs, options)
            if interrupt.deferred_pending():
                raise KeyboardInterrupt

    def close(self):
        pass


def single_threaded_worker() -> None:
    """Make this process a one-core campaign worker: OpenCV's own thread pool off (``cv2.setNumThreads(1)``).

    Dask's nanny sets ``OMP_NUM_THREADS=1`` (and MKL's, OpenBLAS's) in its worker processes for the same
    reason: a worker is one core's share of the machine, and a second thread of OpenCV's (the renderer's,
    segmenter's and clearance map's parallel loops at an alert) only competes with the other workers. On
    the demo case it saves 2.5 % of the CPU (paired runs, 24 cases), with bit-identical outputs.
    """
    try:
        import cv2
    except ImportError:       # pragma: no cover - a dependency; a runner that needs it says so itself
        return
    cv2.setNumThreads(1)


def _probe_worker(warm=None):
    """Run on each worker before the cases: can it import this package and its runners? Then warm up."""
    import importlib
    importlib.import_module("hil.studies.campaign.runners")
    single_threaded_worker()
    if warm is not None:
        resolve_ref(warm)()
    return {"python": platform.python_version(), "pid": os.getpid()}


#: Dask settings of the campaign's LocalCluster. A campaign case is one long CPU-bound task, so the
#: processes' periodic housekeeping is slowed down: each wake-up of a worker's event loop takes the GIL from
#: the case and every process's CPU from the cores the cases run on. An idle 2-worker LocalCluster takes
#: 9.9 % of a core with Dask's defaults and 1.7 % with these (20 s idle, all processes of the cluster;
#: the event-loop health tick alone: 9.9 -> 4.1 %). The statistical profiler (a thread sampling every
#: 10 ms) only feeds the dashboard. The memory monitor at 1 s still pauses or restarts a worker that runs
#: out of memory, one second later at most. A scheduler started elsewhere keeps its own settings (set
#: the same keys in its ``distributed.yaml``, see docs/campaign.md).
LOCAL_CLUSTER_CONFIG = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",               # default 20 ms
    "distributed.worker.memory.monitor-interval": "1s",    # default 100 ms
    "distributed.admin.system-monitor.interval": "5s",     # default 500 ms (the dashboard's CPU/memory plots)
}


class _Dask:
    """A Dask client on a LocalCluster or on a running scheduler."""

    def __init__(self, workers: int | None, scheduler: str | None, warm=None, dashboard: bool = False):
        import logging

        from distributed import Client, LocalCluster

        self.cluster = None
        if scheduler:
            try:
                self.client = Client(scheduler, timeout=f"{CONNECT_TIMEOUT_S}s")
            except (OSError, TimeoutError) as exc:
                raise CampaignError(f"--scheduler {scheduler}: cannot connect within {CONNECT_TIMEOUT_S:g} s "
                                    f"({_one_line(exc, 160)})") from None
            try:
                self.client.wait_for_workers(1, timeout=CONNECT_TIMEOUT_S)
            except (TimeoutError, OSError):
                self.client.close()
                raise CampaignError(f"--scheduler {scheduler}: no worker joined within {CONNECT_TIMEOUT_S:g} s; "
                                    f"start workers with 'dask worker {scheduler}'") from None
            self.address = scheduler
        else:
            # the dashboard only when asked (with bokeh, its server costs these cases about 15 % of the
            # throughput on 2 cores), on a free port (other clusters on a shared machine hold 8787);
            # the worker processes keep glibc's own malloc trimming (the nanny's MALLOC_TRIM_THRESHOLD_=65536
            # costs these cases about 20 % CPU); and the quiet event loops of LOCAL_CLUSTER_CONFIG
            import dask
            environ = {k: v for k, v in (dask.config.get("distributed.nanny.pre-spawn-environ") or {}).items()
                       if k != "MALLOC_TRIM_THRESHOLD_"}
            with dask.config.set({**LOCAL_CLUSTER_CONFIG, "distributed.nanny.pre-spawn-environ": environ}):
                self.cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                            dashboard_address="127.0.0.1:0" if dashboard else None,
                                            silence_logs=logging.ERROR)
            self.client = Client(self.cluster)
            self.address = "local"
        self.dashboard = None
        try:
            import bokeh  # noqa: F401  (without it the scheduler serves no dashboard pages)
            if (scheduler or dashboard) and "dashboard" in self.client.scheduler_info().get("services", {}):
                self.dashboard = self.client.dashboard_link
        except Exception:
            self.dashboard = None
        try:
            probes = self.client.run(_probe_worker, warm)
        except Exception as exc:
            self.close()
            raise CampaignError(f"{self.address}: a worker cannot import hil.studies.campaign (install semantic-lookout "
                                f"on every worker): {_one_line(exc, 200)}") from None
        self.n_workers = len(probes)
        self.workers = sorted(probes)

    def run(self, runner_ref, cases, keep_logs, options):
        from distributed import as_completed

        tag = uuid.uuid4().hex[:6]
        futs = {}
        for case in cases:
            f = self.client.submit(execute_case, runner_ref, case.case_id, case.scenario, keep_logs, options,
                                   key=f"case-{case.case_id}-{tag}", pure=False)
            futs[f.key] = (f, case)
        try:
            for f in as_completed([f for f, _ in futs.values()]):
                case = futs[f.key][1]
                try:
                    res = f.result()
                except Exception as exc:  # lost worker (KilledWorker), cancelled: the case is not finished
                    res = {"case_id": case.case_id, "status": "incomplete",
                           "error": _one_line(f"{type(exc).__name__}: {exc}")}
                yield case, res
        finally:
            for f, _ in futs.values():
                if not f.done():
                    f.cancel()

    def close(self):
        try:
            self.client.close()
        finally:
            if self.cluster is not None:
                self.cluster.close()


# --------------------------------------------------------------------------- the campaign

def run_campaign(spec: CampaignSpec, out_dir, *, workers: int | None = None, scheduler: str | None = None,
                 fresh: bool = False, keep_logs: bool = False, progress: bool = True, report: bool = True,
                 log=None, on_start=None, in_process: bool | None = None, dashboard: bool = False) -> CampaignResult:
    """Run every case of ``spec`` that ``out_dir`` does not hold yet; write the campaign outputs.

    Parameters
    ----------
    spec : CampaignSpec
    out_dir : path
    workers : int, optional
        Worker processes of the LocalCluster (default: the CPU count); 1 without ``scheduler`` runs the
        cases in this process without Dask.
    scheduler : str, optional
        Address of a running Dask scheduler (``tcp://HOST:PORT``); ``workers`` is then ignored.
    fresh : bool
        Remove an earlier campaign's outputs and run every case (default: resume).
    keep_logs : bool
        Keep each case's ``log.csv`` (and other files of the runner).
    progress : bool
        tqdm bar (cases done / failed / ETA) on stderr.
    report : bool
        Write ``report.md`` and the plots.
    log : callable, optional
        Where one-line notes go (default: stderr).
    on_start : callable, optional
        Called with ``out_dir`` once everything is checked, just before the first file is written.
    in_process : bool, optional
        Force (True) or forbid (False) running in this process without Dask; default: in process exactly
        when ``workers == 1`` and no ``scheduler`` (False with ``workers=1``: a one-worker LocalCluster).
    dashboard : bool
        Serve Dask's dashboard from the LocalCluster's scheduler (needs bokeh, the ``[dashboard]`` extra;
        its address is printed and kept in ``campaign.json``). Off by default: on 2 cores it costs the cases
        about 15 % of the throughput. A running ``scheduler`` serves its own (printed when it does).

    Returns
    -------
    CampaignResult

    Raises
    ------
    ConfigError, CampaignError
        Bad input, before any case runs.
    KeyboardInterrupt
        After writing the finished cases and ``campaign.json`` marked incomplete.
    """
    say = log or (lambda msg: print(msg, file=sys.stderr))
    out = Path(out_dir)
    t0 = time.perf_counter()
    runner, cases = prepare_cases(spec)
    t_valid = time.perf_counter()
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise CampaignError(f"--workers: expected an integer >= 1, got {workers!r}")
    _check_out(out, spec, fresh)
    done = {} if fresh else {c.case_id: rec for c in cases if (rec := read_case(out, c.case_id)) is not None}
    pending = [c for c in cases if c.case_id not in done]
    n_workers = workers or os.cpu_count() or 1
    executor = None
    if pending:
        if in_process is None:
            in_process = scheduler is None and n_workers == 1
        if in_process and scheduler is not None:
            raise CampaignError("in_process: not with a scheduler")
        executor = _InProcess(runner.warm) if in_process else _Dask(n_workers, scheduler, runner.warm, dashboard)
    t_conn = time.perf_counter()
    try:
        if fresh:
            _clear_out(out)
        if on_start is not None:
            on_start(out)
    except BaseException:
        if executor is not None:
            executor.close()
        raise
    address = executor.address if executor is not None else ("local" if scheduler is None else scheduler)
    info = {**spec.to_json(), "status": "incomplete", "running": True, "started": _now(), "finished": None,
            "scheduler": address, "workers": executor.n_workers if executor else 0,
            "dashboard": getattr(executor, "dashboard", None), "keep_logs": bool(keep_logs),
            "cases_total": len(cases), "resumed": len(done), "ran": 0, "counts": {},
            "versions": _versions(), "host": platform.node(),
            "timing_s": {"validate": t_valid - t0, "connect": t_conn - t_valid}}
    lost, interrupted, bar, ran = {}, None, None, 0
    n_failed = sum(1 for r in done.values() if r["status"] == "failed")
    try:
        (out / "cases").mkdir(parents=True, exist_ok=True)
        _write_json(out / "campaign.json", info)
        if executor is not None and executor.dashboard:
            say(f"campaign {spec.name}: Dask dashboard at {executor.dashboard}")
        if pending:
            say(f"campaign {spec.name}: {len(pending)} of {len(cases)} cases to run on "
                f"{executor.address} ({executor.n_workers} worker{'s' if executor.n_workers != 1 else ''})"
                + (f"; {len(done)} finished earlier" if done else ""))
            for c in pending:
                d = _case_dir(out, c.case_id)
                d.mkdir(parents=True, exist_ok=True)
                _write_scenario(d / "scenario.yaml", c.scenario)
            if progress:
                from tqdm import tqdm
                bar = tqdm(total=len(cases), initial=len(done), desc=spec.name, unit="case", file=sys.stderr,
                           dynamic_ncols=True, smoothing=0.1)
            for case, res in executor.run(callable_ref(runner.fn), pending, keep_logs, dict(spec.options)):
                if res["status"] == "incomplete":
                    lost[case.case_id] = res["error"]
                else:
                    done[case.case_id] = _store(out, spec, case, res)
                    ran += 1
                    n_failed += res["status"] == "failed"
                if bar is not None:
                    bar.update(1)
                    bar.set_postfix(failed=n_failed, lost=len(lost), refresh=False)
    except BaseException as exc:  # SIGINT, a lost scheduler: keep what is finished, mark the rest
        interrupted = exc
    finally:
        t_run = time.perf_counter()
        if bar is not None:
            bar.close()
        if executor is not None:
            try:
                executor.close()
            except Exception:
                pass
        info["timing_s"].update(run=t_run - t_conn, close=time.perf_counter() - t_run)
    result = _finish(spec, cases, done, lost, out, info, ran, interrupted, report, say)
    if interrupted is not None:
        raise interrupted
    return result


def _store(out: Path, spec: CampaignSpec, case: Case, res: dict) -> dict:
    """Write a finished case: its files, then ``summary.json`` (atomic, last: the mark of a finished case)."""
    d = _case_dir(out, case.case_id)
    for name, blob in (res.get("files") or {}).items():
        p = d / name
        p.parent.mkdir(parents=True, exist_ok=True)
        tmpf = p.with_name(p.name + ".tmp")
        tmpf.write_bytes(blob)
        os.replace(tmpf, p)
    rec = _record(spec, case, res)
    _write_json(d / "summary.json", rec)
    return rec


def _record(spec: CampaignSpec, case: Case, res: dict) -> dict:
    return {"case_id": case.case_id, "campaign": spec.name, "runner": spec.runner, "index": case.index,
            "status": res["status"], "error": res.get("error", ""), "params": case.params,
            "wall_s": res.get("wall_s"), "cpu_s": res.get("cpu_s"), "worker": res.get("worker"), "finished": _now(),
            "files": sorted(res.get("files") or {}), "summary": res.get("summary") or {}}


def _finish(spec, cases, done, lost, out, info, ran, interrupted, report, say) -> CampaignResult:
    recs = [done.get(c.case_id) for c in cases]
    metrics = _metric_names(spec, [r for r in recs if r is not None])
    rows = [_row(c, r, metrics) for c, r in zip(cases, recs)]
    for row in rows:
        if row["status"] == "incomplete" and row["case_id"] in lost:
            row["error"] = lost[row["case_id"]]
    columns = ["case_id", *spec.keys, "status", "error", "wall_s", "worker", *metrics]
    write_cases_csv(out / "cases.csv", columns, rows)
    counts = {s: sum(1 for r in rows if r["status"] == s) for s in STATUSES}
    missing = [m for m in metrics if spec.metrics and not any(
        m in ((r or {}).get("summary") or {}) for r in recs if r is not None and r["status"] == "ok")]
    status = "complete" if counts["incomplete"] == 0 else "incomplete"
    info.update(status=status, running=False, finished=_now(), ran=ran, counts=counts, metrics=metrics,
                missing_metrics=missing)
    if interrupted is not None:
        info["interrupted"] = _one_line(f"{type(interrupted).__name__}: {interrupted}") or "interrupted"
    if missing and counts["ok"]:
        say(f"campaign {spec.name}: warning: metrics {missing} are not in any ok case's summary "
            "(check the names against a case's summary.json)")
    t_rep = time.perf_counter()
    if report and counts["ok"] + counts["failed"] > 0:
        try:
            info["report"] = write_report(out, spec, rows, metrics, info)
        except Exception as exc:  # the report never hides the results
            info["report_error"] = _one_line(f"{type(exc).__name__}: {exc}")
            say(f"campaign {spec.name}: report not written: {info['report_error']}")
    info.setdefault("timing_s", {})["report"] = time.perf_counter() - t_rep
    _write_json(out / "campaign.json", info)
    return CampaignResult(rows=rows, columns=columns, counts=counts, status=status, out_dir=out, ran=ran, info=info)
