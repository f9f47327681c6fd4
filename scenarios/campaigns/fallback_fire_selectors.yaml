# The fire study (hil.fallback.study, the open basin with a burning boat) for every other offline
# selector: clearance, keep-course, keep-starboard, forward and keep-station decide in the receding
# horizon in camera mode ('replan': camera fan, dynamics-aware candidates, turn-to-look primitives)
# and in bev mode ('replan_bev': candidates all around the vessel gated on the BEV), both with the
# runtime shield, over the same 15 fire geometries (5 bearings across the camera fan x 3 distances,
# 1.5 kn, 8 s latency) = 75 cases. The oracle's rows are fallback_fire_bev.yaml (40 geometries).
# Question: does any selector, however poor its choice, touch the burning boat or a quay? (docs/safety.md)
#   semantic-lookout campaign scenarios/campaigns/fallback_fire_selectors.yaml --out out/fire_selectors --workers 2
name: fallback_fire_selectors
description: contacts and relief of every offline selector in the receding horizon, camera and bev mode, over the fire geometry
base: ../fallback_fire_case.yaml
runner: hil.fallback.study:run_case
sampling: grid
set:
  methods: [replan, replan_bev]
  initial_speed_kn: 1.5
  latency_s: 8.0
vary:
  selector: [clearance, keep-course, keep-starboard, forward, keep-station]
  hazard_bearing_deg: [-35.0, -15.0, 0.0, 15.0, 35.0]
  hazard_distance_m: [10.0, 25.0, 40.0]
metrics: [selector, hazard_bearing_deg, hazard_distance_m,
          relief_10_replan, relief_30_replan, relief_60_replan, min_distance_replan, choice_replan, replaced_replan,
          min_clearance_replan, min_clearance_object_replan, contacts_replan, groundings_replan,
          relief_10_replan_bev, relief_30_replan_bev, relief_60_replan_bev, min_distance_replan_bev,
          choice_replan_bev, replaced_replan_bev, min_clearance_replan_bev, min_clearance_object_replan_bev,
          contacts_replan_bev, groundings_replan_bev, shield_stops_replan, shield_stops_replan_bev, wall_time_s]
