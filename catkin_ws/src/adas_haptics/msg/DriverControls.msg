# What the driver's controls read, published by the haptic wheel driver.
Header header
float64 wheel_angle      # [rad] steering wheel angle, positive = turned left (counter-clockwise)
float64 wheel_rate       # [rad/s]
float64 wheel_limit      # [rad] the end stop the wheel currently renders (theta_m)
float64 pedal            # [0..1] accelerator
int8 lever               # +1 forward, -1 reverse, 0 neutral
int8 LEVER_FORWARD = 1
int8 LEVER_NEUTRAL = 0
int8 LEVER_REVERSE = -1
bool at_limit            # the wheel is at or past its bound (force-feedback: the driver leans on it)
float64 wheel_range      # [rad] the largest |wheel_angle| the device can report (its travel each side:
                         # EVIOCGABS min/max over the mapping's degrees lock to lock); a reading beyond
                         # it is a fault. 0: not stated (the bound is a mechanical stop, e.g. keyboard)
