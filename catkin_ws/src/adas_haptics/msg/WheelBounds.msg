# The end stops the wheel must render now (adas/wheel_bounds, every control cycle): the wheel
# angles of the set-points the safety envelope admits, within +-wheel_limit (theta_m).
Header header
float64 lower            # [rad] right-hand end stop (-wheel_limit without the envelope)
float64 upper            # [rad] left-hand end stop (+wheel_limit without the envelope)
float64 wheel_limit      # [rad] theta_m, the outer bound
bool envelope_active     # the envelope, not the driver, sets the curvature now
