# The fallback decision over when the alert comes, how long the decision takes and who decides:
# does the chosen maneuver gain standoff from the fire before the operator takes over?
# 4 alert times x 3 latencies x 4 offline selectors = 48 cases of the 240 s demo (no ROC frames).
#   semantic-lookout campaign scenarios/campaigns/demo_alert_latency_selector.yaml --out out/demo_sweep
name: demo_alert_latency_selector
description: closed alert -> fallback -> override demo over alert time, decision latency and selector
base: ../demo_harbour.yaml
runner: demo
sampling: grid
vary:
  alert.time_s: [40.0, 44.0, 48.0, 52.0]
  supervisor.latency_s: [2.0, 8.0, 15.0]
  selector.name: [oracle, keep-station, keep-starboard, clearance]
metrics: [choice_id, hazard_distance_at_alert_m, hazard_distance_at_override_m,
          hazard_distance_min_before_override_m, min_hazard_distance_m, fallback_path_followed_s,
          event_order_ok, voyage_plan_unchanged, thrust_limit_violations, min_clearance_m, min_clearance_object,
          contacts, groundings, time_in_contact_s]
