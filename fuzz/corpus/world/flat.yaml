name: flat
description: Open yard, ideal ground, walls for the laser
start: {x: 0.0, y: 0.0, yaw: 0.0}
terrains:
  ideal:
    longitudinal_slip: 0.0
    yaw_slip: 0.0
    slip_noise: 0.0
    slip_correlation_time: 1.0
    hitch_disturbance: 0.0
    hitch_correlation_time: 0.3
default_terrain: ideal
walls:
  - {from: [-30.0, -30.0], to: [30.0, -30.0], height: 3.0}
  - {from: [30.0, -30.0], to: [30.0, 30.0], height: 3.0}
  - {from: [30.0, 30.0], to: [-30.0, 30.0], height: 3.0}
  - {from: [-30.0, 30.0], to: [-30.0, -30.0], height: 3.0}
