name: lane
description: Lane of cones, 3 m x 60 m, two 90 deg turns, paved and irregular stretches
start: {x: 0.0, y: 0.0, yaw: 180.0}
terrains:
  paved:
    longitudinal_slip: 0.02
    yaw_slip: 0.08
    slip_noise: 0.01
    slip_correlation_time: 1.0
    hitch_disturbance: 0.0
    hitch_correlation_time: 0.3
  irregular:
    longitudinal_slip: 0.08
    yaw_slip: 0.20
    slip_noise: 0.05
    slip_correlation_time: 0.4
    hitch_disturbance: 4.0
    hitch_correlation_time: 0.3
default_terrain: paved
zones:
  - name: irregular_stretch
    terrain: irregular
    polygon: [[17.0, 6.0], [23.0, 6.0], [23.0, 19.0], [17.0, 19.0]]
lanes:
  - name: course
    width: 3.0
    cone_spacing: 2.5
    cone: {radius: 0.15, height: 0.50}
    start: {x: -2.0, y: 0.0, yaw: 0.0}
    path:
      - {straight: 17.0}
      - {arc: 5.0, angle: 90.0}
      - {straight: 15.0}
      - {arc: 5.0, angle: -90.0}
      - {straight: 15.0}
cones:
  - {x: 40.5, y: 23.5}
  - {x: 40.5, y: 26.5}
trees:
  - {x: 8.0, y: 9.0, radius: 0.25}
  - {x: 4.0, y: 14.0, radius: 0.30}
  - {x: 10.0, y: 18.0, radius: 0.20}
  - {x: 30.0, y: 12.0, radius: 0.30}
  - {x: 34.0, y: 8.0, radius: 0.25}
  - {x: 28.0, y: 4.0, radius: 0.20}
  - {x: 14.0, y: 30.0, radius: 0.30}
  - {x: 44.0, y: 32.0, radius: 0.25}
walls:
  - {from: [-12.0, -6.0], to: [46.0, -6.0], height: 3.0}
  - {from: [-12.0, -6.0], to: [-12.0, 12.0], height: 3.0}
  - {from: [-12.0, 12.0], to: [-4.0, 12.0], height: 3.0}
  - {from: [48.0, -6.0], to: [48.0, 36.0], height: 3.0}
  - {from: [0.0, 36.0], to: [48.0, 36.0], height: 3.0}
  - {from: [-4.0, 20.0], to: [-4.0, 30.0], height: 2.0}
  - {from: [36.0, 14.0], to: [42.0, 14.0], height: 1.5}
