# Allocation weights for DP: the thrust-allocation QP's DP thrust weight,
# azimuth-change weight and extended-thrust pull weight, traded between mean
# power and azimuth travel (wear) with NSGA-II, over 6 conditions of dp_hold
# (current 0-0.3 m/s from any direction, other sensor noise), on the compiled
# loop (engine native: no wind here). Constraints: the 95th-percentile
# position error at most 25 % above the shipped weights', no thrust-limit or
# azimuth-rate violation.
#   semantic-lookout tune study allocation_weights --out out/allocation_weights --workers 2
name: allocation_weights
description: thrust-allocation weights (DP thrust, azimuth change, pull) trading mean power against azimuth travel in DP
runner: tuning
options: {engine: native}
sampler: nsga2
seed: 0
trials: 40
parameters:
  tuning.allocation.dp_thrust_weight: {low: 0.2, high: 20.0, log: true}
  tuning.allocation.azimuth_weight: {low: 0.1, high: 30.0, log: true}
  tuning.allocation.pull_weight: {low: 0.05, high: 10.0, log: true}
conditions:
  base: ../dp_hold.yaml
  sampling: lhs
  n: 6
  seed: 1
  vary:
    current.speed_m_s: {uniform: [0.0, 0.3]}
    current.from_deg: {uniform: [0.0, 360.0]}
    seed: {integers: [1, 10000]}
held_out:
  seed: 2
  n: 6
objectives:
  - {metric: power_mean_w, aggregate: mean, direction: minimize}
  - {metric: azimuth_travel_deg, aggregate: mean, direction: minimize}
constraints:
  - {metric: dp_position_error_p95_m, aggregate: mean, max: 1.25, relative: true}
  - {metric: thrust_limit_violations, aggregate: max, max: 0}
  - {metric: azimuth_rate_violations, aggregate: max, max: 0}
