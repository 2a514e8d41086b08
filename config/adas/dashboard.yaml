# Driver's dashboard (adas_haptics/Dashboard). SI units; angles in degrees where the key says so.
dashboard:
  rate: 10.0                   # [Hz] composed images on dashboard/image
  width: 960                   # [px] output image
  height: 540                  # [px]
  view: auto                   # auto (rear in reverse, front forward) | front | rear | both
  camera_timeout: 0.5          # [s] older frames: the panel shows NO SIGNAL and the age
  state_timeout: 0.5           # [s] older adas/state: header marked stale
  hitch_warn_margin_deg: 15.0  # [deg] hitch gauge amber when limit - |beta| < this
  hitch_danger_margin_deg: 5.0 # [deg] red when limit - |beta| < this
  wheel_warn_fraction: 0.8     # wheel (and g_s) gauge amber when |theta| >= 0.8 theta_m
  wheel_danger_fraction: 0.97  # red when |theta| >= 0.97 theta_m (against the bound)
  path_length: 5.0             # [m] predicted path of the leading unit drawn into the camera
  path_step: 0.1               # [m] between its points
  path_width: 0.12             # [m] width of the painted strip on the ground
