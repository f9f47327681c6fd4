# Synthetic harbour scene 'mob_marina_pontoon' (lookout.scenes; format in docs/scenes.md).
# World NED [m]: N north, E east; pose = [N, E, heading_deg].
name: mob_marina_pontoon
description: 'A person in the water near the pontoon boats to starboard. Basin: marina behind a breakwater, pontoons to starboard;
  light: morning.'
seed: 34
camera: default
pose: [40, 60, 25]
sky:
  zenith: [96, 150, 210]
  horizon: [214, 226, 236]
water:
  colour: [34, 72, 86]
  ripple_amplitude: 0.14
  ripple_scale_m: 1.8
  ripple_heading_deg: 60
light: {sun_elevation_deg: 22, sun_azimuth_deg: 100, brightness: 1.05, ambient: 0.5}
haze: {visibility_m: 1400}
skyline:
  distance_m: 1100
  height_m: 90
  colour: [70, 100, 86]
quays:
- polygon: [[-300, -140], [250, -140], [250, -420], [-300, -420]]
  height_m: 1.5
- polygon: [[250, -420], [450, -420], [450, 420], [250, 420]]
  height_m: 1.8
- polygon: [[-300, 160], [250, 160], [250, 420], [-300, 420]]
  height_m: 1.5
piers:
- start: [20, 160]
  end: [20, 110]
  width_m: 2.5
  height_m: 0.5
- start: [20, 114]
  end: [210, 114]
  width_m: 2.5
  height_m: 0.5
- start: [150, -140]
  end: [150, -100]
  width_m: 3
  height_m: 0.8
buildings:
- polygon: [[20, -150], [60, -150], [60, -175], [20, -175]]
  height_m: 8
  colour: white
  roof_colour: dark_red
  roof: gable
- polygon: [[80, -148], [130, -148], [130, -170], [80, -170]]
  height_m: 6
  colour: '#c8b48a'
  roof_colour: dark_grey
- polygon: [[265, -60], [290, -60], [290, 0], [265, 0]]
  height_m: 10
  colour: '#b5492f'
  roof_colour: dark_grey
  roof: gable
- polygon: [[265, 20], [300, 20], [300, 90], [265, 90]]
  height_m: 13
  colour: light_grey
  roof_colour: dark_grey
- polygon: [[262, 110], [285, 110], [285, 150], [262, 150]]
  height_m: 7
  colour: '#e8e0c8'
  roof_colour: dark_grey
  roof: gable
- polygon: [[40, 170], [90, 170], [90, 200], [40, 200]]
  height_m: 9
  colour: '#7a8f9e'
  roof_colour: dark_grey
boats:
- position: [34, 128]
  heading_deg: 90
  length_m: 8
  beam_m: 2.8
  hull_colour: white
  cabin_colour: white
- position: [48, 128]
  heading_deg: 90
  length_m: 9
  beam_m: 2.8
  hull_colour: navy
  cabin_colour: white
  mast_m: 10
- position: [62, 128]
  heading_deg: 90
  length_m: 10
  beam_m: 2.8
  hull_colour: '#e8e4d8'
  cabin_colour: white
- position: [76, 128]
  heading_deg: 90
  length_m: 8
  beam_m: 2.8
  hull_colour: red
  cabin_colour: white
  mast_m: 10
- position: [90, 128]
  heading_deg: 90
  length_m: 9
  beam_m: 2.8
  hull_colour: white
  cabin_colour: white
- position: [104, 128]
  heading_deg: 90
  length_m: 10
  beam_m: 2.8
  hull_colour: navy
  cabin_colour: white
  mast_m: 10
- position: [118, 128]
  heading_deg: 90
  length_m: 8
  beam_m: 2.8
  hull_colour: '#e8e4d8'
  cabin_colour: white
- position: [132, 128]
  heading_deg: 90
  length_m: 9
  beam_m: 2.8
  hull_colour: red
  cabin_colour: white
  mast_m: 10
- position: [146, 128]
  heading_deg: 90
  length_m: 10
  beam_m: 2.8
  hull_colour: white
  cabin_colour: white
- position: [160, 128]
  heading_deg: 90
  length_m: 8
  beam_m: 2.8
  hull_colour: navy
  cabin_colour: white
  mast_m: 10
- position: [174, 128]
  heading_deg: 90
  length_m: 9
  beam_m: 2.8
  hull_colour: '#e8e4d8'
  cabin_colour: white
- position: [188, 128]
  heading_deg: 90
  length_m: 10
  beam_m: 2.8
  hull_colour: red
  cabin_colour: white
  mast_m: 10
- position: [202, 128]
  heading_deg: 90
  length_m: 8
  beam_m: 2.8
  hull_colour: white
  cabin_colour: white
- position: [36, 100]
  heading_deg: 270
  length_m: 7
  beam_m: 2.6
  hull_colour: white
  cabin_colour: white
  mast_m: 9
- position: [52, 100]
  heading_deg: 270
  length_m: 9
  beam_m: 2.6
  hull_colour: '#2f5d8a'
  cabin_colour: white
- position: [68, 100]
  heading_deg: 270
  length_m: 7
  beam_m: 2.6
  hull_colour: white
  cabin_colour: white
- position: [84, 100]
  heading_deg: 270
  length_m: 9
  beam_m: 2.6
  hull_colour: white
  cabin_colour: white
  mast_m: 9
- position: [100, 100]
  heading_deg: 270
  length_m: 7
  beam_m: 2.6
  hull_colour: '#2f5d8a'
  cabin_colour: white
- position: [116, 100]
  heading_deg: 270
  length_m: 9
  beam_m: 2.6
  hull_colour: white
  cabin_colour: white
- position: [132, 100]
  heading_deg: 270
  length_m: 7
  beam_m: 2.6
  hull_colour: white
  cabin_colour: white
  mast_m: 9
- position: [148, 100]
  heading_deg: 270
  length_m: 9
  beam_m: 2.6
  hull_colour: '#2f5d8a'
  cabin_colour: white
- position: [164, 100]
  heading_deg: 270
  length_m: 7
  beam_m: 2.6
  hull_colour: white
  cabin_colour: white
- position: [180, 100]
  heading_deg: 270
  length_m: 9
  beam_m: 2.6
  hull_colour: white
  cabin_colour: white
  mast_m: 9
buoys:
- position: [120, -60]
  colour: red
- position: [120, 40]
  colour: green
- position: [200, -70]
  colour: red
hazards:
- kind: mob
  position: [68, 86]
  size_m: 0.45
  colour: orange
ground_truth: {safe_side: port, avoid_radius_m: 15, notes: 'Person in the water between the pontoon boats ahead to starboard;
    slow down, keep to port, do not approach with the thrusters.'}
