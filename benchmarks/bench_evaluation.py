"""Evaluation throughput: six offline selectors over 400 scenes with frozen candidates.

Builds a 400-scene dataset from 8 synthetic scenes (``make_dataset``, 2 per
kind) by replication (images hard-linked, JSON files copied under new scene
ids), then times ``lookout.evaluation.evaluate`` end to end (loading and
validating every scene, six offline selectors, tables, consensus, report)
with and without the plots. Prints one JSON object with wall and CPU (this
process) times and the machine's load average, since the machine is shared;
the target is ``evaluate_s < 10``.

Run: ``.venv/bin/python benchmarks/bench_evaluation.py``
"""
from __future__ import annotations

import json
import os
import shutil
import tempfile
import time
from pathlib import Path

N_SCENES = 400
METHODS = "keep-station,keep-course,keep-starboard,forward,clearance,oracle"


def build(root: Path) -> Path:
    from lookout.evaluation.synthetic import make_dataset

    base = root / "base"
    make_dataset(base, per_category=2, seed=7)
    src = sorted(p for p in base.iterdir() if p.is_dir())
    ds = root / "ds"
    ds.mkdir()
    for i in range(N_SCENES):
        s = src[i % len(src)]
        d = ds / f"{s.name}_r{i:04d}"
        d.mkdir()
        for f in s.iterdir():
            if f.suffix == ".png":
                os.link(f, d / f.name)
            else:
                shutil.copy(f, d / f.name)
    return ds


def main() -> None:
    os.environ.setdefault("MPLBACKEND", "Agg")
    from lookout.evaluation import EvalConfig, evaluate, parse_methods

    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        t0 = time.perf_counter()
        ds = build(root)
        t_build = time.perf_counter() - t0
        cfg = EvalConfig(methods=parse_methods(METHODS))
        t0, c0 = time.perf_counter(), time.process_time()
        res = evaluate(ds, cfg, root / "out", plots=True)
        t_eval, c_eval = time.perf_counter() - t0, time.process_time() - c0
        t0, c0 = time.perf_counter(), time.process_time()
        evaluate(ds, cfg, root / "out2", plots=False)
        t_noplot, c_noplot = time.perf_counter() - t0, time.process_time() - c0
        from lookout.evaluation import load_dataset

        t0 = time.perf_counter()
        load_dataset(ds)
        t_load = time.perf_counter() - t0
        print(json.dumps({
            "scenes": len(res.scenes), "methods": len(cfg.methods),
            "evaluate_s": round(t_eval, 3), "evaluate_cpu_s": round(c_eval, 3),
            "evaluate_no_plots_s": round(t_noplot, 3), "evaluate_no_plots_cpu_s": round(c_noplot, 3),
            "load_average_1min": round(os.getloadavg()[0], 2),
            "load_validate_s": round(t_load, 3), "per_scene_ms": round(1e3 * t_noplot / len(res.scenes), 3),
            "target_s": 10.0, "meets_target": t_eval < 10.0, "dataset_build_s": round(t_build, 1)}))


if __name__ == "__main__":
    main()
