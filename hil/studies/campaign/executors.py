"""Where the cases run: one case (:func:`execute_case`), in this process, or on Dask, with the checks before.

- :func:`execute_case` runs one case and never raises: the runner's exception
  is ``failed``, a fault of the machine it ran on (runner not importable
  there, a referenced file missing there) is ``environment``, a case over
  its time limit is ``timeout``;
- :class:`InProcessExecutor` (``--workers 1``) runs them one after the other;
- :class:`DaskExecutor` submits them to a ``distributed.LocalCluster`` or a
  running scheduler. Each future is released as soon as its result is
  handed back (a worker lost later cannot make Dask compute it again), every
  start of a case is logged as a Dask event, so executions, reruns after a
  lost worker and recomputations of collected cases are counted
  (:meth:`DaskExecutor.stats`);
- before the first case every worker is asked (:func:`probe_worker`) to
  import the runner and to read every referenced file: a worker that
  cannot is refused with one line (:class:`CampaignError`).
"""
from __future__ import annotations

import ctypes
import logging
import os
import platform
import shutil
import signal
import tempfile
import threading
import time
import uuid
from pathlib import Path

from hil.loop.log import jsonable
from hil.studies.campaign.provenance import environment_error, referenced_files, unreadable
from hil.studies.campaign_limits import SCHEMES, CampaignError, check_scheduler_address, probe_dask_port
from hil.studies.campaign.runners import resolve_ref
from vessel_model import interrupt

__all__ = ["CampaignError", "execute_case", "InProcessExecutor", "DaskExecutor", "probe_worker",
           "check_scheduler_address", "LOCAL_CLUSTER_CONFIG", "CONNECT_TIMEOUT_S", "TIMEOUT_GRACE_S",
           "single_threaded_worker", "jsonable", "one_line", "CaseTimeout"]

CONNECT_TIMEOUT_S = 10.0
#: Seconds a timed-out case's thread gets to stop after it was told to (then it is left behind).
TIMEOUT_GRACE_S = 2.0

class CaseTimeout(Exception):
    """Raised inside a case's thread when it is over its time limit."""


def one_line(msg, limit: int = 300) -> str:
    s = " ".join(str(msg).split())
    return s if len(s) <= limit else s[: limit - 3] + "..."


def _dask_worker():
    try:
        from distributed import get_worker
        return get_worker()
    except (ImportError, ValueError):
        return None


def _worker_name(w) -> str:
    if w is None:
        return "in-process"
    return str(w.name if w.name is not None else w.address)


def _call_with_timeout(fn, args, timeout_s: float):
    """``fn(*args)`` in a thread of its own, waited for ``timeout_s`` seconds.

    Returns ``(result, stuck)``; raises what ``fn`` raised, or :class:`CaseTimeout` when it is over
    time (``stuck``: the thread did not stop within :data:`TIMEOUT_GRACE_S` after it was told to, e.g.
    blocked in a socket read; it is a daemon and is left behind).
    """
    box = {}

    def target():
        try:
            box["out"] = fn(*args)
        except BaseException as exc:  # handed to the caller
            box["exc"] = exc

    t = threading.Thread(target=target, name="campaign-case", daemon=True)
    t.start()
    t.join(timeout_s)
    if t.is_alive():
        ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(t.ident), ctypes.py_object(CaseTimeout))
        t.join(TIMEOUT_GRACE_S)
        raise CaseTimeout(t.is_alive())
    if "exc" in box:
        raise box["exc"]
    return box["out"]


def execute_case(runner, case_id: str, scenario: dict, keep_logs: bool = False, options: dict | None = None,
                 timeout_s: float | None = None, tag: str | None = None) -> dict:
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
    timeout_s : float, optional
        Wall-time limit of the case: over it the case is ``timeout``.
    tag : str, optional
        The campaign run's tag: on a Dask worker, the start is logged as event ``campaign-<tag>``.

    Returns
    -------
    dict
        ``case_id``, ``status`` (ok | failed | timeout | environment), ``error``, ``summary`` (the
        runner's dict, JSON-safe), ``wall_s``, ``cpu_s`` (CPU time of the worker process during the
        case), ``worker``, ``address`` (the Dask worker's), ``stuck`` (a timed-out case's thread still
        runs), ``files`` (name -> bytes, with ``keep_logs``).
    """
    t0 = time.perf_counter()
    c0 = time.process_time()
    w = _dask_worker()
    worker = _worker_name(w)
    if w is not None and tag:
        try:
            w.log_event(f"campaign-{tag}", {"case_id": case_id, "worker": worker, "t": time.time()})
        except Exception:  # the count is a report, never a reason to fail a case
            pass
    tmp = tempfile.mkdtemp(prefix=f"case-{case_id}-") if keep_logs else None
    status, error, summary, files, stuck = "ok", "", {}, {}, False
    try:
        missing = unreadable(referenced_files(scenario))
        if missing:
            status, error = "environment", one_line(f"referenced file {missing[0]} cannot be read on worker "
                                                    f"{worker} (missing on that machine?)")
        else:
            try:
                fn = resolve_ref(runner)
            except (ImportError, AttributeError) as exc:
                fn = None
                status, error = "environment", one_line(f"runner {runner} cannot be imported on worker {worker}: "
                                                        f"{type(exc).__name__}: {exc}")
            if fn is not None:
                args = (scenario, Path(tmp) if tmp else None, bool(keep_logs))
                call = (lambda *a: fn(*a, **(options or {})))
                out = call(*args) if not timeout_s else _call_with_timeout(call, args, timeout_s)
                if not isinstance(out, dict):
                    raise TypeError(f"runner returned {type(out).__name__}, expected a dict of metrics")
                summary = jsonable(out)
                if out.get("complete") is False:
                    status = "failed"
                    error = one_line(out.get("error") or out.get("incomplete_reason") or "run not complete")
    except CaseTimeout as exc:
        stuck = bool(exc.args and exc.args[0])
        status, error = "timeout", f"over the case time limit of {timeout_s:g} s" + (
            " (its thread did not stop: blocked outside Python)" if stuck else "")
    except Exception as exc:  # isolation: a case that raises is failed, the campaign goes on
        env = environment_error(exc, scenario)
        if env is not None:
            status, error = "environment", one_line(f"{env} (worker {worker})")
        else:
            status, error = "failed", one_line(f"{type(exc).__name__}: {exc}")
    finally:
        if tmp is not None:
            for p in sorted(Path(tmp).rglob("*")):
                if p.is_file() and p.name != "summary.json":
                    files[str(p.relative_to(tmp))] = p.read_bytes()
            shutil.rmtree(tmp, ignore_errors=True)
    return {"case_id": case_id, "status": status, "error": error, "summary": summary,
            "wall_s": time.perf_counter() - t0, "cpu_s": time.process_time() - c0, "worker": worker,
            "address": None if w is None else w.address, "stuck": stuck, "files": files}


# --------------------------------------------------------------------------- workers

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


def probe_worker(warm=None, runner=None, files=()):
    """Run on each worker before the cases: can it import the runner and read the files? Then warm up.

    Returns ``{"python", "pid", "runner_error", "unreadable"}`` (the errors: None / [] when fine).
    """
    import importlib
    importlib.import_module("hil.studies.campaign.runners")
    single_threaded_worker()
    runner_error = None
    if runner is not None:
        try:
            resolve_ref(runner)
        except (ImportError, AttributeError) as exc:
            runner_error = one_line(f"{type(exc).__name__}: {exc}", 200)
    bad = unreadable(files)
    if warm is not None and runner_error is None and not bad:
        resolve_ref(warm)()
    return {"python": platform.python_version(), "pid": os.getpid(), "runner_error": runner_error,
            "unreadable": bad}


def _check_probes(probes: dict, where: str, runner) -> None:
    for name, p in sorted(probes.items()):
        if p.get("runner_error"):
            raise CampaignError(f"{where}: worker {name} cannot import the runner {runner} "
                                f"({p['runner_error']}); install it on every worker")
        if p.get("unreadable"):
            bad = p["unreadable"]
            more = f" and {len(bad) - 1} more" if len(bad) > 1 else ""
            raise CampaignError(f"{where}: worker {name} cannot read {bad[0]}{more} (referenced by the scenario); "
                                "keep the scenarios and scenes at the same path on every worker")


class InProcessExecutor:
    """Runs the cases one after the other in this process (``--workers 1``)."""

    address = "in-process"
    dashboard = None
    n_workers = 1

    def __init__(self, warm=None, runner=None, files=()):
        _check_probes({"in-process": probe_worker(warm, runner, files)}, "in-process", runner)
        self.executions = 0

    def run(self, runner_ref, cases, keep_logs, options, timeout_s=None):
        # SIGINT stops after the running case: a KeyboardInterrupt raised inside a case can be lost (a C
        # extension that clears a pending error while it tries overloads, as SWIG wrappers do), so the
        # first SIGINT is recorded and checked between cases; a second one raises at once.

        with interrupt.deferred("interrupt: stopping after the running case (Ctrl-C again to stop now)"):
            for case in cases:
                if interrupt.deferred_pending():
                    raise KeyboardInterrupt
                self.executions += 1
                yield case, execute_case(runner_ref, case.case_id, case.scenario, keep_logs, options, timeout_s)
            if interrupt.deferred_pending():
                raise KeyboardInterrupt

    def stats(self, collected: dict) -> dict:
        return {"executions": self.executions, "reruns": 0, "recomputed": 0}

    def close(self):
        pass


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


def _ignore_sigint() -> None:
    """In a LocalCluster's worker process: leave Ctrl-C to the campaign (the terminal sends it to every
    process of the group; the campaign stops the workers itself, without their tracebacks)."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)


class DaskExecutor:
    """A Dask client on a LocalCluster or on a running scheduler."""

    def __init__(self, workers: int | None, scheduler: str | None, warm=None, dashboard: bool = False,
                 runner=None, files=()):
        from distributed import Client, LocalCluster  # deferred: dask is imported only when a cluster is used

        self.cluster = None
        self.tag = uuid.uuid4().hex[:8]
        if scheduler is not None:
            scheme, host, port = check_scheduler_address(scheduler)
            if scheme in ("tcp", "tls"):
                probe_dask_port(scheduler, host, port, CONNECT_TIMEOUT_S)
            try:
                self.client = Client(scheduler, timeout=f"{CONNECT_TIMEOUT_S}s")
            except (OSError, TimeoutError, ValueError) as exc:
                raise CampaignError(f"--scheduler {scheduler}: cannot connect within {CONNECT_TIMEOUT_S:g} s "
                                    f"({one_line(exc, 160)})") from None
            try:
                self.client.wait_for_workers(1, timeout=CONNECT_TIMEOUT_S)
            except (TimeoutError, OSError):
                self.client.close()
                raise CampaignError(f"--scheduler {scheduler}: no worker joined within {CONNECT_TIMEOUT_S:g} s; "
                                    f"start workers with 'dask worker {scheduler}'") from None
            self.address = scheduler
        else:
            # the dashboard only when asked (with bokeh, its server costs these cases about 15 % of the
            # throughput on 2 cores); the scheduler's small HTTP server (health, metrics) on a free port in
            # any case (Dask's default 8787 is often taken on a shared machine, and it would say so);
            # the worker processes keep glibc's own malloc trimming (the nanny's MALLOC_TRIM_THRESHOLD_=65536
            # costs these cases about 20 % CPU); the quiet event loops of LOCAL_CLUSTER_CONFIG; and the
            # worker processes spawned with SIGINT ignored (a Ctrl-C is the campaign's to handle)
            import dask
            environ = {k: v for k, v in (dask.config.get("distributed.nanny.pre-spawn-environ") or {}).items()
                       if k != "MALLOC_TRIM_THRESHOLD_"}
            main = threading.current_thread() is threading.main_thread()
            old = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
            try:
                with dask.config.set({**LOCAL_CLUSTER_CONFIG, "distributed.nanny.pre-spawn-environ": environ}):
                    self.cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                                dashboard_address="127.0.0.1:0",
                                                scheduler_kwargs={"dashboard": bool(dashboard)},
                                                silence_logs=logging.ERROR)
            finally:
                if main:
                    signal.signal(signal.SIGINT, old)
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
            if self.cluster is not None:
                self.client.register_worker_callbacks(_ignore_sigint)   # also in workers that replace dead ones
            probes = self.client.run(probe_worker, warm, runner, list(files))
        except Exception as exc:
            self.close()
            raise CampaignError(f"{self.address}: a worker cannot import hil.studies.campaign (install "
                                f"semantic-lookout on every worker): {one_line(exc, 200)}") from None
        try:
            _check_probes(probes, self.address, runner)
        except CampaignError:
            self.close()
            raise
        self.n_workers = len(probes)
        self.workers = sorted(probes)
        self.collected_at = {}

    def run(self, runner_ref, cases, keep_logs, options, timeout_s=None):
        from distributed import as_completed

        futs = {}
        for case in cases:
            f = self.client.submit(execute_case, runner_ref, case.case_id, case.scenario, keep_logs, options,
                                   timeout_s, self.tag, key=f"case-{case.case_id}-{self.tag}", pure=False)
            futs[f.key] = (f, case)
        try:
            for f in as_completed([f for f, _ in futs.values()]):
                _, case = futs.pop(f.key)
                try:
                    res = f.result()
                except Exception as exc:  # lost worker (KilledWorker), cancelled: the case is not finished
                    res = {"case_id": case.case_id, "status": "incomplete",
                           "error": one_line(f"{type(exc).__name__}: {exc}")}
                # the result is here: release the future, so that a worker lost from now on does not make
                # Dask compute it again (it would, for every result held in a lost worker's memory)
                f.release()
                del f
                self.collected_at[case.case_id] = time.time()
                if res.get("stuck") and res.get("address"):
                    self._restart(res["address"])
                yield case, res
        finally:
            left = [f for f, _ in futs.values() if not f.done()]
            futs.clear()
            if left:
                try:
                    self.client.cancel(left)
                except Exception:
                    pass

    def _restart(self, address: str) -> None:
        """Restart the worker whose timed-out case is still stuck in its thread (frees the core; a worker
        without a nanny cannot be restarted and keeps the thread)."""
        try:
            self.client.restart_workers([address], timeout=30, raise_for_error=False)
        except Exception:  # no nanny, or the worker is gone already: nothing more to do
            pass

    def stats(self, collected: dict | None = None) -> dict:
        """``executions`` (case starts on the workers), ``reruns`` (starts beyond the first of a case: a lost
        worker's case run again) and ``recomputed`` (starts of a case after its result was collected)."""
        unknown = {"executions": None, "reruns": None, "recomputed": None}
        if getattr(self.client, "status", "running") != "running":
            return unknown
        box = {}

        def fetch():      # in a thread: a scheduler lost in the meantime must not hold the command up
            try:
                box["events"] = self.client.get_events(f"campaign-{self.tag}")
            except Exception:  # the counts are a report; the cases are written already
                pass

        t = threading.Thread(target=fetch, daemon=True)
        t.start()
        t.join(CONNECT_TIMEOUT_S)
        events = box.get("events")
        if events is None:
            return unknown
        starts = {}
        for t, msg in events:
            if isinstance(msg, dict) and "case_id" in msg:
                starts.setdefault(msg["case_id"], []).append(float(msg.get("t", t)))
        executions = sum(len(v) for v in starts.values())
        recomputed = sum(1 for cid, ts in starts.items() for t in ts
                         if cid in self.collected_at and t > self.collected_at[cid])
        return {"executions": executions, "reruns": executions - len(starts), "recomputed": recomputed}

    def close(self):
        try:
            self.client.close()
        finally:
            if self.cluster is not None:
                self.cluster.close()
