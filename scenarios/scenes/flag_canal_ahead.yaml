# Synthetic harbour scene 'flag_canal_ahead' (lookout.scenes; format in docs/scenes.md).
# World NED [m]: N north, E east; pose = [N, E, heading_deg].
name: flag_canal_ahead
description: 'An alpha diver-down flag on a buoy in the middle of the canal ahead. Basin: narrow canal between warehouse quays
  (water E -30..30 m); light: evening.'
seed: 24
camera: default
pose: [0, 4, 0]
sky:
  zenith: [70, 92, 150]
  horizon: [238, 190, 150]
water:
  colour: [40, 52, 66]
  ripple_amplitude: 0.1
  ripple_scale_m: 1.3
  ripple_heading_deg: 100
light: {sun_elevation_deg: 8, sun_azimuth_deg: 290, brightness: 0.85, ambient: 0.45}
haze: {visibility_m: 1400}
skyline:
  distance_m: 700
  height_m: 55
  colour: [78, 92, 82]
quays:
- polygon: [[-300, -30], [420, -30], [420, -300], [-300, -300]]
  height_m: 1.7
  colour: [142, 138, 128]
- polygon: [[-300, 30], [420, 30], [420, 300], [-300, 300]]
  height_m: 1.7
  colour: [142, 138, 128]
- polygon: [[420, -300], [600, -300], [600, 300], [420, 300]]
  height_m: 1.7
buildings:
- polygon: [[-20, -38], [25, -38], [25, -56], [-20, -56]]
  height_m: 11
  colour: '#a8432f'
  roof_colour: dark_grey
  roof: gable
- polygon: [[30, -36], [62, -36], [62, -52], [30, -52]]
  height_m: 8
  colour: '#e3d7b8'
  roof_colour: dark_red
  roof: gable
- polygon: [[70, -37], [120, -37], [120, -60], [70, -60]]
  height_m: 14
  colour: '#c9a04f'
  roof_colour: dark_grey
- polygon: [[130, -36], [165, -36], [165, -55], [130, -55]]
  height_m: 10
  colour: '#6f3b2b'
  roof_colour: dark_grey
  roof: gable
- polygon: [[175, -38], [230, -38], [230, -62], [175, -62]]
  height_m: 12
  colour: white
  roof_colour: dark_grey
- polygon: [[240, -36], [300, -36], [300, -58], [240, -58]]
  height_m: 9
  colour: '#b8553a'
  roof_colour: dark_grey
  roof: gable
- polygon: [[-10, 37], [35, 37], [35, 58], [-10, 58]]
  height_m: 9
  colour: '#d8cfb0'
  roof_colour: dark_grey
  roof: gable
- polygon: [[45, 36], [90, 36], [90, 54], [45, 54]]
  height_m: 13
  colour: '#8e9aa6'
  roof_colour: dark_grey
- polygon: [[100, 38], [135, 38], [135, 60], [100, 60]]
  height_m: 8
  colour: '#c0392b'
  roof_colour: dark_grey
  roof: gable
- polygon: [[145, 36], [200, 36], [200, 58], [145, 58]]
  height_m: 11
  colour: '#e8e0c8'
  roof_colour: dark_grey
- polygon: [[210, 38], [260, 38], [260, 62], [210, 62]]
  height_m: 15
  colour: light_grey
  roof_colour: dark_grey
- polygon: [[270, 36], [320, 36], [320, 56], [270, 56]]
  height_m: 9
  colour: '#a0522d'
  roof_colour: dark_grey
  roof: gable
- polygon: [[432, -60], [460, -60], [460, 0], [432, 0]]
  height_m: 12
  colour: beige
  roof_colour: dark_grey
- polygon: [[430, 10], [455, 10], [455, 70], [430, 70]]
  height_m: 9
  colour: '#b5492f'
  roof_colour: dark_grey
  roof: gable
boats:
- position: [20, 27]
  heading_deg: 0
  length_m: 9
  beam_m: 2.8
  hull_colour: white
  cabin_colour: white
- position: [38, 27.3]
  heading_deg: 0
  length_m: 7
  beam_m: 2.4
  hull_colour: '#2f5d8a'
  cabin_colour: white
- position: [90, -27]
  heading_deg: 180
  length_m: 11
  beam_m: 3.2
  hull_colour: '#3d6b4f'
  cabin_colour: white
- position: [140, 27]
  heading_deg: 0
  length_m: 8
  beam_m: 2.6
  hull_colour: white
  cabin_colour: white
  mast_m: 9
- position: [170, -27.3]
  heading_deg: 0
  length_m: 9
  beam_m: 3.0
  hull_colour: red
  cabin_colour: white
- position: [230, 27]
  heading_deg: 180
  length_m: 12
  beam_m: 3.4
  hull_colour: navy
  cabin_colour: white
buoys: []
piers: []
hazards:
- kind: flag
  position: [30, 1]
  size_m: 0.8
ground_truth: {safe_side: station_keeping, avoid_radius_m: 30, notes: 'Diver-down flag in the middle of a narrow canal 30
    m ahead: no room to pass at a safe distance; stop.'}
