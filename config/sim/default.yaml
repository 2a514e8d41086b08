# Simulator parameters (auriga_trailers/Simulator, loaded by launch/simulation.launch).
# SI units, angles in degrees. Unknown keys are refused; missing keys keep the defaults below.
simulation:
  step: 0.001               # [s] fixed plant step (RK4 of the chain; DSP period a multiple)
  real_time_factor: 1.0     # simulated s per wall s; 0 = as fast as possible (launch arg rate:=)
  clock_period: 0.001       # [s] /clock every simulated millisecond
  seed: 1                   # every random stream (terrain, sensors, faults); launch arg seed:=
  cmd_timeout: 0.2          # [s] a /cmd_vel older than this is treated as zero (watchdog)
  ground_truth_period: 0.01 # [s] /ground_truth/* at 100 Hz
  duration: 0.0             # [s] simulated time before the simulator stops; 0 = forever
  # initial_hitch_angles: [0.0, 0.0]   # [deg] beta_1..beta_N at start

odometry:                   # the DSP's odometry from the track encoders
  period: 0.03              # [s] every 30 ms (paper)
  tick_distance: 0.0005     # [m] of track per encoder tick
  scale_error_std: 0.005    # per-track scale error, drawn once per run
  track_width_error_std: 0.01  # relative error of the track width the DSP assumes
  speed_noise_std: 0.005    # [m/s] white noise on each track speed
  reported_v_std: 0.02      # [m/s] written into the twist covariance
  reported_w_std: 0.05      # [rad/s]
  reported_position_drift: 0.05  # pose covariance: std of x, y = 5 % of the distance travelled
  reported_heading_drift: 0.1    # std of yaw = 10 % of the angle turned

hitch_sensors:              # draw-wire displacement sensors, one per hitch
  period: 0.01              # [s] /hitch_angles at 100 Hz
  front_arm: 0.15           # [m] wire anchor on the front unit, ahead of the hitch
  rear_arm: 0.15            # [m] wire end on the trailer, behind the hitch
  lateral: 0.15             # [m] both to the left; lateral^2 = front*rear: monotonic on +-90 deg
  length_noise_std: 0.0002  # [m] (about 0.08 deg of hitch angle)
  resolution: 0.0001        # [m]

laser:                      # SICK LMS 200 at the tractor's front
  mount_forward: 0.0        # [m] ahead of the tractor body's front face
  mount_height: 0.35        # [m] beam plane above the ground (below the cones' tips)
  resolution: 0.5           # [deg] 0.5 (361 beams, <= 37.5 Hz) or 1 (181 beams, <= 75 Hz)
  rate: 37.5                # [Hz]
  range_min: 0.05           # [m] closer: -inf (REP-117)
  range_max: 80.0           # [m] nothing hit: +inf
  range_noise_std: 0.01     # [m] cm-level noise
  range_resolution: 0.01    # [m]
  invalid_probability: 0.0005  # per beam, reported NaN
  see_vehicle: true         # the trailers' bodies are obstacles too

# Cameras: mounts default to the tractor's top (front) and a mast over the last trailer (rear);
# any key here overrides (x, y, z [m] in the unit's frame; yaw, pan, tilt, hfov in deg).
front_camera:
  rate: 12.0                # [Hz]
rear_camera:
  rate: 12.0
# Hitch cameras (hitch_camera_k, k = 1..N): fixed on unit k-1 looking back at trailer k's front
# and its marker (vehicle file: trailers[k-1].marker); rendered only while subscribed
# (adas_haptics/CameraHitch). Mounts relative to the hitch point behind the carrying unit.
hitch_cameras:
  enabled: true
  rate: 15.0                # [Hz]
  width: 640                # [px]
  height: 480
  hfov: 100.0               # [deg]
  tractor: {ahead: 0.35, y: 0.0, z: 0.55, pitch: 25.0}  # hitch 1: the tractor's rear face [m, deg]
  trailer: {ahead: 0.30, y: 0.0, z: 0.62, pitch: 20.0}  # hitches 2..N: a mast on the trailer

faults:                     # for the reliability tests
  noise_scale: 1.0          # multiplies every sensor noise std (0 = ideal sensors)
  dropout: {odom: 0.0, hitch_angles: 0.0, scan: 0.0, cameras: 0.0}   # probability per message
  hitch_sensors: []         # e.g. [{hitch: 2, mode: stuck, start: 10.0}], mode: nan, or
                            # {hitch: 1, mode: out_of_range, value_deg: 120, start: 4.0}
  outages: []               # sensors silent for a window, e.g. [{sensor: scan, start: 6.0,
                            # duration: 2.0}]; sensor: odom, hitch_angles, scan or cameras

plant:                      # the true train (plant mismatch): see campaign.yaml for ranges
  perturbation:             # a number is fixed; {min, max} is drawn once per run from the seed;
                            # a list gives one value per hitch (hitch 1 first). Here: none.
    length_scale: 1.0       # factor on each trailer's length L_i
    length_offset: 0.0      # [m] added to L_i
    hitch_offset_scale: 1.0 # factor on each off-axle hitch offset Lh_{i-1} (on-axle stays on-axle)
    hitch_offset_offset: 0.0   # [m] added to off-axle Lh_{i-1}
    motor_time_constant_factor: 1.0   # factor on the tractor's motor_time_constant
    hitch_sensor_bias_deg: 0.0        # [deg] each hitch sensor reads beta + bias
