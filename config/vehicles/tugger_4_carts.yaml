# Tugger train: a differential-drive tugger pulling/pushing four single-axle carts, every hitch
# off-axle (0.4 m behind each axle). A plausible industrial example (not a measured vehicle), for
# the N-trailer limits and the safety envelope (docs/safety_envelope.md):
#   rosrun auriga_trailers compute_limits config/vehicles/tugger_4_carts.yaml
# In reverse every off-axle hitch multiplies the tractor's swing needed to change the last cart's
# curvature by L_i / Lh_{i-1} (about 3 here, 37 over the train): the paper's fixed bound is tiny
# (lock to lock at any wheel speed must stay inside), the envelope's is most of the steady state.
name: tugger_4_carts
description: Tugger (differential) + four carts 1.2-1.5 m, off-axle hitches 0.4 m, 50 deg limits

tractor:
  type: differential        # wheels or tracks, turns on the spot
  max_curvature: .inf       # [1/m]
  hitch_offset: 0.4         # [m] axle midpoint to the tow hitch, behind
  track_width: 0.6          # [m]
  max_track_speed: 1.5      # [m/s]
  motor_time_constant: 0.10 # [s]
  control_period: 0.01      # [s]
  body: {front: 0.9, rear: 0.5, width: 0.8, height: 1.2}   # [m]

trailers:                   # from the tractor backwards
  - name: cart_1
    length: 1.2             # [m] front hitch (drawbar eye) to axle
    hitch_offset: 0.4       # [m] axle to rear hitch (off-axle)
    hitch_limit: 50.0       # [deg] drawbar against the cart in front
    body: {front: 0.9, rear: 0.3, width: 0.8, height: 1.0}
  - name: cart_2
    length: 1.5
    hitch_offset: 0.4
    hitch_limit: 50.0
    body: {front: 1.1, rear: 0.3, width: 0.8, height: 1.0}
  - name: cart_3
    length: 1.3
    hitch_offset: 0.4
    hitch_limit: 50.0
    body: {front: 1.0, rear: 0.3, width: 0.8, height: 1.0}
  - name: cart_4
    length: 1.4
    hitch_offset: 0.0       # [m] nothing is hitched behind it
    hitch_limit: 50.0
    body: {front: 1.0, rear: 0.4, width: 0.8, height: 1.0}

transient:                  # the paper's fixed-bound refinement (curvature_limits.h)
  speed: 0.5                # [m/s] leading-unit speed of the lock-to-lock manoeuvre
  wheel_rate: 240.0         # [deg/s]
  wheel_limit: 60.0         # [deg] theta_m
  settle_distance: 15.0     # [m]
  margin: 0.0               # [deg]
  tolerance: 2.0e-4         # [1/m]

envelope:                   # runtime safety envelope (safety_envelope.h), defaults of the code
  margin: 2.0               # [deg] no hitch comes closer to its limit
  allowance: 1.5            # [deg] kept inside the margin by the prediction (sensor error at
                            # large angles, loop timing): it predicts margin + allowance
  lock_slack: 1.5           # [deg] full lock's steady state keeps margin + allowance + this
  recovery_depth: 0.5       # [deg] how far a recovery from a plant that left the model may go
  wheel_rate: 600.0         # [deg/s] the driver's swing in compute_limits' lock-to-lock test

reverse:
  on_axle_gain: 2.5         # k*L of the on-axle law (no on-axle hitch here)
