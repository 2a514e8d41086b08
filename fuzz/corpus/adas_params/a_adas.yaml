aadas:
  assist: true
  control_period: 0.01
  max_speed: 0.5
  wheel_limit_deg: 60.0
  forward_limit: 0.0
  backward_limit: 0.0
  unaided_max_curvature: 1.0
  controls_timeout: 0.2
  hitch_timeout: 0.2
  hitch_stop_margin_deg: 0.0
  hitch_sensor_range_deg: 90.0
  wheel_tolerance_deg: 2.0
  standstill_time: 0.3
  pedal_release: 0.05
  hitch_stuck_deg: 2.0
