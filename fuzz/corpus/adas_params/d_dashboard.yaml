ddashboard:
  rate: 10.0
  width: 960
  height: 540
  view: auto
  camera_timeout: 0.5
  state_timeout: 0.5
  hitch_warn_margin_deg: 15.0
  hitch_danger_margin_deg: 5.0
  wheel_warn_fraction: 0.8
  wheel_danger_fraction: 0.97
  path_length: 5.0
  path_step: 0.1
  path_width: 0.12
