tractor: {type: differential, max_curvature: .inf, hitch_offset: 0.5, [x]: 1}
trailers:
  - {name: a, length: 1.0, hitch_offset: 0.0, hitch_limit: 60}
