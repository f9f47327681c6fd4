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


def dostep_rate(fmu: Path, ident: str, n: int) -> float:
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu))
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu)), modelIdentifier=ident, instanceName="bench")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.setReal([vr[f"thrust[{i}]"] for i in range(1, 5)], [100.0] * 4)
    h, t = 0.05, 0.0
    do = s.doStep
    t0 = time.perf_counter()
    for _ in range(n):
        do(t, h)
        t += h
    wall = time.perf_counter() - t0
    s.terminate()
    s.freeInstance()
    return n / wall


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer doStep calls and a 60 s scenario")
    args = ap.parse_args()

    import yaml

    from hil.closed_loop import ClosedLoop
    from hil.cosim.osp import libcosim_available
    from hil.cosim.scenario import build_scenario_fmus, load_cosim_scenario, run_scenario, scenario_system
    from hil.fmu import build_fmus

    out = {"benchmark": "cosim"}
    with tempfile.TemporaryDirectory(prefix="bench_cosim_") as tmp:
        tmp = Path(tmp)
        build_fmus(tmp / "plant", ["native", "python"])
        n = 50_000 if args.quick else 300_000
        out["native_dostep_per_s"] = dostep_rate(tmp / "plant" / "Vessel.fmu", "Vessel", n)
        out["python_dostep_per_s"] = dostep_rate(tmp / "plant" / "VesselPython.fmu", "VesselPython", n // 100)
        out["native_dostep_target"] = 100_000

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
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
