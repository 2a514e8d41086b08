# Simulator parameters of the validation campaign (rosrun auriga_bringup campaign): the shipped
# sensors of default.yaml with their noise, and the plant mismatch each drive draws from its seed.
# Keys absent here keep the defaults of sim_params.h, which are default.yaml's values. Usable with
# the simulator too: roslaunch auriga_bringup sim_drive.launch sim:=campaign seed:=7
simulation:
  seed: 1                   # each drive sets its own
laser:
  rate: 5.0                 # [Hz] the campaign's drives do not use the laser: fewer scans to cast
front_camera:
  enabled: false            # nor the cameras
rear_camera:
  enabled: false

plant:                      # the true train differs from the vehicle file the ADAS believes
  perturbation:             # a number is fixed; {min, max} is drawn once per run from the seed;
                            # a list gives one value per hitch (hitch 1 first)
    length_scale: {min: 0.95, max: 1.05}          # factor on each trailer's length L_i
    hitch_offset_scale: {min: 0.95, max: 1.05}    # factor on each off-axle hitch offset Lh_{i-1}
    length_offset: 0.0                            # [m] added to L_i
    hitch_offset_offset: 0.0                      # [m] added to off-axle Lh_{i-1}
    motor_time_constant_factor: {min: 0.5, max: 2.0}  # the tractor's motor lag x0.5 .. x2
    hitch_sensor_bias_deg: {min: -1.0, max: 1.0}  # [deg] each hitch sensor reads beta + bias
