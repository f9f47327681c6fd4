"""Co-simulation benchmark: prints one JSON object.

- ``native_dostep_per_s``: ``fmi2DoStep`` calls per second of the native
  ``Vessel.fmu`` alone through ``fmpy.fmi2.FMU2Slave`` (inputs set once;
  the loop is ``doStep`` only). Target >= 100,000.
- ``python_dostep_per_s``: the same for ``VesselPython.fmu`` (pythonfmu).
- ``los_transit``: the three-block co-simulation (Supervisor, MotionControl,
  Vessel native) of ``scenarios/los_transit.yaml`` at its 0.05 s macro step on
  the fmpy master (Gauss-Seidel) and on libcosim, as real-time factors
  (simulated / wall seconds; target >= 50 on fmpy), with the plain closed
  loop of the same scenario in the same process for scale
  (``ratio_to_plain`` = plain wall / cosim wall). ``*_cpu`` figures divide
  by this process's CPU time instead of the wall time: on a shared, loaded
  machine they show what one free core would give (libcosim runs FMUs on
  worker threads, so only wall figures are given for it).

- ``motion_control``: ``fmi2DoStep`` calls per second of the native
  ``MotionControl.fmu`` (C: sensors, filter, LOS/DP, the CasADi-generated
  allocation QP) and of ``MotionControlPython.fmu`` (pythonfmu over the
  same cores) alone through ``FMU2Slave`` (inputs set once: a vessel at
  rest 5 m off the path); target >= 20,000 for the native one, and the ratio.
- ``los_transit_native_pair``: Vessel + native MotionControl (two blocks,
  no Python block) on the fmpy master (Gauss-Seidel) with the full log
  observed, as real-time factors; target >= 500. ``python_pair``: the
  same with VesselPython + MotionControlPython, for the ratio.

Run: ``.venv/bin/python benchmarks/bench_cosim.py [--quick]``.
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def dostep_rates(fmu: Path, ident: str, n: int, init_reals=None, reals=None) -> tuple[float, float]:
    """``n`` ``fmi2DoStep`` calls of 0.05 s on ``fmu`` alone through ``FMU2Slave``: calls per wall second
    and per CPU second of this process. ``init_reals`` (name -> value) are set during initialisation,
    ``reals`` after it; the timed loop is ``doStep`` only."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu))
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu)), modelIdentifier=ident, instanceName="bench")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    if init_reals:
        s.setReal([vr[k] for k in init_reals], list(init_reals.values()))
    s.exitInitializationMode()
    if reals:
        s.setReal([vr[k] for k in reals], list(reals.values()))
    h, t = 0.05, 0.0
    do = s.doStep
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(n):
        do(t, h)
        t += h
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    s.terminate()
    s.freeInstance()
    return n / wall, n / cpu


def dostep_rate(fmu: Path, ident: str, n: int) -> float:
    """A vessel FMU's ``doStep`` calls per wall second, 100 N on each thruster."""
    return dostep_rates(fmu, ident, n, reals={f"thrust[{i}]": 100.0 for i in range(1, 5)})[0]


def control_rate(fmu: Path, ident: str, n: int) -> tuple[float, float]:
    """A MotionControl FMU's ``doStep`` calls per wall and per CPU second, the vessel at rest 5 m off the path."""
    return dostep_rates(fmu, ident, n, init_reals={"eta[2]": 5.0})


def pair_rate(sc, src, fmus, kind) -> dict:
    from hil.fmi.cosim.scenario import run_scenario, scenario_system

    T = sc.n_steps * sc.dt_s
    system = scenario_system(sc, fmus, kind, "gauss-seidel", src, supervisor=False)
    _, info = run_scenario(sc, system, "fmpy")
    return {"real_time_factor": T / info["wall_time_s"], "real_time_factor_cpu": T / info["cpu_time_s"],
            "complete": info["complete"]}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer doStep calls and a 60 s scenario")
    args = ap.parse_args()

    import yaml

    from hil.loop.closed_loop import ClosedLoop
    from hil.fmi.cosim.osp import libcosim_available
    from hil.fmi.cosim.scenario import build_scenario_fmus, load_cosim_scenario, run_scenario, scenario_system
    from hil.fmi.fmu import build_fmus

    out = {"benchmark": "cosim"}
    with tempfile.TemporaryDirectory(prefix="bench_cosim_") as tmp:
        tmp = Path(tmp)
        build_fmus(tmp / "plant", ["native", "python"])
        n = 50_000 if args.quick else 300_000
        out["native_dostep_per_s"] = dostep_rate(tmp / "plant" / "Vessel.fmu", "Vessel", n)
        out["python_dostep_per_s"] = dostep_rate(tmp / "plant" / "VesselPython.fmu", "VesselPython", n // 100)
        out["native_dostep_target"] = 100_000

        build_fmus(tmp / "control", ["control", "control-python"])
        m = 20_000 if args.quick else 100_000
        native, native_cpu = control_rate(tmp / "control" / "MotionControl.fmu", "MotionControl", m)
        python, python_cpu = control_rate(tmp / "control" / "MotionControlPython.fmu", "MotionControlPython",
                                          m // 50)
        out["motion_control"] = {"native_dostep_per_s": native, "python_dostep_per_s": python,
                                 "native_to_python_ratio": native / python,
                                 "native_dostep_per_cpu_s": native_cpu, "python_dostep_per_cpu_s": python_cpu,
                                 "native_dostep_target": 20_000}

        src = ROOT / "scenarios" / "los_transit.yaml"
        if args.quick:
            data = yaml.safe_load(src.read_text())
            data["duration_s"] = 60.0
            src = tmp / "los_transit.yaml"
            src.write_text(yaml.safe_dump(data))
        sc = load_cosim_scenario(src)
        fmus = tmp / "fmus"
        build_scenario_fmus(sc, src, fmus, "native")
        t0, c0 = time.perf_counter(), time.process_time()
        ClosedLoop(sc).run(progress=False)
        plain, plain_cpu = time.perf_counter() - t0, time.process_time() - c0
        T = sc.n_steps * sc.dt_s
        res = {"duration_s": T, "macro_step_s": sc.dt_s, "blocks": 3,
               "plain_loop_real_time_factor": T / plain, "plain_loop_real_time_factor_cpu": T / plain_cpu}
        system = scenario_system(sc, fmus, "native", "gauss-seidel", src)
        _, info = run_scenario(sc, system, "fmpy")
        res["fmpy_real_time_factor"] = T / info["wall_time_s"]
        res["fmpy_real_time_factor_cpu"] = T / info["cpu_time_s"]
        res["fmpy_ratio_to_plain"] = plain / info["wall_time_s"]
        res["fmpy_cpu_ratio_to_plain"] = plain_cpu / info["cpu_time_s"]
        res["fmpy_complete"] = info["complete"]
        if libcosim_available():
            jac = scenario_system(sc, fmus, "native", "jacobi", src)
            _, info = run_scenario(sc, jac, "libcosim", osp_dir=tmp / "osp")
            res["libcosim_real_time_factor"] = T / info["wall_time_s"]
            res["libcosim_ratio_to_plain"] = plain / info["wall_time_s"]
            res["libcosim_complete"] = info["complete"]
        else:
            res["libcosim_real_time_factor"] = None
        res["fmpy_target_real_time_factor"] = 50
        out["los_transit"] = res
        pair_dir = tmp / "pair"
        build_scenario_fmus(sc, src, pair_dir, "python")
        for f in ("Vessel.fmu", "MotionControl.fmu"):
            (pair_dir / f).write_bytes((fmus / f).read_bytes())
        nat = pair_rate(sc, src, pair_dir, "native")
        py = pair_rate(sc, src, pair_dir, "python")
        out["los_transit_native_pair"] = dict(nat, duration_s=T, blocks=2, target_real_time_factor=500,
                                              python_pair_real_time_factor=py["real_time_factor"],
                                              ratio_to_python_pair=nat["real_time_factor"] / py["real_time_factor"],
                                              ratio_to_plain=nat["real_time_factor"] / res["plain_loop_real_time_factor"])
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
