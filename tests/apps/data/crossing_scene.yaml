# The embedded scene (data/scene.yaml) with a person who crosses the
# corridor ahead of the box early in the push, for the process test of a
# mover seen through the camera and the distance sensors over REST.
map: ../../../data/maps/room.yaml
goal: [5.2, 3.9]
camera:
  source: sim
  mount: overhead
  intrinsics: ../../../data/camera_overhead.yaml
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
  rest: {poll_distance_sensors: true}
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
  movers:
    - {kind: person, radius: 0.25, start: [2.3, 0.3], start_delay: 8,
       route: [{x: 2.3, y: 4.0, speed: 0.6}]}
