# A world with a typo: must be refused with the key named.
start: {x: 0, y: 0, yaw: 0}
terrains: {paved: {yaw_slip: 0.1}}
default_terrain: paved
cones: [{x: 1.0, y: 2.0, hieght: 0.5}]
