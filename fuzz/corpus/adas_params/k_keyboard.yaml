kkeyboard:
  steer_step_deg: 3.0
  release_delay: 0.6
  return_time: 0.25
  pedal_step: 0.1
  publish_rate: 100.0
