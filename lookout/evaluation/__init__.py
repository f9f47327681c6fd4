"""Evaluation of fallback selectors against human consensus, a judge, and hazard geometry.

Public API::

    from lookout.evaluation import load_dataset, EvalConfig, parse_methods, evaluate
    cfg = EvalConfig(methods=parse_methods("keep-station,keep-course,vlm:MODEL"), vlm_url=URL)
    result = evaluate("DATASET", cfg, "out/eval")

Pieces: :func:`consensus` (ACCEPT/BEST), :func:`wilson_interval`,
:func:`mean_ci`, :func:`alignment_table`, :func:`summarise_relief`,
:func:`parse_judgement` / :func:`load_judge_prompt`, :class:`ResponseCache`,
and the synthetic benchmark :func:`make_dataset`.
"""
from .alignment import ALL, AlignmentRow, alignment_table
from .awareness import GRADES, JudgePrompt, JudgeScores, awareness_score, load_judge_prompt, parse_judgement
from .cache import ResponseCache, request_hash
from .consensus import Consensus, RaterSheet, consensus
from .dataset import (CANDIDATE_DEFAULTS, Category, Dataset, Scene, SceneError, SkippedScene, load_dataset,
                      load_scene, parse_meta, parse_ratings)
from .evaluate import EvaluationResult, NoUsableScenes, evaluate
from .risk_relief import CURVE_TIMES_S, HORIZONS_S, RiskSummary, maneuver_segment, relief_curve, summarise_relief
from .runner import BASELINES, EvalConfig, MethodKind, MethodSpec, parse_methods, run_methods
from .stats import MeanCI, mean_ci, wilson_interval
from .tables import pareto_front

__all__ = ["ALL", "AlignmentRow", "alignment_table", "GRADES", "JudgePrompt", "JudgeScores", "awareness_score",
           "load_judge_prompt", "parse_judgement", "ResponseCache", "request_hash", "Consensus", "RaterSheet",
           "consensus", "CANDIDATE_DEFAULTS", "Category", "Dataset", "Scene", "SceneError", "SkippedScene",
           "load_dataset", "load_scene", "parse_meta", "parse_ratings", "EvaluationResult", "NoUsableScenes",
           "evaluate", "CURVE_TIMES_S", "HORIZONS_S", "RiskSummary", "maneuver_segment", "relief_curve",
           "summarise_relief", "BASELINES", "EvalConfig", "MethodKind", "MethodSpec", "parse_methods",
           "run_methods", "MeanCI", "mean_ci", "wilson_interval", "pareto_front"]
