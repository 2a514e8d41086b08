# What a (simulated) driver does to the controls: torque on the wheel, pedal, lever.
Header header
float64 torque           # [N m] applied to the steering wheel, positive = counter-clockwise
float64 pedal            # [0..1]
int8 lever               # +1 forward, -1 reverse, 0 neutral
