"""Running a campaign: validation, the output folder, resume, execution, failure isolation.

:func:`run_campaign` does, in order:

1. checks the limits (workers, case time limit, scheduler address), expands
   the spec into cases and validates every case with the runner's own
   scenario loader (a bad key or value raises ConfigError before any case
   runs and before ``out_dir`` is touched);
2. resumes: keeps every case whose ``cases/<case_id>/summary.json`` is
   finished and up to date (the referenced files and the code as when it
   ran, :mod:`.provenance`), not an ``environment`` failure, and not
   ``failed``/``timeout`` with ``retry_failed``;
3. connects to the executor (:mod:`.executors`): in this process
   (``workers == 1``), a :class:`distributed.LocalCluster`, or a running
   scheduler; every worker must import the runner and read the referenced
   files (:class:`CampaignError` otherwise);
4. writes ``campaign.json`` (``running: true``) and ``cases.csv`` at once,
   then ``cases/<case_id>/scenario.yaml`` and submits the pending cases; the
   results are written as they arrive, in any order (``summary.json`` last
   and atomic), and ``cases.csv`` / ``campaign.json`` are rewritten every
   :data:`FLUSH_INTERVAL_S` seconds;
5. writes ``cases.csv``, ``campaign.json`` (``running: false``, ``status:
   complete`` once no case is incomplete or an environment failure, the
   executions and recomputations counted) and the report.

An interruption (SIGINT, a lost scheduler) or a lost worker leaves every
finished case in place, the cases not finished as ``incomplete`` in
``cases.csv`` and ``campaign.json`` with ``status: incomplete`` (written
first, with further SIGINTs ignored); running the same command again runs
only those.
"""
from __future__ import annotations

import csv
import io
import json
import math
import os
import platform
import shutil
import signal
import sys
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

from hil.studies.campaign.executors import (
           CONNECT_TIMEOUT_S,
           LOCAL_CLUSTER_CONFIG,
           CampaignError,
           DaskExecutor,
           InProcessExecutor,
           execute_case,
           jsonable,
           one_line,
           check_scheduler_address,
           single_threaded_worker,
)
from hil.studies.campaign.provenance import code_fingerprint, input_digests, referenced_files, stale_reasons
from hil.studies.campaign.report import write_report
from hil.studies.campaign.runners import callable_ref, get_runner
from hil.studies.campaign.spec import CampaignSpec, Case
from hil.studies.campaign_limits import FAILED_SHARE_LIMIT, MAX_WORKERS, max_workers
from vessel_model.config import ConfigError
from vessel_model.files import INCOMPLETE_MARKER, atomic_write_text

__all__ = ["run_campaign", "prepare_cases", "execute_case", "CampaignResult", "CampaignError", "STATUSES",
           "VOLATILE_KEYS", "read_case", "jsonable", "single_threaded_worker", "max_workers", "FAILED_SHARE_LIMIT",
           "LOCAL_CLUSTER_CONFIG", "CONNECT_TIMEOUT_S", "FINISHED", "FLUSH_INTERVAL_S", "write_cases_csv"]

#: Case statuses: ``ok``; ``failed`` (the runner raised or reported an incomplete run); ``timeout`` (over the
#: case time limit); ``environment`` (the worker's fault: runner not importable there, a referenced file
#: missing there; always run again); ``incomplete`` (not finished).
STATUSES = ("ok", "failed", "timeout", "environment", "incomplete")
#: Statuses of a finished case record (``summary.json``).
FINISHED = ("ok", "failed", "timeout", "environment")
#: Summary keys that depend on the machine and the moment, not on the case (left out of the metrics).
VOLATILE_KEYS = frozenset({"wall_time_s", "real_time_factor", "demo_wall_time_s", "source", "outputs", "scene",
                           "complete", "run_complete", "steps", "dt_s"})
#: ``cases.csv`` and ``campaign.json`` are rewritten at most this often while cases finish.
FLUSH_INTERVAL_S = 2.0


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
        Cases by status (every one of :data:`STATUSES`).
    status : str
        ``complete`` (every case ok, failed or timeout) or ``incomplete``.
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

    @property
    def failed_share(self) -> float:
        """Share of all cases that failed or timed out (0 when there are none)."""
        n = len(self.rows)
        return (self.counts.get("failed", 0) + self.counts.get("timeout", 0)) / n if n else 0.0

    def too_many_failed(self, limit: float = FAILED_SHARE_LIMIT) -> bool:
        """Every case failed or timed out, or more than ``limit`` of them did."""
        return bool(self.rows) and (self.failed_share >= 1.0 or self.failed_share > limit)


def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


def _scalar(v) -> bool:
    return isinstance(v, (bool, int, float)) and not (isinstance(v, float) and not math.isfinite(v))


_one_line = one_line


# --------------------------------------------------------------------------- validation

def _format_params(params: dict) -> str:
    return ", ".join(f"{k}={v!r}" for k, v in params.items())


def _validate(runner, scenario: dict, spec: CampaignSpec, what: str) -> None:
    """The runner's validator on one scenario: ConfigError as it is, any other exception named (exit 2)."""
    try:
        runner.validate(scenario, "scenario.yaml", spec.options)
    except ConfigError:
        raise
    except Exception as exc:  # a validator that raises: the campaign's input is unusable, one line
        raise ConfigError(spec.source, "runner", f"the validator of runner {runner.name!r} raised on {what}: "
                                                 f"{type(exc).__name__}: {_one_line(exc, 200)} (a validator "
                                                 "raises ConfigError for a scenario it rejects)") from None


def prepare_cases(spec: CampaignSpec) -> tuple:
    """``(runner, cases)``: expand the spec and validate every case (ConfigError names the case and key)."""
    runner = get_runner(spec.runner, spec.source)
    runner.check_options(spec.options, spec.source)
    cases = spec.cases()
    src = spec.source
    # unknown dotted paths: keys the base lacks are added; the runner's loader must know them
    written, resolved, added = spec.resolve(cases[0].params)
    try:
        _validate(runner, resolved, spec, "the first case")
    except ConfigError as exc:
        if exc.source == spec.source and exc.key == "runner":
            raise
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
            _validate(runner, case.scenario, spec, f"case {case.index}")
        except ConfigError as exc:
            if exc.source == spec.source and exc.key == "runner":
                raise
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
    if not isinstance(rec, dict) or rec.get("case_id") != cid or rec.get("status") not in FINISHED:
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
    """``columns`` and one line per row (a dict) to ``path``, atomically: None and non-finite numbers empty,
    booleans true/false, floats by repr, lists and mappings as JSON (cases.csv, the tuning study's
    trials.csv)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow([_csv_value(r.get(c)) for c in columns])
    atomic_write_text(path, buf.getvalue())


# --------------------------------------------------------------------------- the campaign

@contextmanager
def _sigint_ignored(active: bool = True):
    """Ctrl-C ignored while the campaign's files are made consistent (a second Ctrl-C must not cut them)."""
    if not active or threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def _quiet_dask() -> None:
    """After an interrupt: Dask's own log lines about the cancelled tasks and closing comms are noise."""
    import logging
    for name in ("distributed", "tornado", "asyncio"):
        logging.getLogger(name).setLevel(logging.CRITICAL)


def _check_workers(workers) -> None:
    if workers is None:
        return
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise CampaignError(f"--workers: expected an integer >= 1, got {workers!r}")
    if workers > max_workers():
        raise CampaignError(f"--workers {workers}: at most {max_workers()} worker processes (4 per CPU, at most "
                            f"{MAX_WORKERS}) on this machine; for more, start a cluster and use --scheduler")


def _check_timeout(case_timeout) -> None:
    if case_timeout is None:
        return
    if (isinstance(case_timeout, bool) or not isinstance(case_timeout, (int, float))
            or not math.isfinite(case_timeout) or case_timeout < 0 or 0 < case_timeout < 0.1):
        raise CampaignError(f"--case-timeout: expected seconds >= 0.1 (0: no limit), got {case_timeout!r}")


def _resume(spec, cases, out, fresh, retry_failed, digests, code, say) -> dict:
    """The finished cases kept from ``out``: not stale, not an environment failure (nor failed/timeout with
    ``retry_failed``)."""
    if fresh:
        return {}
    done, stale, env, retried, n_stale = {}, {}, 0, 0, 0
    for c in cases:
        rec = read_case(out, c.case_id)
        if rec is None:
            continue
        if rec["status"] == "environment":
            env += 1
            continue
        if retry_failed and rec["status"] in ("failed", "timeout"):
            retried += 1
            continue
        why = stale_reasons(rec, digests[c.case_id], code)
        if why:
            n_stale += 1
            for w in why:
                stale[w] = stale.get(w, 0) + 1
            continue
        done[c.case_id] = rec
    if stale:
        say(f"campaign {spec.name}: {n_stale} finished case{'s' if n_stale != 1 else ''} stale, run again: "
            + "; ".join(f"{w} ({k} case{'s' if k != 1 else ''})" for w, k in sorted(stale.items())))
    if env:
        say(f"campaign {spec.name}: {env} case{'s' if env != 1 else ''} with an environment failure run again")
    if retried:
        say(f"campaign {spec.name}: --retry-failed: {retried} failed or timed-out case{'s' if retried != 1 else ''} "
            "run again")
    return done


def run_campaign(spec: CampaignSpec, out_dir, *, workers: int | None = None, scheduler: str | None = None,
                 fresh: bool = False, keep_logs: bool = False, progress: bool = True, report: bool = True,
                 log=None, on_start=None, in_process: bool | None = None, dashboard: bool = False,
                 retry_failed: bool = False, case_timeout: float | None = None) -> CampaignResult:
    """Run every case of ``spec`` that ``out_dir`` does not hold yet; write the campaign outputs.

    Parameters
    ----------
    spec : CampaignSpec
    out_dir : path
    workers : int, optional
        Worker processes of the LocalCluster (default: the CPU count; at most :func:`max_workers`); 1
        without ``scheduler`` runs the cases in this process without Dask.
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
    retry_failed : bool
        Run the ``failed`` and ``timeout`` cases of an earlier run again (``environment`` cases always are).
    case_timeout : float, optional
        Wall-time limit of each case in seconds (0: none); default: the runner's (``Runner.timeout_s``).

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
    _check_workers(workers)
    _check_timeout(case_timeout)
    if scheduler is not None:
        check_scheduler_address(scheduler)
    runner, cases = prepare_cases(spec)
    timeout_s = runner.timeout_s if case_timeout is None else (float(case_timeout) or None)
    t_valid = time.perf_counter()
    _check_out(out, spec, fresh)
    cache = {}
    digests = {c.case_id: input_digests(c.scenario, cache) for c in cases}
    runner_ref = callable_ref(runner.fn)
    code = code_fingerprint(runner_ref.partition(":")[0] if isinstance(runner_ref, str) else None)
    done = _resume(spec, cases, out, fresh, retry_failed, digests, code, say)
    pending = [c for c in cases if c.case_id not in done]
    files = sorted({p for c in pending for p in referenced_files(c.scenario)})
    n_workers = workers or min(os.cpu_count() or 1, max_workers())
    executor = None
    if pending:
        if in_process is None:
            in_process = scheduler is None and n_workers == 1
        if in_process and scheduler is not None:
            raise CampaignError("in_process: not with a scheduler")
        if in_process:
            executor = InProcessExecutor(runner.warm, runner_ref, files)
        else:
            executor = DaskExecutor(n_workers, scheduler, runner.warm, dashboard, runner_ref, files)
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
            "case_timeout_s": timeout_s, "retry_failed": bool(retry_failed), "code": code,
            "cases_total": len(cases), "resumed": len(done), "ran": 0, "counts": {},
            "executions": 0, "reruns": 0, "recomputed": 0,
            "versions": _versions(), "host": platform.node(),
            "timing_s": {"validate": t_valid - t0, "connect": t_conn - t_valid}}
    lost, interrupted, bar, ran = {}, None, None, 0
    n_failed = sum(1 for r in done.values() if r["status"] in ("failed", "timeout"))
    try:
        (out / "cases").mkdir(parents=True, exist_ok=True)
        _write_state(spec, cases, done, lost, out, info, ran)
        if executor is not None and executor.dashboard:
            say(f"campaign {spec.name}: Dask dashboard at {executor.dashboard}")
        if pending:
            say(f"campaign {spec.name}: {len(pending)} of {len(cases)} cases to run on "
                f"{executor.address} ({executor.n_workers} worker{'s' if executor.n_workers != 1 else ''})"
                + (f"; {len(done)} finished earlier" if done else "")
                + (f"; case time limit {timeout_s:g} s" if timeout_s else ""))
            for c in pending:
                d = _case_dir(out, c.case_id)
                d.mkdir(parents=True, exist_ok=True)
                _write_scenario(d / "scenario.yaml", c.scenario)
            if progress:
                from tqdm import tqdm
                bar = tqdm(total=len(cases), initial=len(done), desc=spec.name, unit="case", file=sys.stderr,
                           dynamic_ncols=True, smoothing=0.1)
            flushed = time.monotonic()
            for case, res in executor.run(runner_ref, pending, keep_logs, dict(spec.options), timeout_s):
                if res["status"] == "incomplete":
                    lost[case.case_id] = res["error"]
                else:
                    done[case.case_id] = _store(out, spec, case, res, {"inputs": digests[case.case_id],
                                                                        "code": code})
                    ran += 1
                    n_failed += res["status"] in ("failed", "timeout")
                if time.monotonic() - flushed >= FLUSH_INTERVAL_S:
                    _write_state(spec, cases, done, lost, out, info, ran)
                    flushed = time.monotonic()
                if bar is not None:
                    bar.update(1)
                    bar.set_postfix(failed=n_failed, lost=len(lost), refresh=False)
    except BaseException as exc:  # SIGINT, a lost scheduler: keep what is finished, mark the rest
        interrupted = exc
    t_run = time.perf_counter()
    with _sigint_ignored(interrupted is not None):
        if bar is not None:
            bar.close()
        if interrupted is not None:
            _quiet_dask()
            info["interrupted"] = _one_line(f"{type(interrupted).__name__}: {interrupted}") or "interrupted"
            _write_state(spec, cases, done, lost, out, info, ran, running=False)   # consistent first
        if executor is not None:
            try:
                info.update(executor.stats(done))
            except Exception:
                pass
            try:
                executor.close()
            except Exception:
                pass
        info["timing_s"].update(run=t_run - t_conn, close=time.perf_counter() - t_run)
        if info.get("recomputed"):
            say(f"campaign {spec.name}: warning: Dask computed {info['recomputed']} collected "
                f"case{'s' if info['recomputed'] != 1 else ''} again (a worker was lost)")
        result = _finish(spec, cases, done, lost, out, info, ran, interrupted, report and interrupted is None, say)
    if interrupted is not None:
        raise interrupted
    return result


def _store(out: Path, spec: CampaignSpec, case: Case, res: dict, provenance: dict) -> dict:
    """Write a finished case: its files, then ``summary.json`` (atomic, last: the mark of a finished case)."""
    d = _case_dir(out, case.case_id)
    for name, blob in (res.get("files") or {}).items():
        p = d / name
        p.parent.mkdir(parents=True, exist_ok=True)
        tmpf = p.with_name(p.name + ".tmp")
        tmpf.write_bytes(blob)
        os.replace(tmpf, p)
    rec = _record(spec, case, res, provenance)
    _write_json(d / "summary.json", rec)
    return rec


def _record(spec: CampaignSpec, case: Case, res: dict, provenance: dict) -> dict:
    return {"case_id": case.case_id, "campaign": spec.name, "runner": spec.runner, "index": case.index,
            "status": res["status"], "error": res.get("error", ""), "params": case.params,
            "wall_s": res.get("wall_s"), "cpu_s": res.get("cpu_s"), "worker": res.get("worker"), "finished": _now(),
            "files": sorted(res.get("files") or {}), "provenance": provenance, "summary": res.get("summary") or {}}


def _state(spec, cases, done, lost):
    recs = [done.get(c.case_id) for c in cases]
    metrics = _metric_names(spec, [r for r in recs if r is not None])
    rows = [_row(c, r, metrics) for c, r in zip(cases, recs)]
    for row in rows:
        if row["status"] == "incomplete" and row["case_id"] in lost:
            row["error"] = lost[row["case_id"]]
    columns = ["case_id", *spec.keys, "status", "error", "wall_s", "worker", *metrics]
    counts = {s: sum(1 for r in rows if r["status"] == s) for s in STATUSES}
    return recs, metrics, rows, columns, counts


def _write_state(spec, cases, done, lost, out, info, ran, running: bool = True):
    """``cases.csv`` and ``campaign.json`` as they stand (while running, and once more at the end)."""
    recs, metrics, rows, columns, counts = _state(spec, cases, done, lost)
    write_cases_csv(out / "cases.csv", columns, rows)
    status = "complete" if counts["incomplete"] == 0 and counts["environment"] == 0 else "incomplete"
    info.update(status=status if not running else "incomplete", running=running, ran=ran, counts=counts,
                metrics=metrics, partial=counts["incomplete"] > 0,
                **({"finished": _now()} if not running else {}))
    _write_json(out / "campaign.json", info)
    return recs, metrics, rows, columns, counts


def _finish(spec, cases, done, lost, out, info, ran, interrupted, report, say) -> CampaignResult:
    recs, metrics, rows, columns, counts = _write_state(spec, cases, done, lost, out, info, ran, running=False)
    missing = [m for m in metrics if spec.metrics and not any(
        m in ((r or {}).get("summary") or {}) for r in recs if r is not None and r["status"] == "ok")]
    status = info["status"]
    info.update(missing_metrics=missing)
    if missing and counts["ok"]:
        say(f"campaign {spec.name}: warning: metrics {missing} are not in any ok case's summary "
            "(check the names against a case's summary.json)")
    t_rep = time.perf_counter()
    if report and sum(counts[s] for s in FINISHED) > 0:
        try:
            info["report"] = write_report(out, spec, rows, metrics, info)
        except Exception as exc:  # the report never hides the results
            info["report_error"] = _one_line(f"{type(exc).__name__}: {exc}")
            say(f"campaign {spec.name}: report not written: {info['report_error']}")
    info.setdefault("timing_s", {})["report"] = time.perf_counter() - t_rep
    _write_json(out / "campaign.json", info)
    return CampaignResult(rows=rows, columns=columns, counts=counts, status=status, out_dir=out, ran=ran, info=info)
