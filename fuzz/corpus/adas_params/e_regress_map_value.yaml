edevice: {path: /dev/input/x}
steering_axis: [ABS_X]
