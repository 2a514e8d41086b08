# Logitech G29 on the mainline hid-lg4ff driver: FF_CONSTANT (+ autocentre) only, so the spring,
# damper and end stop are rendered in software with FF_CONSTANT at 1 kHz.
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
max_torque: 2.2            # [N m]
update_rate: 1000          # [Hz]
stop_stiffness: 20.0       # [N m/rad]
