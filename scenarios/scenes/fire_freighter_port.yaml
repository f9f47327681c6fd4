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
