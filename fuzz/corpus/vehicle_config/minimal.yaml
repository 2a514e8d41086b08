tractor:
  type: ackermann
  max_curvature: 0.5
  hitch_offset: 0.6
  wheelbase: 1.2
trailers:
  - {name: a, length: 1.0, hitch_offset: 0.3, hitch_limit: 68.0}
  - {name: b, length: 0.8, hitch_offset: 0.0, hitch_limit: 40.0}
