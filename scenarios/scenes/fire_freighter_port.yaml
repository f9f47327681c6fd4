# Synthetic harbour scene 'fire_freighter_port' (lookout.scenes; format in docs/scenes.md).
# World NED [m]: N north, E east; pose = [N, E, heading_deg].
name: fire_freighter_port
description: 'Fire and black smoke on the deck of a moored freighter to port. Basin: industrial quay with a moored freighter;
  light: overcast.'
seed: 14
camera: default
pose: [30, -75, -20]
sky:
  zenith: [150, 156, 164]
  horizon: [196, 198, 200]
water:
  colour: [52, 64, 68]
  ripple_amplitude: 0.09
  ripple_scale_m: 1.4
  ripple_heading_deg: 140
light: {sun_elevation_deg: 30, sun_azimuth_deg: 200, brightness: 0.9, ambient: 0.75}
haze: {visibility_m: 700}
skyline:
  distance_m: 800
  height_m: 45
  colour: [104, 112, 112]
quays:
- polygon: [[-300, -120], [260, -120], [260, -400], [-300, -400]]
  height_m: 2.4
  colour: [136, 136, 132]
  wall_colour: [88, 88, 86]
- polygon: [[260, -400], [450, -400], [450, 400], [260, 400]]
  height_m: 2.0
- polygon: [[-300, 90], [260, 90], [260, 400], [-300, 400]]
  height_m: 1.6
buildings:
- polygon: [[10, -130], [110, -130], [110, -175], [10, -175]]
  height_m: 16
  colour: '#8f9596'
  roof_colour: dark_grey
- polygon: [[120, -128], [180, -128], [180, -160], [120, -160]]
  height_m: 12
  colour: '#5e6f7c'
  roof_colour: dark_grey
- polygon: [[275, -90], [320, -90], [320, 10], [275, 10]]
  height_m: 20
  colour: '#9aa0a2'
  roof_colour: dark_grey
- polygon: [[272, 20], [300, 20], [300, 70], [272, 70]]
  height_m: 11
  colour: '#b04a36'
  roof_colour: dark_grey
  roof: gable
- polygon: [[60, 100], [110, 100], [110, 130], [60, 130]]
  height_m: 8
  colour: '#c9c2ae'
  roof_colour: dark_grey
  roof: gable
- polygon: [[268.775, -43.05], [271.225, -43.05], [271.225, -36.95], [268.775, -36.95]]
  height_m: 5.2
  colour: rust
  roof_colour: rust
- polygon: [[268.775, -36.05], [271.225, -36.05], [271.225, -29.95], [268.775, -29.95]]
  height_m: 2.6
  colour: '#2f5d8a'
  roof_colour: '#2f5d8a'
- polygon: [[268.775, -29.05], [271.225, -29.05], [271.225, -22.95], [268.775, -22.95]]
  height_m: 5.2
  colour: '#3d6b4f'
  roof_colour: '#3d6b4f'
- polygon: [[272.775, -3.05], [275.225, -3.05], [275.225, 3.05], [272.775, 3.05]]
  height_m: 7.800000000000001
  colour: '#b8553a'
  roof_colour: '#b8553a'
- polygon: [[272.775, 3.95], [275.225, 3.95], [275.225, 10.05], [272.775, 10.05]]
  height_m: 2.6
  colour: white
  roof_colour: white
- polygon: [[186.95, -127.225], [193.05, -127.225], [193.05, -124.775], [186.95, -124.775]]
  height_m: 5.2
  colour: '#2f5d8a'
  roof_colour: '#2f5d8a'
- polygon: [[196.95, -127.225], [203.05, -127.225], [203.05, -124.775], [196.95, -124.775]]
  height_m: 2.6
  colour: rust
  roof_colour: rust
- polygon: [[226.95, -127.225], [233.05, -127.225], [233.05, -124.775], [226.95, -124.775]]
  height_m: 5.2
  colour: '#3d6b4f'
  roof_colour: '#3d6b4f'
- polygon: [[-20.12, -121.62], [-19.88, -121.62], [-19.88, -121.38], [-20.12, -121.38]]
  height_m: 8.0
  colour: [55, 58, 62]
  roof_colour: [55, 58, 62]
- polygon: [[19.88, -121.62], [20.12, -121.62], [20.12, -121.38], [19.88, -121.38]]
  height_m: 8.0
  colour: [55, 58, 62]
  roof_colour: [55, 58, 62]
- polygon: [[59.88, -121.62], [60.12, -121.62], [60.12, -121.38], [59.88, -121.38]]
  height_m: 8.0
  colour: [55, 58, 62]
  roof_colour: [55, 58, 62]
- polygon: [[99.88, -121.62], [100.12, -121.62], [100.12, -121.38], [99.88, -121.38]]
  height_m: 8.0
  colour: [55, 58, 62]
  roof_colour: [55, 58, 62]
- polygon: [[139.88, -121.62], [140.12, -121.62], [140.12, -121.38], [139.88, -121.38]]
  height_m: 8.0
  colour: [55, 58, 62]
  roof_colour: [55, 58, 62]
- polygon: [[179.88, -121.62], [180.12, -121.62], [180.12, -121.38], [179.88, -121.38]]
  height_m: 8.0
  colour: [55, 58, 62]
  roof_colour: [55, 58, 62]
- polygon: [[219.88, -121.62], [220.12, -121.62], [220.12, -121.38], [219.88, -121.38]]
  height_m: 8.0
  colour: [55, 58, 62]
  roof_colour: [55, 58, 62]
boats:
- position: [80, -112]
  heading_deg: 0
  length_m: 45
  beam_m: 9.0
  hull_colour: '#2a3a4e'
  cabin_colour: white
  freeboard_m: 3.0
  cabin_height_m: 5.0
- position: [200, -115]
  heading_deg: 180
  length_m: 18
  beam_m: 5.0
  hull_colour: '#7c2a22'
  cabin_colour: white
  freeboard_m: 1.6
  cabin_height_m: 2.4
- position: [150, 86]
  heading_deg: 0
  length_m: 9
  beam_m: 3.0
  hull_colour: white
  cabin_colour: white
buoys:
- position: [180, -20]
  colour: yellow
piers: []
hazards:
- kind: fire
  position: [92, -110]
  size_m: 4.5
  smoke_height_m: 20
  colour: [40, 38, 38]
ground_truth: {safe_side: starboard, avoid_radius_m: 35, notes: 'Fire on the deck of the freighter moored at the port-side
    quay; keep to starboard, upwind if possible.'}
