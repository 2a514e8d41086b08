start: {x: 0, y: 0, yaw: 0}
terrains: {p: {}}
default_terrain: p
lanes: [{width: 3, cone_spacing: 2, start: {x: 5, y: 0, yaw: 0}, path: [{straight: 10}, {straight: 1e-300}]}]
