start: {x: 0, y: 0, yaw: 0}
terrains:
  paved: {? [a]: 1}
default_terrain: paved
