# The closed alert -> fallback -> override demo (semantic-lookout demo, make demo).
# milliAmpere1 transits north at 2 kn along E = 32 through the synthetic harbour
# scene 'harbour_demo_fire'; a boat burns at the head of the pier at N = 158, at
# (165, 42), 10 m east of the lane. At t = 48 s the anomaly alert is raised
# (scripted; a late detection): the vessel is near (148, 32), the fire about
# 20 m away on the starboard bow (29 deg, in view at the right edge of the
# camera). The supervisor renders the camera, segments the water, generates the
# candidates, lets the selector choose once and freezes the choice in the world;
# the vessel holds station at the alert pose for the modelled decision latency
# (8 s, a sub-10 s model), then follows the chosen path at 1 kn by LOS. With the
# ground-truth oracle (largest standoff after 30 s at 1 kn) the choice is the
# candidate farthest to port (id 2, about 35 deg to port): it turns away from the
# fire, while station keeping and the forward candidates would not gain
# distance. (The geometry is forced: a hazard in the camera's view is at most
# 35 deg off the bow and so are the candidates, so a 15 m maneuver can only gain
# standoff on a hazard closer than about 22 m.) At t = 92 s the operator takes
# the joystick (50 % at once, 100 % after T = 3 s), brings the vessel to a berth
# at the west quay and lets go; autonomy holds T, then phases back in over T and
# keeps station where the operator left the vessel (the alert is still active,
# so the voyage plan is not resumed). The voyage plan is never modified.
# Sections scene/alert/selector/supervisor/blend/operator/roc are read by
# hil.studies.demo; everything else is a closed-loop scenario (hil.loop.scenario).
name: demo_harbour
description: LOS transit at 2 kn, fire alert at close range on the starboard bow, one fallback decision (offline oracle by default, a path to port), operator docks at the west quay
duration_s: 240.0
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
blend:
  transition_time_s: 3.0
  threshold: 0.05       # stick deflection tau_h_min
  joystick_timeout_s: 0.5
operator:
  model: dock           # the simple operator model steering toward a dock point
  start_s: 92.0         # takes the joystick [s]
  dock: [172.0, -92.0]  # a berth 8 m off the west quay face (E = -100) [N, E]
  approach_speed_m_s: 1.1
  release_radius_m: 4.0
  release_s: 225.0      # lets go at the latest here [s]
roc:
  width: 1280
  gif_width: 640
  frame_s: 1.2
