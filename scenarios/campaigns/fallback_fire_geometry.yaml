# The fire-geometry study of the fallback (docs/fallback.md): fire bearing -35..35 deg,
# distance 10..40 m, initial speed 1-2 kn, decision latency 2-30 s, a Latin hypercube of
# 40 geometries; each case runs single-shot straight (the paper), single-shot
# dynamics-aware and receding-horizon re-decision through the full closed loop with the
# ground-truth oracle deciding, and reports the closed-loop relief at 10 / 30 / 60 s.
#   semantic-lookout campaign scenarios/campaigns/fallback_fire_geometry.yaml --out out/fire_study
#   python benchmarks/bench_fallback_study.py out/fire_study     (fractions, means, the plot)
name: fallback_fire_geometry
description: closed-loop relief of three fallback methods over the fire geometry, speed and latency
base: ../fallback_fire_case.yaml
runner: hil.fallback.study:run_case
sampling: lhs
n: 40
seed: 16
vary:
  hazard_bearing_deg: {uniform: [-35.0, 35.0]}
  hazard_distance_m: {uniform: [10.0, 40.0]}
  initial_speed_kn: {uniform: [1.0, 2.0]}
  latency_s: {uniform: [2.0, 30.0]}
metrics: [relief_possible_60, relief_bound_60,
          relief_10_straight, relief_30_straight, relief_60_straight, min_distance_straight, choice_straight,
          relief_10_dynamics, relief_30_dynamics, relief_60_dynamics, min_distance_dynamics, choice_dynamics,
          prediction_rms_m_dynamics,
          relief_10_replan, relief_30_replan, relief_60_replan, min_distance_replan, choice_replan, replaced_replan,
          min_clearance_straight, contacts_straight, groundings_straight, min_clearance_dynamics, contacts_dynamics,
          groundings_dynamics, min_clearance_replan, contacts_replan, groundings_replan]
