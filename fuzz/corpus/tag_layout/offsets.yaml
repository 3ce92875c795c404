family: tag25h9
robot: {id: 3, size: 0.1, height: 0.4, yaw_offset: 1.57, offset: [0.05, -0.02]}
object: {id: 4, size: 0.08, height: 0.1}
