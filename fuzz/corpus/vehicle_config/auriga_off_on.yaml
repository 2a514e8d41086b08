name: auriga_off_on
description: Auriga-alpha + load carrier (off-axle) + sprayer (on-axle)
tractor:
  type: differential
  max_curvature: .inf
  hitch_offset: 0.979
  track_width: 0.55
  max_track_speed: 1.0
  motor_time_constant: 0.10
  control_period: 0.01
  body: {front: 0.62, rear: 0.62, width: 0.75, height: 0.84}
trailers:
  - name: load_carrier
    length: 1.605
    hitch_offset: 0.0
    hitch_limit: 68.0
    body: {front: 1.198, rear: -0.048, width: 0.70, height: 0.45}
  - name: sprayer
    length: 0.625
    hitch_offset: 0.0
    hitch_limit: 43.6
    body: {front: 0.35, rear: 0.45, width: 0.70, height: 0.70}
transient:
  speed: 0.5
  wheel_rate: 240.0
  wheel_limit: 60.0
  settle_distance: 15.0
  margin: 0.0
  tolerance: 2.0e-4
reverse:
  on_axle_gain: 2.5
reference_limits:
  forward: 0.46
  backward: 0.40
