# The obstacle campaign of the fallback (docs/safety.md): does the fallback touch what it flees?
# 9 geometries (the fire 8-40 m at any bearing, a quay, pier, moored boat or a gap narrower /
# wider than the hull near the escape direction, current 0-0.3 m/s, speed 0-2 kn; drawn from
# the geometry index, hil.fallback.obstacles) x every offline selector x perception mode
# (camera: the paper's gating; bev: metric gating on the BEV) x the shield on / off = 216 cases,
# each through the full closed loop with the hull checked against every object every step.
#   semantic-lookout campaign scenarios/campaigns/obstacle_safety.yaml --out out/obstacle_safety --workers 2
#   python benchmarks/bench_safety.py out/obstacle_safety        (the tables and plots of docs/safety.md)
name: obstacle_safety
description: contacts, groundings and clearance of the fallback over obstacle geometries, selectors, perception modes and the shield
base: ../obstacle_case.yaml
runner: hil.fallback.obstacles:run_case
sampling: grid
vary:
  geometry: {range: [0, 9, 1]}
  selector: [oracle, clearance, keep-course, keep-starboard, forward, keep-station]
  perception_mode: [camera, bev]
  shield: [true, false]
metrics: [layout, hazard_bearing_deg, hazard_distance_m, initial_speed_kn, current_speed_m_s, obstacle_distance_m,
          contacts, groundings, time_in_contact_s, max_depth_m, min_clearance_m, min_clearance_object, contact_events,
          shield_stops, shield_alarms, choice, K, unsafe_offered, chosen_true_clearance_m, unsafe_accepts,
          false_reject_rate, relief_10_m, relief_30_m, relief_end_m, fire_distance_min_m, wall_time_s]
