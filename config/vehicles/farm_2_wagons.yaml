# Farm tractor (Ackermann steering) with two 4 m drawbar wagons, every hitch off-axle. A plausible
# example (not a measured vehicle): 0.22 1/m steering bound (4.5 m turning radius), tow hitch
# 1.1 m behind the rear axle, wagons 4 m from drawbar eye to axle with their rear hitch 1 m behind
# the axle. In reverse the tractor's steering bound binds (stage 1 starts from it, the envelope
# predicts it saturating):
#   rosrun auriga_trailers compute_limits config/vehicles/farm_2_wagons.yaml
name: farm_2_wagons
description: Ackermann farm tractor (0.22 1/m) + two 4 m wagons, off-axle hitches, 60 deg limits

tractor:
  type: ackermann
  max_curvature: 0.22       # [1/m] mechanical steering bound at the rear axle
  wheelbase: 2.6            # [m]
  hitch_offset: 1.1         # [m] rear axle to the tow hitch, behind
  track_width: 1.8          # [m] rear wheels (odometry)
  max_track_speed: 3.0      # [m/s] top speed
  motor_time_constant: 0.25 # [s] speed and steering follow with this lag
  control_period: 0.01      # [s]
  body: {front: 3.4, rear: 0.9, width: 2.3, height: 2.8}   # [m]

trailers:
  - name: wagon_1
    length: 4.0             # [m] drawbar eye to axle
    hitch_offset: 1.0       # [m] axle to rear hitch (off-axle)
    hitch_limit: 60.0       # [deg]
    body: {front: 3.0, rear: 1.2, width: 2.4, height: 2.5}
  - name: wagon_2
    length: 4.0
    hitch_offset: 0.0       # [m] nothing behind
    hitch_limit: 60.0
    body: {front: 3.0, rear: 1.2, width: 2.4, height: 2.5}

transient:
  speed: 0.5
  wheel_rate: 240.0
  wheel_limit: 60.0
  settle_distance: 30.0     # [m] longer units settle over a longer distance
  margin: 0.0
  tolerance: 2.0e-4

envelope:
  margin: 2.0
  allowance: 0.5           # [deg] 4 m wagons turn a quarter as fast as the Auriga's trailers: less
                            # of the loop's timing to absorb (not measured through the stack)
  lock_slack: 2.5           # [deg] the Ackermann bound makes the train swing deeper before it unwinds
  recovery_depth: 0.5
  wheel_rate: 600.0
  horizon: 80.0             # [m] 4 m units settle over tens of metres

reverse:
  on_axle_gain: 2.5
