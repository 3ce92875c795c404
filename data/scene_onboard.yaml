# The embedded scene (data/scene.yaml: the room of the paper's Fig. 1, the
# large box near the door, the same goal) with only a camera on the robot, as
# in a lab without a ceiling camera. `corridor_push demo --camera onboard`
# runs it. The camera sits low on the robot's front, pitched a little down,
# so that while pushing it sees the tag on the box's back face from behind;
# the box carries a tag on each side (seen while relocating around it), and
# upright anchors on the walls and furniture correct the odometry.
map: maps/room.yaml
goal: [5.2, 3.9]
camera:
  source: sim
  mount: onboard
  intrinsics: camera_onboard.yaml
  latency: 0.08             # s from exposure to arrival (a USB webcam; simulated too)
  on_robot: {x: 0.10, y: 0.0, z: 0.30, roll: 0.0, pitch: 0.30, yaw: 0.0}
tags:
  family: tag36h11
  robot:  {id: 0, size: 0.24, height: 0.30}
  object: {id: 1, size: 0.16, height: 0.25}   # on top of the large box (hardly seen from the robot)
  object_faces:                               # upright on the box's sides (0.30 x 0.25 x 0.25 m), object frame
    - {id: 2, size: 0.12, x: -0.152, y: 0.0,    z: 0.17, yaw: 3.14159265}   # back face (the robot's side when pushing along +x)
    - {id: 3, size: 0.12, x: 0.152,  y: 0.0,    z: 0.17, yaw: 0.0}
    - {id: 4, size: 0.12, x: 0.0,    y: 0.127,  z: 0.17, yaw: 1.57079633}
    - {id: 5, size: 0.12, x: 0.0,    y: -0.127, z: 0.17, yaw: -1.57079633}
  anchors:
    # on the floor (as in data/scene.yaml)
    - {id: 10, size: 0.20, x: 0.45, y: 0.45, yaw: 0.0}
    - {id: 11, size: 0.20, x: 5.55, y: 0.45, yaw: 0.0}
    - {id: 12, size: 0.20, x: 2.50, y: 4.50, yaw: 0.0}
    - {id: 13, size: 0.20, x: 5.55, y: 4.55, yaw: 0.0}
    # upright on walls and furniture, facing into the room (yaw = outward normal)
    - {id: 20, size: 0.20, mount: wall, x: 2.99, y: 1.50, z: 0.38, yaw: 3.14159265}
    - {id: 21, size: 0.20, mount: wall, x: 2.99, y: 0.40, z: 0.38, yaw: 3.14159265}
    - {id: 22, size: 0.20, mount: wall, x: 5.89, y: 2.60, z: 0.38, yaw: 3.14159265}
    - {id: 23, size: 0.20, mount: wall, x: 5.89, y: 3.60, z: 0.38, yaw: 3.14159265}
    - {id: 24, size: 0.20, mount: wall, x: 4.00, y: 4.89, z: 0.38, yaw: -1.57079633}
    - {id: 25, size: 0.20, mount: wall, x: 5.30, y: 4.89, z: 0.38, yaw: -1.57079633}
    - {id: 26, size: 0.20, mount: wall, x: 4.39, y: 1.30, z: 0.38, yaw: 3.14159265}
robot:
  radius: 0.23
  driver: sim
  url: http://127.0.0.1:8080
  max_speed: 0.15
object:
  radius: 0.19   # the onboard view does not show the footprint; the large box's half diagonal is 0.195 m (0.19 delivers more often in simulation)
controller: {}
sim:
  object: large_box
  robot_start: [0.38, 1.0, 0.0]
  object_start: [1.10, 1.0, 0.0]
  obstacle_height: 0.5
  sensing: vision
  time_limit: 300
  control_rate: 30
  seed: 1
