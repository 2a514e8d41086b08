# A plain gamepad: left stick steers (full deflection = +-60 deg), right trigger is the pedal,
# A/B select forward/reverse. No force feedback: the limit is applied in software.
device: /dev/input/by-id/usb-gamepad-event-joystick
steering_axis: ABS_X
steering_range_deg: 120
steering_sign: -1
pedal_axis: ABS_RZ
pedal_released: 0
pedal_pressed: 255
forward_button: BTN_SOUTH
reverse_button: BTN_EAST
ff_mode: none
