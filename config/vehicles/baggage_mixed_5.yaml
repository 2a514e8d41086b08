# Baggage tug with four carts, hitches off, on, off, on: carts 2 and 4 are hitched on the axle of
# the cart in front (as in the paper's Figure 1 road trains and the Auriga off/on setup), carts 1
# and 3 off-axle. A plausible example (not a measured vehicle). In reverse the set-point crosses
# two on-axle hitches, each steered by the proportional law with its reference's rate fed forward
# (kinematics.h, SetpointPropagator):
#   rosrun auriga_trailers compute_limits config/vehicles/baggage_mixed_5.yaml
name: baggage_mixed_5
description: Baggage tug (differential) + four carts, hitches off/on/off/on, 60 deg limits

tractor:
  type: differential
  max_curvature: .inf
  hitch_offset: 0.5         # [m] axle to tow hitch
  track_width: 0.7
  max_track_speed: 1.5
  motor_time_constant: 0.10
  control_period: 0.01
  body: {front: 1.0, rear: 0.6, width: 1.0, height: 1.3}

trailers:
  - name: cart_1
    length: 1.6             # [m] drawbar eye to axle
    hitch_offset: 0.0       # [m] cart 2 hitched on this axle (on-axle)
    hitch_limit: 60.0
    body: {front: 1.2, rear: 0.4, width: 1.0, height: 1.1}
  - name: cart_2
    length: 1.2
    hitch_offset: 0.5       # [m] cart 3 hitched 0.5 m behind this axle (off-axle)
    hitch_limit: 60.0
    body: {front: 0.8, rear: 0.5, width: 1.0, height: 1.1}
  - name: cart_3
    length: 1.4
    hitch_offset: 0.0       # [m] cart 4 on-axle
    hitch_limit: 60.0
    body: {front: 1.0, rear: 0.4, width: 1.0, height: 1.1}
  - name: cart_4
    length: 1.2
    hitch_offset: 0.0       # [m] nothing behind
    hitch_limit: 60.0
    body: {front: 0.8, rear: 0.4, width: 1.0, height: 1.1}

transient:
  speed: 0.5
  wheel_rate: 240.0
  wheel_limit: 60.0
  settle_distance: 15.0
  margin: 0.0
  tolerance: 2.0e-4

envelope:
  margin: 2.0
  allowance: 1.5
  lock_slack: 1.5
  recovery_depth: 0.5
  wheel_rate: 600.0

reverse:
  on_axle_gain: 2.5         # k*L_i of both on-axle laws (> 1)
