family: tag36h11
robot:  {id: 0, size: 0.24, height: 0.30}
object: {id: 1, size: 0.16, height: 0.25}
anchors:
  - {id: 10, size: 0.20, x: 0.45, y: 0.45, yaw: 0.0}
  - {id: 11, size: 0.20, x: 5.55, y: 0.45, yaw: 0.0}
  - {id: 12, size: 0.20, x: 2.50, y: 4.50, yaw: 0.0}
