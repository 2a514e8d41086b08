# A plain gamepad: left stick steers (full deflection = +-60 deg), right trigger is the pedal,
# A/B select forward/reverse. No force feedback: the bound is held in software (the angle stays
# within it, at_limit raised there); gain and autocentre are not touched.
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
reconnect_period: 0.5      # [s] between attempts to reopen the pad after it was unplugged
