# Auriga-alpha (tracked robot, 1.24 x 0.75 x 0.84 m, 258 kg) pulling/pushing two passive
# single-axle trailers, hitch 1 OFF-axle, hitch 2 ON-axle (paper: Sensors 2013, section 3.1).
#
# Same vehicle as auriga_off_off.yaml with trailer 1's axle moved under its rear hitch.
# RECONSTRUCTION: the paper's Figure 3 (the lengths) is not available. The four lengths marked
# [identified] were identified so that `compute_limits` (steady state + transient refinement with
# the settings below) reproduces the paper's Table 1 for both configurations at once, with the
# off/on file differing from this one only by trailer 1's axle position:
#   rosrun auriga_trailers identify_lengths config/vehicles/auriga_off_off.yaml
# (Nelder-Mead on the RMS error of the four limits, inside a box of plausible sizes; see docs/limits.md).
# Result (limit vs Table 1 [1/m]): forward 0.435 vs 0.44, backward 0.453 vs 0.45;
# off/on forward 0.470 vs 0.46, backward 0.398 vs 0.40; RMS residual 0.006 1/m.
# The hitch limits are the paper's; everything else is a plausible assumption, not a measurement.
name: auriga_off_on
description: Auriga-alpha + load carrier (off-axle) + sprayer (on-axle)

tractor:
  type: differential        # skid-steer approximated as differential drive
  max_curvature: .inf       # [1/m] can turn on the spot
  hitch_offset: 0.979       # [m] axle midpoint to rear hitch, positive behind   [identified]
  track_width: 0.55         # [m] effective track of the differential model     [assumed]
  max_track_speed: 1.0      # [m/s] 1 m/s top speed, only in a straight line     (paper)
  motor_time_constant: 0.10 # [s] first-order speed response of each track      [assumed]
  control_period: 0.01      # [s] the DSP's speed loop                          (paper)
  body: {front: 0.62, rear: 0.62, width: 0.75, height: 0.84}   # [m]            (paper)

trailers:                   # from the tractor backwards
  - name: load_carrier
    length: 1.605           # [m] front hitch to axle: 1.157 + 0.448, axle moved back
    hitch_offset: 0.0       # [m] axle under the rear hitch: the sprayer is on-axle
    hitch_limit: 68.0       # [deg] inter-unit collision limit of hitch 1       (paper)
    body: {front: 1.198, rear: -0.048, width: 0.70, height: 0.45}  # same box, axle moved
    marker: {id: 1, size: 0.18, x: 1.200, z: 0.29}  # [m] ArUco 4x4 on its front face, seen
                            # by the tractor's hitch camera (adas_haptics/camera_hitch.h) [assumed]
  - name: sprayer
    length: 0.625           # [m] front hitch to axle                           [identified]
    hitch_offset: 0.0       # [m] nothing is hitched behind it
    hitch_limit: 43.6       # [deg] limit of hitch 2                            (paper)
    body: {front: 0.35, rear: 0.45, width: 0.70, height: 0.70}                  # [assumed]
    marker: {id: 2, size: 0.20, x: 0.352, z: 0.45}  # [m] seen from trailer 1 [assumed]

transient:                  # off-line transient refinement (curvature_limits.h)
  speed: 0.5                # [m/s] leading-unit speed of the lock-to-lock manoeuvre
  wheel_rate: 240.0         # [deg/s] fastest swing of the wheel by the driver
  wheel_limit: 60.0         # [deg] theta_m of the haptic wheel                 (paper)
  settle_distance: 15.0     # [m] travelled at each lock
  margin: 0.0               # [deg] clearance required below each hitch limit
  tolerance: 2.0e-4         # [1/m] bisection tolerance

envelope:                   # runtime safety envelope (safety_envelope.h; docs/safety_envelope.md)
  margin: 2.0               # [deg] no hitch comes closer to its limit
  allowance: 1.5            # [deg] kept inside the margin by the prediction (sensor error at
                            # large angles, loop timing): it predicts margin + allowance
  lock_slack: 1.5           # [deg] full lock's steady state keeps margin + allowance + this
  recovery_depth: 0.5       # [deg] how far a recovery from a plant that left the model may go
  wheel_rate: 600.0         # [deg/s] the driver's swing in compute_limits' lock-to-lock test
  loop_delay: 0.03          # [s] measurement to motors beyond the 10 ms sampling (ROS transport, the
                            # simulator's 30 ms lockstep window)

reverse:
  on_axle_gain: 2.5         # k*L_i of the on-axle law (> 1); chosen with the identification

reference_limits:           # the paper's Table 1 [1/m], printed beside the computed limits
  forward: 0.46
  backward: 0.40
