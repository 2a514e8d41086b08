start: {x: 0, y: 0, yaw: 0}
terrains: {p: {}}
default_terrain: p
lanes: [{width: 3, cone_spacing: 2, start: {x: 0, y: 0, yaw: 0}, path: [{arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {arc: 1e4, angle: 360}, {straight: 1}]}]
