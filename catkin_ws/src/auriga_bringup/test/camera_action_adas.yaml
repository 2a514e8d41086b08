# The shipped adas.yaml with hitch_disagree_action: camera (camera_hitch_degraded.test).
# ADAS transform (adas_haptics/AdasTransform). SI units; angles in degrees where the key says so.
adas:
  assist: true                 # false: unaided baseline, the wheel steers the actual tractor
  control_period: 0.01         # [s] /cmd_vel every 10 ms, as the DSP's speed loop
  max_speed: 0.5               # [m/s] leading-unit speed at full pedal
  wheel_limit_deg: 60.0        # [deg] theta_m, the haptic wheel's bound (paper)
  forward_limit: 0.0           # [1/m] g_m forward; 0 = computed from the vehicle file at start-up
  backward_limit: 0.0          # [1/m] g_m backward; 0 = computed likewise
  unaided_max_curvature: 1.0   # [1/m] tractor curvature at full lock without assistance
  controls_timeout: 0.2        # [s] older wheel/pedal data stops the vehicle (link loss: < 0.3 s)
  hitch_timeout: 0.2           # [s] older hitch angles stop the vehicle
  hitch_stop_margin_deg: 0.0   # [deg] stop when |beta_i| >= limit_i - margin
  hitch_sensor_range_deg: 90.0 # [deg] a reading beyond it is a sensor fault
  wheel_tolerance_deg: 2.0     # [deg] accepted overshoot of a reading past the wheel's range
                               # (wheel/controls wheel_range, or theta_m when it states none);
                               # between theta_m and the range g_s is held at g_m, no stop
  standstill_time: 0.3         # [s] of zero command before the direction may change
  pedal_release: 0.05          # pedal below it counts as released (needed to resume after a stop)
  hitch_stuck_deg: 0.0         # [deg] a hitch reading frozen while the kinematics of the commanded
                               # twist predict this much change is a stuck sensor (1.0 tested);
                               # 0 = no check. Off here: a tractor that does not follow its command
                               # (a loaded simulator, tracks spinning) gives false stops.
  envelope: true               # runtime safety envelope (assisted only; docs/safety_envelope.md):
                               # keeps every hitch the vehicle file's envelope.margin inside its
                               # limit whatever the wheel does; the wheel's end stops follow it
  slip_adaptation: 0.5         # [1/m] slip compensation in reverse: adaptation of the set-point's
                               # gain per metre of the last trailer's travel, on its relative
                               # curvature error at steady state (from the last hitch angle); 0 = off
  slip_limit: 0.15             # largest |1 - gain| (held there, and said so)
  slip_settle_rate_deg: 1.5    # [deg/m] settled: every hitch turns less than this per metre
  slip_min_curvature: 0.05     # [1/m] |g_s| below it: the gain is not adapted (straight)
  odom_timeout: 0.1            # [s] older odometry is not used for the slip compensation's travel
  hitch_disagree_deg: 3.0      # [deg] cross-check of the draw-wire hitch angles against the
                               # camera's (/camera_hitch/hitch_angles, adas_haptics/CameraHitch):
                               # a draw-wire reading (at the camera frame's stamp) further than
                               # this from a confident camera reading ...
  hitch_disagree_time: 0.1     # [s] ... for this long stops the vehicle (HITCH_DISAGREE; the
                               # detail names the hitch and both values) until they agree again;
                               # found within 0.1 s + two camera frames + their latency. 0 deg = no cross-check
  camera_min_confidence: 0.5   # camera readings below this confidence are not used
  camera_timeout: 0.3          # [s] older camera readings are not used (no cross-check then)
  hitch_disagree_action: camera # stop | camera | draw_wire. stop: any disagreement, and any
                               # draw-wire fault, stops the vehicle. camera: a draw-wire sensor
                               # shown faulty (non-finite, beyond its range, stuck, or frozen while
                               # the camera's reading moves more than hitch_disagree_deg) is
                               # replaced by its camera while that is confident and fresh; a
                               # disagreement with nothing against the draw-wire still stops (two
                               # readings alone do not say which is wrong). draw_wire: such a
                               # disagreement sets the camera aside until they agree again; a
                               # draw-wire shown faulty still stops
  degraded_speed_factor: 0.3   # while a source is set aside: this fraction of the pedal's speed
