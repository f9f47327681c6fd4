# The late-operator demo (demo_harbour_late_operator.yaml: alert at 48 s, operator at
# 128 s) with dynamics-aware candidates: the anchor is the predicted stopping point
# (braking from 2 kn under DP for the decision latency), every candidate is gated and
# drawn along its predicted track, and the oracle scores the predicted tracks
# (docs/fallback.md). One decision, as in the paper.
#   semantic-lookout demo --scenario scenarios/demo_harbour_dynamics.yaml --out out/demo_dynamics
name: demo_harbour_dynamics
description: the late-operator demo with dynamics-aware candidates (predicted stopping point and tracks), one decision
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
candidates:
  model: dynamics       # predicted tracks (hil.supervisor.predict); 'straight' is the paper's set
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
