"""Tuning studies: optimise controller, allocation and blend settings against a closed-loop condition set.

Modules: :mod:`.spec` (the study file: parameters, conditions, objectives,
constraints), :mod:`.runner` (the ``tuning`` campaign runner: simulate with
the extra metrics, a lost thruster, allocator weights, the python or native
engine), :mod:`.evaluation` (the executor and the evaluation of one
parameter set), :mod:`.study` (Optuna on Dask, storage, resume) and
:mod:`.report` / :mod:`.report_md` (the outputs).

Public API::

    from hil.studies.tuning import load_study, run_study

    spec = load_study("scenarios/tuning/dp_gusts.yaml")
    res = run_study(spec, "out/dp_gusts", trials=60, workers=2)
    res.best.params, res.best.values, res.held_out["best"].objectives

See ``docs/tuning.md``.
"""
from hil.studies.campaign import register_runner, runner_names
from hil.studies.tuning.evaluation import Evaluation, Executor, StudyError, evaluate
from hil.studies.tuning.report import StudyResult
from hil.studies.tuning.runner import METRICS, RUNNER
from hil.studies.tuning.spec import Constraint, Objective, Parameter, StudySpec, load_study, nested
from hil.studies.tuning.study import run_study

__all__ = ["load_study", "run_study", "StudySpec", "Parameter", "Objective", "Constraint", "StudyResult",
           "StudyError", "Evaluation", "Executor", "evaluate", "nested", "METRICS", "RUNNER"]

if RUNNER not in runner_names():
    register_runner(RUNNER, "hil.studies.tuning.runner:run_case", check="hil.studies.tuning.runner:check_run_case",
                    options=("engine",), description="closed-loop scenario with a lost thruster, allocator weights "
                                                     "and the extra tuning metrics (hil.studies.tuning.runner)",
                    warm="hil.studies.campaign.runners:warm_closed_loop")
