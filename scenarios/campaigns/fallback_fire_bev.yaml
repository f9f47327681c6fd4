# The fire-geometry study (fallback_fire_geometry.yaml: the same 40 Latin-hypercube geometries, the
# same seed) for the receding horizon in both perception modes: 'replan' (camera fan, dynamics-aware
# candidates, turn-to-look primitives) against 'replan_bev' (candidates all around the vessel gated
# on the BEV); both with the runtime shield; relief at 10 / 30 / 60 s and the contacts (docs/safety.md).
#   semantic-lookout campaign scenarios/campaigns/fallback_fire_bev.yaml --out out/fire_bev --workers 2
name: fallback_fire_bev
description: closed-loop relief and contacts of the receding horizon in camera and bev perception modes over the fire geometry
base: ../fallback_fire_case.yaml
runner: hil.fallback.study:run_case
sampling: lhs
n: 40
seed: 16
set:
  methods: [replan, replan_bev]
vary:
  hazard_bearing_deg: {uniform: [-35.0, 35.0]}
  hazard_distance_m: {uniform: [10.0, 40.0]}
  initial_speed_kn: {uniform: [1.0, 2.0]}
  latency_s: {uniform: [2.0, 30.0]}
metrics: [relief_possible_60, relief_bound_60,
          relief_10_replan, relief_30_replan, relief_60_replan, min_distance_replan, choice_replan, replaced_replan,
          min_clearance_replan, contacts_replan, groundings_replan,
          relief_10_replan_bev, relief_30_replan_bev, relief_60_replan_bev, min_distance_replan_bev,
          choice_replan_bev, replaced_replan_bev, min_clearance_replan_bev, contacts_replan_bev, groundings_replan_bev,
          shield_stops_replan, shield_stops_replan_bev]
