# laser_odom: MRPT ICP laser odometry fused with wheel odometry (catkin_ws/src/laser_odom).
# Loaded into the nodelet's private namespace by launch/laser_odom.launch, and by
# `rosrun laser_odom offline --params config/laser_odom.yaml`. Unknown keys are refused.
# Units in the comments; angles in deg (radians inside). [default] and (allowed range) given.

# --- MRPT CICP (mrpt::slam::CICP::TConfigParams) --------------------------------------------------
icp_algorithm: classic                # classic | lm (Levenberg-Marquardt)          [classic]
icp_max_iterations: 40                # [-] per alignment                  (1..1000) [40]
icp_threshold_dist: 0.5               # [m] initial pairing distance       (0.01..5) [0.5]
icp_threshold_ang: 0.15               # [deg] growth of that distance with range (0..5) [0.15]
icp_alfa: 0.5                         # [-] threshold shrink at convergence (0.01..0.99) [0.5]
icp_smallest_threshold_dist: 0.05     # [m] final pairing distance (0.001..1, <= threshold) [0.05]
icp_min_abs_step_trans: 1.0e-6        # [m] convergence step              (1e-9..0.01) [1e-6]
icp_min_abs_step_rot: 0.001           # [deg] convergence step            (1e-7..1) [0.001]
icp_corresponding_points_decimation: 5  # [-] CICP kd-tree query decimation  (1..100) [5]

# --- scan conversion ---------------------------------------------------------------------------------
scan_decimation: 1                    # [-] keep every n-th valid beam       (1..20) [1]
min_point_distance: 0.0               # [m] drop a point this close to the previous (0..1) [0]

# --- point-to-line refinement (Gauss-Newton, fused with the odometry prior) ---------------------------
refine_iterations: 5                  # [-] steps after CICP, 0 = none        (0..50) [5]
max_correspondence_dist: 0.30         # [m] pairing distance                (0.005..2) [0.3]
normal_window: 2                      # [-] keyframe neighbours each side for normals (1..10) [2]
normal_gap_beams: 3.0                 # [-] or this many beam spacings (range x step) (0..20) [3]
normal_max_gap: 0.25                  # [m] neighbours further apart are not used (0.01..5) [0.25]
point_sigma: 0.01                     # [m] std of one range point (LMS 200: ~1 cm) (1e-4..1) [0.01]
robust_kernel: 0.05                   # [m] Cauchy kernel width on residuals  (1e-4..5) [0.05]

# --- failure / degeneracy detection ------------------------------------------------------------------
min_points: 40                        # [-] valid points a scan needs       (3..100000) [40]
min_correspondences: 40               # [-] paired points needed (<= min_points) [40]
min_goodness: 0.3                     # [-] CICP goodness (paired fraction)   (0..1) [0.3]
degenerate_min_constraints: 12.0      # [-] weakest translational information, in points (0..1e6) [12]
degenerate_exit_factor: 1.3           # [-] hysteresis: DEGENERATE ends above 1.3 x that (1..10) [1.3]
max_correction_trans: 0.10            # [m] largest correction of the odometry guess per scan (0.001..10) [0.1]
max_correction_rot: 5.0               # [deg] same for heading              (0.01..90) [5]
max_correction_sigmas: 3.0            # [-] plus this many std of the odometry increment (0..100) [3]
                                      #     since the last scan: the gate widens after a scan outage
fallback_cov_inflation: 10.0          # [-] odometry covariance factor while falling back (1..1e6) [10]

# --- keyframe policy (scan-to-keyframe; keyframe_trans 0 = scan-to-scan) ------------------------------
# Chosen by measurement (bench_icp, README): on the lane and on the Intel slice, 2 m / 30 deg beat
# 1 m / 20 deg and 0.3 m / 10 deg (fewer keyframes, less chained error); scan-to-scan drifts 10x.
keyframe_trans: 2.0                   # [m] new keyframe after this translation (0..10) [2.0]
keyframe_rot: 30.0                    # [deg] or this rotation                (0..90) [30]
keyframe_min_overlap: 0.5             # [-] or when CICP pairs a smaller fraction (0..1) [0.5]

# --- odometry noise model (prior of each increment) --------------------------------------------------
odom_sigma_trans_per_m: 0.05          # [m/m] translation std per metre       (0..1) [0.05]
odom_sigma_trans_per_rad: 0.05        # [m/rad] translation std per radian turned (0..1) [0.05]
odom_sigma_rot_per_rad: 0.05          # [rad/rad] rotation std per radian     (0..1) [0.05]
odom_sigma_rot_per_m: 1.0             # [deg/m] rotation std per metre        (0..90) [1.0]
odom_prior_weight: 0.1                # [-] weight of the odometry prior in the refinement's estimate (0..1) [0.1];
                                      #     the covariance uses its full information. Measured on the simulator's
                                      #     runs: 1.0 leaks the odometry's slip bias into the pose (see README)
odom_sigma_trans_min: 0.0005          # [m] floor per increment               (1e-6..1) [0.0005]
odom_sigma_rot_min: 0.02              # [deg] floor per increment             (1e-6..10) [0.02]

# --- the vehicle's physical bounds on the motion priors ------------------------------------------------
# A prior taken from time (odometry silent: a constant velocity of the last poses times the time since
# the previous scan) never moves the pose further than the vehicle can: its speed, yaw rate and change
# of speed are bounded. The defaults are the Auriga tractor's, derived from config/vehicles/*.yaml
# (test_laser_odom_core checks that they agree): max_speed = tractor.max_track_speed, max_yaw_rate =
# 2 max_track_speed / track_width, max_acceleration = max_track_speed / motor_time_constant.
# vehicle_file, when set, derives the three from that file instead (laser_odom reads the file itself,
# without a build dependency on auriga_trailers); laser_odom.launch's vehicle_file argument sets it.
vehicle_file: ""                      # path of a vehicle YAML, "" = the three values below   [""]
max_speed: 1.0                        # [m/s] top speed                         (0.01..50) [1.0]
max_yaw_rate: 208.35                  # [deg/s] top yaw rate                  (1..3600) [208.35]
max_acceleration: 10.0                # [m/s^2] top acceleration               (0.01..100) [10]
min_prior_dt: 0.1                     # [s] a velocity only from poses this far apart (0.001..10) [0.1]
                                      #     (stamps of a burst, 1 ms apart, say nothing about the speed)

# --- the paper's pose record ------------------------------------------------------------------------
record_period: 0.27                   # [s] /recorded_pose period           (0.001..3600) [0.27]

# --- ROS adapter -------------------------------------------------------------------------------------
map_frame: map
odom_frame: odom
base_frame: base_link
publish_tf: true                      # broadcast map -> odom (REP-105)
transform_tolerance: 0.1              # [s] map->odom stamped scan time + this (0..10) [0.1]
odom_buffer_duration: 5.0             # [s] odometry history for interpolation (0.1..600) [5]
max_scan_wait: 0.5                    # [s] a scan waits this long for odometry (0..10) [0.5]
# sensor faults (judged on the messages' stamps): no scan for longer than scan_timeout -> status
# ODOM_ONLY, a pose per odometry message (dead reckoning on the last matched pose, map->odom held);
# no odometry for longer than odom_timeout (once a scan has waited max_scan_wait) -> ICP_ONLY, scans
# matched with a constant-velocity prior. See catkin_ws/src/laser_odom/README.md, "Sensor faults".
# Each sensor is judged against its own rate: its timeout is max(X_timeout, outage_periods x its typical
# interval), the typical interval being the 90th percentile of its last 50 intervals (bursts and one
# long gap do not move it; a laser at 5 Hz with gaps up to 0.9 s gets a timeout above 0.9 s).
scan_timeout: 0.5                     # [s] no scan for longer: odometry only (0.02..10) [0.5]
odom_timeout: 0.5                     # [s] no odometry for longer: scan matching alone (0.02..10) [0.5]
outage_periods: 3.0                   # [-] timeout in the sensor's typical intervals, at least (1..100) [3]
