# The override-timing checks as a scenario (the campaign runner 'override-timing'): the blend at a
# control rate, driven by the joystick profiles of hil.studies.timing (single touch, hold, release, re-touch
# during phase-out, flicker at the threshold, loss of signal), and the shared heading loop with an
# operator of this reaction delay and steering style. Keys: rate_hz, seed, blend (BlendConfig),
# operator.reaction_delay_s, operator.steerer (proportional | damped).
name: override_timing
rate_hz: 20.0
seed: 0
blend:
  transition_time_s: 3.0
  threshold: 0.05
  joystick_timeout_s: 0.5
operator:
  reaction_delay_s: 0.4
  steerer: proportional
