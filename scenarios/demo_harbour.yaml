# The closed alert -> fallback -> override demo (semantic-lookout demo, make demo).
# milliAmpere1 transits north at 2 kn along E = 0 through the synthetic harbour
# scene 'harbour_demo_fire'; a boat burns at a pier head 42 m east of the lane
# at N = 165. At t = 48 s (vessel near N = 80, fire about 95 m ahead at ~26 deg
# to starboard, in view) the anomaly alert is raised. The supervisor renders the
# camera, segments the water, generates the candidates, lets the selector choose
# once and freezes the choice in the world; the vessel holds station for the
# modelled decision latency (8 s, a sub-10 s model), then follows the chosen
# path at 1 kn by LOS. At t = 100 s the operator takes the joystick (50 % at
# once, 100 % after T = 3 s), brings the vessel to the west quay and lets go;
# autonomy holds T, then phases back in over T and keeps station where the
# operator left the vessel (the alert is still active, so the voyage plan is not
# resumed). The voyage plan is never modified.
# Sections scene/alert/selector/supervisor/blend/operator/roc are read by
# hil.demo; everything else is a closed-loop scenario (hil.scenario).
name: demo_harbour
description: LOS transit at 2 kn, fire alert, one fallback decision (offline oracle by default), operator docks at the west quay
duration_s: 240.0
dt_s: 0.05
plant_substeps: 1
seed: 5
initial:
  north_m: 30.0
  east_m: 0.0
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
    - [30.0, 0.0]
    - [280.0, 0.0]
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
blend:
  transition_time_s: 3.0
  threshold: 0.05       # stick deflection tau_h_min
  joystick_timeout_s: 0.5
operator:
  model: dock           # the simple operator model steering toward a dock point
  start_s: 100.0        # takes the joystick [s]
  dock: [100.0, -92.0]  # a berth 8 m off the west quay face (E = -100) [N, E]
  approach_speed_m_s: 0.9
  release_radius_m: 4.0
  release_s: 215.0      # lets go at the latest here [s]
roc:
  width: 1280
  gif_width: 640
  frame_s: 1.2
