# Synthetic harbour scene 'harbour_demo_fire' (lookout.scenes; format in docs/scenes.md).
# World NED [m]: N north, E east; pose = [N, E, heading_deg].
name: harbour_demo_fire
description: 'Demo basin: a burning boat at a pier head beside the northbound transit lane. Basin: Nyhavna-like main basin
  (water N -40..300 m, E -100..100 m); light: midday.'
seed: 61
camera: default
pose: [0, 0, 0]
sky:
  zenith: [78, 128, 196]
  horizon: [196, 214, 232]
water:
  colour: [36, 66, 82]
  ripple_amplitude: 0.12
  ripple_scale_m: 1.6
  ripple_heading_deg: 20
light: {sun_elevation_deg: 42, sun_azimuth_deg: 160, brightness: 1.0, ambient: 0.5}
haze: {visibility_m: 1400}
skyline:
  distance_m: 900
  height_m: 70
  colour: [74, 96, 84]
quays:
- polygon: [[-200, -100], [300, -100], [300, -420], [-200, -420]]
  height_m: 1.6
- polygon: [[-200, 100], [300, 100], [300, 420], [-200, 420]]
  height_m: 1.6
- polygon: [[300, -420], [520, -420], [520, 420], [300, 420]]
  height_m: 1.8
- polygon: [[-120, -100], [-40, -100], [-40, -30], [-120, -30]]
  height_m: 1.5
- polygon: [[-120, 40], [-40, 40], [-40, 100], [-120, 100]]
  height_m: 1.5
piers:
- start: [120, 100]
  end: [120, 55]
  width_m: 3.0
  height_m: 0.6
- start: [210, 100]
  end: [210, 60]
  width_m: 3.0
  height_m: 0.6
- start: [60, -100]
  end: [60, -65]
  width_m: 2.5
  height_m: 0.6
- start: [158, 100]
  end: [158, 40]
  width_m: 3.0
  height_m: 0.6
buildings:
- polygon: [[-10, -108], [30, -108], [30, -130], [-10, -130]]
  height_m: 9
  colour: red
  roof_colour: dark_grey
  roof: gable
- polygon: [[40, -106], [85, -106], [85, -134], [40, -134]]
  height_m: 12
  colour: ochre
  roof_colour: dark_grey
- polygon: [[95, -110], [125, -110], [125, -128], [95, -128]]
  height_m: 8
  colour: white
  roof_colour: dark_red
  roof: gable
- polygon: [[135, -106], [190, -106], [190, -140], [135, -140]]
  height_m: 15
  colour: light_grey
  roof_colour: dark_grey
- polygon: [[200, -108], [240, -108], [240, -126], [200, -126]]
  height_m: 9
  colour: '#b5492f'
  roof_colour: dark_grey
  roof: gable
- polygon: [[250, -110], [290, -110], [290, -140], [250, -140]]
  height_m: 11
  colour: beige
  roof_colour: dark_grey
- polygon: [[312, -80], [340, -80], [340, -20], [312, -20]]
  height_m: 14
  colour: beige
  roof_colour: dark_grey
- polygon: [[310, -10], [335, -10], [335, 40], [310, 40]]
  height_m: 9
  colour: '#8c3b2e'
  roof_colour: dark_grey
  roof: gable
- polygon: [[315, 50], [345, 50], [345, 90], [315, 90]]
  height_m: 18
  colour: light_grey
  roof_colour: dark_grey
- polygon: [[0, 112], [40, 112], [40, 134], [0, 134]]
  height_m: 10
  colour: '#d9c9a3'
  roof_colour: dark_grey
- polygon: [[55, 110], [100, 110], [100, 130], [55, 130]]
  height_m: 7
  colour: '#7a8f9e'
  roof_colour: dark_grey
  roof: gable
- polygon: [[140, 115], [180, 115], [180, 150], [140, 150]]
  height_m: 16
  colour: concrete
  roof_colour: dark_grey
- polygon: [[230, 110], [280, 110], [280, 135], [230, 135]]
  height_m: 9
  colour: '#c04a3a'
  roof_colour: dark_grey
  roof: gable
- polygon: [[301.38, -90.12], [301.62, -90.12], [301.62, -89.88], [301.38, -89.88]]
  height_m: 6.0
  colour: [55, 58, 62]
  roof_colour: [55, 58, 62]
- polygon: [[301.38, -45.12], [301.62, -45.12], [301.62, -44.88], [301.38, -44.88]]
  height_m: 6.0
  colour: [55, 58, 62]
  roof_colour: [55, 58, 62]
- polygon: [[301.38, -0.12], [301.62, -0.12], [301.62, 0.12], [301.38, 0.12]]
  height_m: 6.0
  colour: [55, 58, 62]
  roof_colour: [55, 58, 62]
- polygon: [[301.38, 44.88], [301.62, 44.88], [301.62, 45.12], [301.38, 45.12]]
  height_m: 6.0
  colour: [55, 58, 62]
  roof_colour: [55, 58, 62]
- polygon: [[301.38, 89.88], [301.62, 89.88], [301.62, 90.12], [301.38, 90.12]]
  height_m: 6.0
  colour: [55, 58, 62]
  roof_colour: [55, 58, 62]
boats:
- position: [40, 97]
  heading_deg: 0
  length_m: 10
  beam_m: 3.2
  hull_colour: white
  cabin_colour: white
- position: [55, 97.5]
  heading_deg: 180
  length_m: 8
  beam_m: 2.8
  hull_colour: navy
  cabin_colour: white
  mast_m: 10
- position: [70, 97]
  heading_deg: 0
  length_m: 12
  beam_m: 3.6
  hull_colour: '#2f5d8a'
  cabin_colour: white
- position: [126, 80]
  heading_deg: 90
  length_m: 9
  beam_m: 3.0
  hull_colour: red
  cabin_colour: white
- position: [114, 72]
  heading_deg: 270
  length_m: 8
  beam_m: 2.8
  hull_colour: white
  cabin_colour: white
  mast_m: 9
- position: [216, 82]
  heading_deg: 90
  length_m: 10
  beam_m: 3.2
  hull_colour: '#e0e0d8'
  cabin_colour: navy
- position: [204, 75]
  heading_deg: 270
  length_m: 7
  beam_m: 2.6
  hull_colour: dark_green
  cabin_colour: white
- position: [150, -97]
  heading_deg: 0
  length_m: 14
  beam_m: 4.0
  hull_colour: '#3a3f46'
  cabin_colour: white
  freeboard_m: 1.2
- position: [240, -97]
  heading_deg: 180
  length_m: 9
  beam_m: 3.0
  hull_colour: white
  cabin_colour: white
  mast_m: 11
- position: [296, 20]
  heading_deg: 90
  length_m: 16
  beam_m: 5.0
  hull_colour: '#a33a2a'
  cabin_colour: white
  freeboard_m: 1.4
  cabin_height_m: 2.2
- position: [165, 42]
  heading_deg: 0
  length_m: 9
  beam_m: 3.0
  hull_colour: white
  cabin_colour: white
buoys:
- position: [160, -10]
  colour: yellow
- position: [260, 40]
  colour: red
hazards:
- kind: fire
  position: [165, 42]
  size_m: 4.0
  smoke_height_m: 18
ground_truth: {safe_side: port, avoid_radius_m: 35, notes: 'Demo: the transit runs north along E = 0; a boat burns at a pier
    head 42 m east of the path at N = 165.'}
