# A short push in the demo room (about 1.2 m), for the end-to-end tests.
map: ../../../data/maps/room.yaml
goal: [2.2, 1.5]
camera:
  source: sim
  mount: overhead
  intrinsics: ../../../data/camera_overhead.yaml
tags:
  family: tag36h11
  robot:  {id: 0, size: 0.24, height: 0.30}
  object: {id: 1, size: 0.16, height: 0.25}
  anchors:
    - {id: 10, size: 0.20, x: 0.45, y: 0.45, yaw: 0.0}
    - {id: 11, size: 0.20, x: 5.55, y: 0.45, yaw: 0.0}
    - {id: 12, size: 0.20, x: 2.50, y: 4.50, yaw: 0.0}
    - {id: 13, size: 0.20, x: 5.55, y: 4.55, yaw: 0.0}
robot:
  radius: 0.23
  driver: sim
  url: http://127.0.0.1:1
  max_speed: 0.15
object:
  radius: auto
sim:
  object: large_box
  robot_start: [0.38, 1.0, 0.0]
  object_start: [1.10, 1.0, 0.0]
  camera: {x: 3.0, y: 2.5, height: 4.0, yaw: 0.0}
  sensing: vision
  time_limit: 90
  control_rate: 15
  seed: 3
