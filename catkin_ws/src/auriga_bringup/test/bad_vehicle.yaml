# A vehicle with a negative trailer length: must be refused with the key named.
tractor: {type: differential, max_curvature: .inf, hitch_offset: 0.6}
trailers:
  - {name: cart, length: -1.0, hitch_offset: 0.0, hitch_limit: 60.0}
