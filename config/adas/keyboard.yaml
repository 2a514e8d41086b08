# Keyboard driver (adas_haptics/KeyboardDriver): a person drives from a terminal.
keyboard:
  steer_step_deg: 3.0   # [deg] wheel turn per key event (autorepeat ~30 Hz: ~90 deg/s held)
  release_delay: 0.6    # [s] no steering key for this long = released (> autorepeat delay)
  return_time: 0.25     # [s] time constant of the simulated spring back to centre
  pedal_step: 0.1       # pedal change per Up/W or Down/S
  publish_rate: 100.0   # [Hz] wheel/controls
