# DP gains for gusty wind: the three DP loops (bandwidth, damping, integral
# ratio per axis) tuned against 16 conditions of dp_hold_wind (5 m / 5 m /
# 20 deg offset, wind feed-forward on): NORSOK gusts with a mean wind of
# 5-12 m/s from any direction, a 0-0.3 m/s current from any direction, and
# half of the conditions with thruster 2 (fore-port) lost from the start.
# Objective: the mean over the conditions of each run's 95th-percentile
# position error over its last 60 s; constraints: mean power at most 10 %
# above the shipped gains', no thrust-limit violation, heading within 5 deg.
# The held-out set (16 other conditions) only serves report.md. Both sets are
# screened against the Level 1 capability envelope (within_capability): a
# condition whose mean wind exceeds the static limit for its direction,
# current and lost thruster is dropped (listed in report.md and
# screened.json) and replaced by a further sample.
# The loop bandwidths start at 0.1 rad/s (a period of about a minute): below
# that the optimiser found soft yaw loops that lose a held-out case near the
# capability limit (docs/tuning.md). It runs on the compiled loop (engine:
# native; the lost thruster included), 60 trials in about 45 s on 2 workers.
#   semantic-lookout tune study dp_gusts --out out/dp_gusts --workers 2
name: dp_gusts
description: DP PID gains (per-axis bandwidth, damping, integral ratio) for 5-12 m/s gusting wind with current, intact and with thruster 2 lost
runner: tuning
options: {engine: native}
sampler: tpe
seed: 0
trials: 60
parameters:
  control.dp_design.surge.bandwidth_rad_s: {low: 0.1, high: 0.33, log: true}
  control.dp_design.sway.bandwidth_rad_s: {low: 0.1, high: 0.33, log: true}
  control.dp_design.yaw.bandwidth_rad_s: {low: 0.1, high: 0.33, log: true}
  control.dp_design.surge.damping: {low: 0.6, high: 1.5}
  control.dp_design.sway.damping: {low: 0.6, high: 1.5}
  control.dp_design.yaw.damping: {low: 0.6, high: 1.5}
  control.dp_design.surge.integral_ratio: {low: 0.02, high: 0.5, log: true}
  control.dp_design.sway.integral_ratio: {low: 0.02, high: 0.5, log: true}
  control.dp_design.yaw.integral_ratio: {low: 0.02, high: 0.5, log: true}
conditions:
  base: ../dp_hold_wind.yaml
  set:
    duration_s: 300.0
  sampling: lhs
  n: 16
  seed: 1
  vary:
    wind.speed_m_s: {uniform: [5.0, 12.0]}
    wind.from_deg: {uniform: [0.0, 360.0]}
    wind.gust.seed: {integers: [1, 10000]}
    current.speed_m_s: {uniform: [0.0, 0.3]}
    current.from_deg: {uniform: [0.0, 360.0]}
    seed: {integers: [1, 10000]}
    tuning.thruster_lost: {choice: [0, 2]}
held_out:
  seed: 2
  n: 16
within_capability: {utilisation: 0.8, refill: true}
objectives:
  - {metric: dp_position_error_p95_m, aggregate: mean, direction: minimize}
constraints:
  - {metric: power_mean_w, aggregate: mean, max: 1.10, relative: true}
  - {metric: thrust_limit_violations, aggregate: max, max: 0}
  - {metric: dp_heading_error_max_deg, aggregate: max, max: 5.0}
