# Station keeping (DP) after a disturbance: the vessel starts 5 m north and
# 5 m east of the set-point, 20 deg off its heading, in a 0.2 m/s current
# from the east, and holds for 180 s. Targets (issue 2): position error RMS
# < 0.5 m and heading error RMS < 2 deg over the last 60 s.
name: dp_hold
description: DP hold against a 0.2 m/s current from the east, from a 5 m / 5 m / 20 deg offset
duration_s: 180.0
dt_s: 0.05            # 20 Hz control
plant_substeps: 1
seed: 7
initial:
  north_m: 5.0
  east_m: 5.0
  heading_deg: 20.0
current:
  speed_m_s: 0.2
  from_deg: 90.0      # from the east (water moves west)
sensors:              # RTK-class GNSS and a fluxgate/GNSS compass
  gnss_rate_hz: 5.0
  gnss_noise_std_m: 0.05
  compass_rate_hz: 10.0
  compass_noise_std_deg: 0.2
control:
  mode: dp
  setpoint:
    north_m: 0.0
    east_m: 0.0
    heading_deg: 0.0
