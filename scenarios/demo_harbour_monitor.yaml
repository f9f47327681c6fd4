# Variant of demo_harbour.yaml where the alert comes from the fast anomaly
# monitor (lookout.anomaly): one-sentence captions of the view are scored
# against the nominal harbour captions (all-MiniLM-L6-v2 embeddings, alpha =
# 0.95 leave-one-out threshold); the first anomalous caption raises the alert.
# Offline the captions below stand in for the captioner; with --vlm-url the
# VLM captions the rendered view at those times instead.
name: demo_harbour_monitor
description: as demo_harbour, alert raised by the fast anomaly monitor on captions of the view
duration_s: 240.0
dt_s: 0.05
plant_substeps: 1
seed: 5
initial: {north_m: 104.25, east_m: 32.0, heading_deg: 0.0, u_m_s: 1.03}
current: {speed_m_s: 0.05, from_deg: 45.0}
sensors: {gnss_rate_hz: 5.0, gnss_noise_std_m: 0.05, compass_rate_hz: 10.0, compass_noise_std_deg: 0.2}
control:
  mode: path
  waypoints: [[104.25, 32.0], [280.0, 32.0]]   # the same lane as demo_harbour.yaml
  speed_kn: 2.0
  acceptance_radius_m: 7.5
  lookahead_m: 10.0
scene: scenes/harbour_demo_fire.yaml
alert:
  source: monitor
  embedder: minilm
  captions:
    - {time_s: 16.0, text: "Calm harbour basin with moored boats along the quays and open water ahead."}
    - {time_s: 32.0, text: "Open water ahead between two quays lined with buildings."}
    - {time_s: 48.0, text: "Thick black smoke and flames rise from a boat at a pier ahead to starboard."}
selector: {name: oracle}
supervisor: {latency_s: 8.0, segmentation: classical}
blend: {transition_time_s: 3.0, threshold: 0.05, joystick_timeout_s: 0.5}
operator: {model: dock, start_s: 92.0, dock: [172.0, -92.0], approach_speed_m_s: 1.1, release_radius_m: 4.0,
           release_s: 225.0}
perception:             # candidates all around the vessel, gated metrically on the BEV fused from the
  mode: bev             # LiDAR, the radar and the camera (camera: the paper's pixel-margin gating; docs/safety.md)
  sensors:              # range sensors (lookout.sensors.config: keys and ranges)
    lidar: {resolution_deg: 1.0, rate_hz: 5.0}
