# The embedded demo scene: the room of the paper's Fig. 1 (furniture and toys),
# a large box near the door, pushed to the far corner. `corridor_push demo`
# runs it in simulation with the rendered overhead camera in the loop.
map: maps/room.yaml
goal: [5.2, 3.9]
camera:
  source: sim
  mount: overhead
  intrinsics: camera_overhead.yaml
  latency: 0.05             # s from exposure to arrival (simulated too: docs/formats.md)
  # no floor.yaml: the camera pose over the floor comes from the anchor tags
tags:
  family: tag36h11
  robot:  {id: 0, size: 0.24, height: 0.30}
  object: {id: 1, size: 0.16, height: 0.25}   # on top of the large box
  anchors:
    - {id: 10, size: 0.20, x: 0.45, y: 0.45, yaw: 0.0}
    - {id: 11, size: 0.20, x: 5.55, y: 0.45, yaw: 0.0}
    - {id: 12, size: 0.20, x: 2.50, y: 4.50, yaw: 0.0}
    - {id: 13, size: 0.20, x: 5.55, y: 4.55, yaw: 0.0}
robot:
  radius: 0.23
  driver: sim
  url: http://127.0.0.1:8080
  max_speed: 0.15
object:
  radius: auto
controller: {}
sim:
  object: large_box
  robot_start: [0.38, 1.0, 0.0]
  object_start: [1.10, 1.0, 0.0]
  camera: {x: 3.0, y: 2.5, height: 4.0, yaw: 0.0}
  sensing: vision
  time_limit: 300
  control_rate: 30
  seed: 1
