# One case of the obstacle campaign (hil.fallback.obstacles; docs/safety.md): a fire at a drawn
# bearing (any, outside the camera view too) and distance (8-40 m), an obstacle near the escape
# direction (quay, pier, moored boat, a gap narrower or wider than the hull), current 0-0.3 m/s,
# speed 0-2 kn; one offline selector, one perception mode, the shield on or off. The campaign
# scenarios/campaigns/obstacle_safety.yaml varies geometry, selector, perception_mode and shield.
name: obstacle_case
geometry: 0              # seeds the draw of the fire, the obstacle, current and speed (hil.fallback.obstacles)
layout: auto             # open | quay | pier | moored | gap_narrow | gap_wide | auto (by the geometry index)
selector: oracle         # oracle | clearance | keep-course | keep-starboard | forward | keep-station
perception_mode: bev     # bev | camera (the paper's camera-only gating)
shield: true             # the runtime safety shield (false: paper-faithful comparison)
latency_s: 4.0           # decision latency [s]
horizon_s: 40.0          # simulated time after the alert [s]
run_in_s: 5.0            # straight transit before the alert [s]
