# Haptic steering wheel (adas_haptics/HapticWheel). Paper values (section 3.2).
wheel:
  inertia: 2.50e-4     # J [kg m^2]
  damping: 7.18e-3     # b [kg m^2/s]
  stiffness: 7.12e-2   # k [kg m^2/s^2] = [N m/rad]
  limit_deg: 60.0      # theta_m [deg], end stop (the ADAS may send another on adas/wheel_limit)
  publish_rate: 100.0  # [Hz] wheel/controls (the simulated wheel integrates at 1 kHz)
  input_timeout: 2.0   # [s] the simulated driver's last input holds this long (a stalled driver
                       # process is a frozen driver, not one who lets go); older: withheld
