# Logitech G920/G923 on hid-logitech-hidpp: FF_SPRING and FF_DAMPER, so the centring spring,
# damper and end stop are condition effects rendered by the wheel itself.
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
max_torque: 2.2
