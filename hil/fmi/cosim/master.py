"""Fixed-step co-simulation master over fmpy's ``FMU2Slave`` (or plain Python cores).

Algorithms (per macro step ``[t, t + h]``):

``gauss-seidel`` (default)
    Blocks step one after another in the order of the system description's
    ``components``; before a block steps, its inputs are set from the latest
    outputs of its sources. Our FMUs have no direct feedthrough (every
    output has ``dependencies=""``: MotionControl and Supervisor sample
    their inputs in ``fmi2DoStep`` and hold their outputs until the next
    one), so listing the controllers before the plant (as
    :func:`hil.fmi.cosim.scenario.scenario_system` does) makes the plant
    integrate ``[t, t + h]`` with the commands computed from its own state
    at ``t``: exactly the plain closed loop, no added delay. Blocks of other
    suppliers that do declare direct feedthrough (an output that depends on
    an input) go first, in topological order of the connections into those
    inputs; a cycle among them cannot be ordered and is an error.

``jacobi``
    All inputs are set from the outputs at ``t``, then every block steps.
    This is what libcosim's ``fixedStep`` algorithm does; the commands of a
    sampled controller then reach the plant one macro step later.

Failures raise :class:`~hil.fmi.cosim.blocks.CosimError` (component, variable,
FMI call); observers are told the run is incomplete and keep what they have.
"""
from __future__ import annotations

import time
from collections import defaultdict
from dataclasses import dataclass

import numpy as np

from hil.fmi.cosim.blocks import Block, CoreBlock, CosimError, FmuBlock
from hil.fmi.cosim.system import SystemDescription
from vessel_model.interrupt import check as check_interrupt

__all__ = ["Master", "MemoryObserver", "CsvObserver", "RunResult", "make_blocks"]


def make_blocks(system: SystemDescription) -> dict:
    """Instantiate the :class:`Block` of every component (FMU or core), by instance name."""
    blocks = {}
    try:
        for c in system.components:
            if c.fmu is not None:
                blocks[c.name] = FmuBlock(c.name, system.fmu_path(c))
            else:
                blocks[c.name] = CoreBlock(c.name, c.core, c.options)
    except Exception:
        for b in blocks.values():
            b.terminate()
        raise
    return blocks


@dataclass
class _Transfer:
    src: Block
    dst: Block
    type: str
    src_vrs: list
    dst_vrs: list
    names: list


class MemoryObserver:
    """Keeps every observed value in a preallocated array.

    After :meth:`Master.run`, :attr:`data` is a structured array with a
    ``time`` field and one field per observed ``instance.variable``.
    """

    def __init__(self):
        self.columns = []
        self._buf = None
        self._n = 0
        self.complete = None
        self.error = None

    def start(self, columns, n_rows: int) -> None:
        self.columns = list(columns)
        self._buf = np.full((n_rows, len(columns) + 1), np.nan)
        self._n = 0

    def record(self, t: float, row) -> None:
        if self._n == self._buf.shape[0]:
            self._buf = np.vstack([self._buf, np.full_like(self._buf, np.nan)])
        self._buf[self._n, 0] = t
        self._buf[self._n, 1:] = row
        self._n += 1

    def finish(self, complete: bool, error: str | None = None) -> None:
        self.complete = complete
        self.error = error

    @property
    def array(self) -> np.ndarray:
        """Rows so far, shape (n, 1 + n_columns): time then the columns."""
        return self._buf[: self._n]

    @property
    def data(self) -> np.ndarray:
        dtype = [("time", float)] + [(c, float) for c in self.columns]
        out = np.zeros(self._n, dtype=dtype)
        a = self.array
        out["time"] = a[:, 0]
        for i, c in enumerate(self.columns):
            out[c] = a[:, i + 1]
        return out

    def column(self, name: str) -> np.ndarray:
        return self.array[:, 1 + self.columns.index(name)]


class CsvObserver:
    """Writes ``time`` and the observed variables to a CSV file as the run goes.

    The rows go to ``<path>.part`` (flushed every ``flush_every`` rows); a
    complete run renames it to ``path``; a failed run renames it to
    ``<stem>.incomplete.csv`` and writes ``<stem>.status.json`` with the
    error, so a partial log is never mistaken for a result.
    """

    def __init__(self, path, flush_every: int = 200):
        from pathlib import Path

        self.path = Path(path)
        self.part = self.path.with_name(self.path.name + ".part")
        self.flush_every = int(flush_every)
        self._f = None
        self._k = 0
        self.written_path = None

    def start(self, columns, n_rows: int) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._f = open(self.part, "w", encoding="utf-8")
        self._f.write(",".join(["time"] + list(columns)) + "\n")

    def record(self, t: float, row) -> None:
        self._f.write(repr(float(t)) + "," + ",".join(repr(float(x)) for x in row) + "\n")
        self._k += 1
        if self._k % self.flush_every == 0:
            self._f.flush()

    def finish(self, complete: bool, error: str | None = None) -> None:
        import json

        if self._f is None:
            return
        self._f.close()
        self._f = None
        if complete:
            self.part.replace(self.path)
            self.written_path = self.path
        else:
            bad = self.path.with_name(self.path.stem + ".incomplete.csv")
            self.part.replace(bad)
            self.written_path = bad
            status = self.path.with_name(self.path.stem + ".status.json")
            status.write_text(json.dumps({"complete": False, "rows": self._k, "error": error,
                                          "log": bad.name}, indent=1))


@dataclass
class RunResult:
    """Outcome of :meth:`Master.run`."""

    steps: int
    time: float
    wall_s: float
    order: list

    @property
    def real_time_factor(self) -> float:
        return self.time / self.wall_s if self.wall_s > 0 else float("inf")


class Master:
    """Fixed-step master for one :class:`~hil.fmi.cosim.system.SystemDescription`.

    Parameters
    ----------
    system : SystemDescription
        Components, connections, step size, stop time, algorithm.
    blocks : dict, optional
        Pre-built blocks by instance name (default :func:`make_blocks`).
    realtime_factor : float, optional
        Pace the run to at most this many simulated seconds per wall
        second (1.0 = real time); ``None`` runs as fast as possible.
    """

    def __init__(self, system: SystemDescription, blocks: dict | None = None,
                 realtime_factor: float | None = None):
        self.system = system
        self.blocks = blocks if blocks is not None else make_blocks(system)
        self.realtime_factor = realtime_factor
        try:
            self._resolve()
            self.order = self._order()
        except Exception:
            self.close()
            raise
        self.t = system.start_time
        self._initialized = False

    # --- set-up ---------------------------------------------------------------
    def _resolve(self) -> None:
        groups = defaultdict(lambda: ([], [], []))
        for c in self.system.connections:
            src_b, dst_b = self.blocks[c.src[0]], self.blocks[c.dst[0]]
            sp = src_b.port(c.src[1], "connect (system description)")
            dp = dst_b.port(c.dst[1], "connect (system description)")
            if sp.causality not in ("output",):
                raise CosimError(src_b.name, "connect (system description)",
                                 f"a connection must start at an output, this is a {sp.causality}", sp.name)
            if dp.causality not in ("input", "parameter"):
                raise CosimError(dst_b.name, "connect (system description)",
                                 f"a connection must end at an input, this is a {dp.causality}", dp.name)
            if sp.type != dp.type:
                raise CosimError(dst_b.name, "connect (system description)",
                                 f"type mismatch: {'.'.join(c.src)} is {sp.type}, {'.'.join(c.dst)} is {dp.type}",
                                 dp.name)
            g = groups[(c.src[0], c.dst[0], sp.type)]
            g[0].append(sp.vr)
            g[1].append(dp.vr)
            g[2].append(dp.name)
        self._transfers = defaultdict(list)  # by destination block
        for (s, d, ty), (svr, dvr, names) in groups.items():
            self._transfers[d].append(_Transfer(self.blocks[s], self.blocks[d], ty, svr, dvr, names))
        for c in self.system.components:
            for name in c.start:
                self.blocks[c.name].port(name, "start values")
        self._observed = self._observe_list()

    def _observe_list(self):
        obs = list(self.system.observe)
        if not obs:
            for c in self.system.components:
                obs += [(c.name, p.name) for p in self.blocks[c.name].ports.values() if p.causality == "output"]
        plan = defaultdict(lambda: defaultdict(list))
        cols = []
        for i, (inst, var) in enumerate(obs):
            if inst not in self.blocks:
                raise CosimError(inst, "observe (system description)", "no such component", var)
            p = self.blocks[inst].port(var, "observe (system description)")
            if p.type not in ("Real", "Integer", "Boolean"):
                raise CosimError(inst, "observe (system description)", f"cannot log a {p.type} variable", var)
            plan[inst][p.type].append((p.vr, i))
            cols.append(f"{inst}.{var}")
        self.columns = cols
        return [(self.blocks[inst], ty, [vr for vr, _ in items], [i for _, i in items])
                for inst, by_type in plan.items() for ty, items in by_type.items()]

    def _order(self) -> list:
        names = [c.name for c in self.system.components]
        if self.system.algorithm == "jacobi":
            return names
        ft = [n for n in names if self.blocks[n].feedthrough]
        edges = defaultdict(set)
        via = {}
        deps = {n: {d for p in self.blocks[n].ports.values() if p.causality == "output" and p.depends
                    for d in p.depends} for n in ft}
        for c in self.system.connections:
            a, b = c.src[0], c.dst[0]
            if a not in ft or b not in ft or c.dst[1] not in deps[b]:
                continue  # b's outputs do not depend on this input within the step
            if a != b:
                edges[a].add(b)
                via[(a, b)] = c
            else:
                raise CosimError(a, "ordering connections",
                                 f"connection loop: {'.'.join(c.src)} -> {'.'.join(c.dst)} feeds itself "
                                 "through a direct-feedthrough output", c.dst[1])
        order, state = [], {}

        def visit(n, stack):
            if state.get(n) == 2:
                return
            if state.get(n) == 1:
                loop = stack[stack.index(n):] + [n]
                hops = [via[(loop[i], loop[i + 1])] for i in range(len(loop) - 1)]
                text = " -> ".join(f"{'.'.join(h.src)} => {'.'.join(h.dst)}" for h in hops)
                raise CosimError("/".join(loop[:-1]), "ordering connections",
                                 f"connection loop through direct-feedthrough outputs cannot be ordered: {text}",
                                 hops[0].dst[1])
            state[n] = 1
            for m in sorted(edges[n], key=names.index):
                visit(m, stack + [n])
            state[n] = 2
            order.append(n)

        for n in ft:
            visit(n, [])
        order.reverse()
        return order + [n for n in names if n not in ft]

    # --- running ----------------------------------------------------------------
    def initialize(self) -> None:
        """Instantiate and initialise every block with its start values."""
        for c in self.system.components:
            self.blocks[c.name].initialize(self.system.start_time, c.start)
        self._initialized = True

    def _transfer_into(self, name: str) -> None:
        for tr in self._transfers.get(name, ()):
            tr.dst.set(tr.type, tr.dst_vrs, tr.src.get(tr.type, tr.src_vrs), tr.names)

    def step(self) -> None:
        """One macro step ``[t, t + h]``."""
        h = self.system.step_size
        t = self.t
        if self.system.algorithm == "jacobi":
            staged = [(tr, tr.src.get(tr.type, tr.src_vrs)) for trs in self._transfers.values() for tr in trs]
            for tr, vals in staged:
                tr.dst.set(tr.type, tr.dst_vrs, vals, tr.names)
            for n in self.order:
                self.blocks[n].step(t, h)
        else:
            for n in self.order:
                self._transfer_into(n)
                self.blocks[n].step(t, h)
        self.t = t + h

    def sample(self) -> np.ndarray:
        """Current values of the observed variables, shape (n_columns,)."""
        row = np.empty(len(self.columns))
        for block, ty, vrs, idx in self._observed:
            row[idx] = block.get(ty, vrs)
        return row

    def n_steps(self) -> int:
        s = self.system
        return int(round((s.stop_time - s.start_time) / s.step_size))

    def run(self, observers=(), progress: bool = False) -> RunResult:
        """Initialise, step to ``stop_time``, record every observer at every step.

        Observers get ``start(columns, n_rows)``, ``record(t, row)`` after
        initialisation and after each step, and ``finish(complete, error)``.
        On a :class:`CosimError` they are finished as incomplete and the
        error is re-raised.
        """
        n = self.n_steps()
        observers = list(observers)
        for o in observers:
            o.start(self.columns, n + 1)
        t_wall0 = time.perf_counter()
        k = 0
        try:
            if not self._initialized:
                self.initialize()
            row = self.sample()
            for o in observers:
                o.record(self.t, row)
            bar = None
            if progress:
                import sys

                from tqdm import tqdm
                bar = tqdm(total=n, unit="step", file=sys.stderr, disable=not sys.stderr.isatty())
            h = self.system.step_size
            t0 = self.system.start_time
            for k in range(1, n + 1):
                check_interrupt()   # a Ctrl-C that a C extension swallowed still stops the run
                self.step()
                self.t = t0 + k * h  # no drift from repeated additions
                row = self.sample()
                for o in observers:
                    o.record(self.t, row)
                if self.realtime_factor:
                    ahead = (self.t - t0) / self.realtime_factor - (time.perf_counter() - t_wall0)
                    if ahead > 0:
                        time.sleep(ahead)
                if bar is not None:
                    bar.update(1)
            if bar is not None:
                bar.close()
        except CosimError as exc:
            for o in observers:
                o.finish(False, f"{exc} (at t = {self.t:.6g} s, step {k})")
            self.close()
            raise
        except BaseException as exc:
            for o in observers:
                o.finish(False, f"{type(exc).__name__}: {exc} (at t = {self.t:.6g} s, step {k})")
            self.close()
            raise
        for o in observers:
            o.finish(True)
        wall = time.perf_counter() - t_wall0
        self.close()
        return RunResult(n, self.t - self.system.start_time, wall, list(self.order))

    def close(self) -> None:
        """Terminate and free every block (idempotent)."""
        for b in self.blocks.values():
            b.terminate()
