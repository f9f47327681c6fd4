# The late-operator demo (alert at 48 s, operator at 128 s) with dynamics-aware
# candidates, turn-to-look primitives and the receding-horizon re-decision: while the
# fallback runs and nobody has taken over, a fresh frame every 4 s (each decided after
# the 8 s latency), candidates in the current view, the hazards remembered in the world;
# a new choice replaces the current one only if its predicted standoff beats that of
# the current order by 10 % (supervisor.replan_margin). The primitives (station keeping
# with a heading change of -60, -30, +30, +60 deg) let the vessel turn to look at water
# outside the first view (docs/fallback.md).
#   semantic-lookout demo --scenario scenarios/demo_harbour_replan.yaml --out out/demo_replan
name: demo_harbour_replan
description: the late-operator demo with dynamics-aware candidates, turn-to-look primitives and receding-horizon re-decision every 4 s
duration_s: 270.0
dt_s: 0.05
plant_substeps: 1
seed: 5
initial:
  north_m: 104.25
  east_m: 32.0
  heading_deg: 0.0
  u_m_s: 1.03
current:
  speed_m_s: 0.05
  from_deg: 45.0
sensors:
  gnss_rate_hz: 5.0
  gnss_noise_std_m: 0.05
  compass_rate_hz: 10.0
  compass_noise_std_deg: 0.2
control:
  mode: path
  waypoints:            # the voyage plan [north, east] in {n} [m]
    - [104.25, 32.0]
    - [280.0, 32.0]
  speed_kn: 2.0
  acceptance_radius_m: 7.5
  lookahead_m: 10.0

scene: scenes/harbour_demo_fire.yaml
alert:
  time_s: 48.0          # scripted anomaly alert [s]
  clear_s: null         # the alert stays active (no voyage-plan resumption in this run)
selector:
  name: oracle          # offline default; --vlm-url/--model or --selector override it
supervisor:
  latency_s: 8.0        # modelled decision latency in simulated time [s]; 'measured' = the selector's wall time
  segmentation: classical
  replan_period_s: 4.0  # receding-horizon re-decision period [s] (null: one decision, the paper)
  replan_margin: 0.1    # hysteresis: a new choice must beat the current one by 10 % of U H (module hil.supervisor)
  oracle_horizon_s: 60.0  # the oracle scores 60 s ahead: a turn to look pays off only after the turn, a frame and the latency
candidates:
  model: dynamics
  turn_primitives_deg: [-60.0, -30.0, 30.0, 60.0]
blend:
  transition_time_s: 3.0
  threshold: 0.05       # stick deflection tau_h_min
  joystick_timeout_s: 0.5
operator:
  model: dock           # the simple operator model steering toward a dock point
  start_s: 128.0        # takes the joystick [s]: 80 s after the alert
  dock: [172.0, -92.0]  # a berth 8 m off the west quay face (E = -100) [N, E]
  approach_speed_m_s: 1.1
  release_radius_m: 4.0
  release_s: 255.0      # lets go at the latest here [s]
roc:
  width: 1280
  gif_width: 640
  frame_s: 1.2
perception:             # candidates all around the vessel, gated metrically on the BEV fused from the
  mode: bev             # LiDAR, the radar and the camera (camera: the paper's pixel-margin gating; docs/safety.md)
  sensors:              # range sensors (lookout.sensors.config: keys and ranges)
    lidar: {resolution_deg: 1.0, rate_hz: 5.0}
