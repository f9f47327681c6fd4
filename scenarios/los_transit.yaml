# Harbour transit by LOS: four waypoints (legs 100 m, 70 m and 60 m; turns of
# about 75 deg and 50 deg) at the nominal 2 kn, the last leg at the anomaly
# speed 1 kn, in a light current. At the end the controller holds station at
# the last waypoint. Targets (issue 2): every waypoint reached, cross-track
# RMS < 1.5 m, no thrust or azimuth-rate limit violated.
name: los_transit
description: 4-waypoint harbour path at 2 kn (last leg 1 kn), LOS with R = 7.5 m and lookahead 10 m
duration_s: 320.0
dt_s: 0.05            # 20 Hz control
plant_substeps: 1
seed: 11
initial:
  north_m: 0.0
  east_m: 0.0
  heading_deg: 0.0
current:
  speed_m_s: 0.1
  from_deg: 45.0
sensors:
  gnss_rate_hz: 5.0
  gnss_noise_std_m: 0.05
  compass_rate_hz: 10.0
  compass_noise_std_deg: 0.2
control:
  mode: path
  waypoints:          # [north, east] in {n} [m]
    - [0.0, 0.0]
    - [100.0, 0.0]
    - [118.0, 68.0]
    - [84.0, 117.0]
  speed_kn: [2.0, 2.0, 1.0]
  acceptance_radius_m: 7.5
  lookahead_m: 10.0
