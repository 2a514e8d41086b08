# Logitech G29 on the mainline hid-lg4ff driver: FF_CONSTANT and FF_AUTOCENTER (FF_GAIN through
# ff-memless) only, so the centring spring, damper and end stop are rendered in software with one
# FF_CONSTANT effect at update_rate, uploaded again only when its 8-bit value changes (ff-memless
# passes 256 levels from -full to +full on to the wheel: 0.017 N m a step).
# The bound theta_m (+-limit_deg of wheel.yaml, or what the ADAS sends on adas/wheel_limit) is a
# force, not a mechanical stop: the driver can turn past it, up to the wheel's travel (+-450 deg
# here: EVIOCGABS min/max of ABS_X over steering_range_deg). The reading goes on past the bound
# (at_limit raised, wheel_range = the travel in wheel/controls), the ADAS holds g_s at g_m, and
# only a reading beyond the travel is a fault. The stop pushes back with the full max_torque from
# stop_ramp_deg past the bound on.
# At start FF_GAIN is set to full and FF_AUTOCENTER to 0; evdev cannot read their earlier values
# back, so at exit (also after a failed start) the wheel is left with exit_gain/exit_autocenter.
device: /dev/input/by-id/usb-Logitech_G29_Driving_Force_Racing_Wheel-event-joystick
steering_axis: ABS_X
steering_range_deg: 900
steering_sign: -1          # ABS_X grows to the right; + angle = left
pedal_axis: ABS_Y          # accelerator (combined-pedals off)
pedal_released: 255
pedal_pressed: 0
forward_button: BTN_BASE   # paddle / button that selects forward
reverse_button: BTN_BASE2  # and reverse
ff_mode: constant
max_torque: 2.2            # [N m] at full level (FF_GAIN full)
update_rate: 1000          # [Hz] polls and force updates
stop_ramp_deg: 1.0         # [deg] past the bound the stop reaches max_torque, [0.1, 5]
stop_damping: 0.02         # [N m s/rad] on the wheel rate inside the stop zone, [0, 1]
exit_gain: 1.0             # FF_GAIN left at exit, [0, 1] of full (ff-memless' own default: full)
exit_autocenter: 0.0       # FF_AUTOCENTER left at exit, [0, 1] (hid-lg4ff sets 0 when it binds)
reconnect_period: 0.5      # [s] between attempts to reopen the wheel after it was unplugged
