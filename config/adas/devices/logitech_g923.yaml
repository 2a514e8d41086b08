# Logitech G920/G923 on hid-logitech-hidpp: FF_SPRING and FF_DAMPER, so the centring spring and
# the damper are condition effects rendered by the wheel itself. The end stop is a saturated
# FF_SPRING whose dead zone is the bound (center = its middle, deadband = its half width, over
# half the axis travel, as hid-pidff and hidpp pass them on) -- no stiffer than a condition can
# be, full torque only half the travel (450 deg) past the bound -- and, since the wheel also has
# FF_CONSTANT, the software stop of the G29 on top: full max_torque stop_ramp_deg past the bound.
# The bound is a force, not a mechanical stop: the reading goes on past it up to the travel
# (+-450 deg), the ADAS holds g_s at g_m, and only a reading beyond the travel is a fault.
# The damper's velocity scale is the wheel's own (undocumented): b is sent scaled like k.
# At start FF_GAIN is set to full and FF_AUTOCENTER to 0; at exit the wheel is left with
# exit_gain/exit_autocenter (evdev cannot read the earlier values back).
device: /dev/input/by-id/usb-Logitech_G923_Racing_Wheel-event-joystick
steering_axis: ABS_X
steering_range_deg: 900
steering_sign: -1
pedal_axis: ABS_Y
pedal_released: 255
pedal_pressed: 0
forward_button: BTN_BASE
reverse_button: BTN_BASE2
ff_mode: condition
max_torque: 2.2            # [N m] at full level (FF_GAIN full)
stop_ramp_deg: 1.0         # [deg] past the bound the software stop reaches max_torque
stop_damping: 0.02         # [N m s/rad]
exit_gain: 1.0             # FF_GAIN left at exit, [0, 1]
exit_autocenter: 0.0       # FF_AUTOCENTER left at exit, [0, 1]
reconnect_period: 0.5      # [s] between attempts to reopen the wheel after it was unplugged
