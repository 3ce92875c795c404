# The embedded fused scene (data/scene_fused.yaml: overhead and onboard
# cameras, the same room, box, start and goal) with a third camera: a wall
# camera in the middle of the room's south wall, 2.5 m up, looking obliquely
# across the room. Its pose over the floor is the simulated one (floor: sim).
# tests/pipeline/test_three_cameras.cpp fuses the three and measures each;
# SceneCameras.TheThreeCameraSceneIsTheFusedOnePlusAWallCamera fails when
# this file drifts from data/scene_fused.yaml.
map: ../../../data/maps/room.yaml
goal: [5.2, 3.9]
cameras:
  - source: sim
    mount: overhead
    intrinsics: ../../../data/camera_overhead.yaml
    latency: 0.05
    # no floor.yaml: the camera pose over the floor comes from the anchor tags
  - source: sim
    mount: onboard
    intrinsics: ../../../data/camera_onboard.yaml
    latency: 0.08
    on_robot: {x: 0.10, y: 0.0, z: 0.30, roll: 0.0, pitch: 0.30, yaw: 0.0}
  - source: sim
    mount: wall
    intrinsics: ../../../data/camera_overhead.yaml   # the same wide lens, on the wall
    latency: 0.05
    floor: sim
    sim: {x: 3.0, y: 0.1, z: 2.5, look_at_x: 3.0, look_at_y: 2.6}
tags:
  family: tag36h11
  robot:  {id: 0, size: 0.24, height: 0.30}
  object: {id: 1, size: 0.16, height: 0.25}   # on top of the large box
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
    # upright on walls and furniture, facing into the room (as in data/scene_onboard.yaml)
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
  radius: auto
controller: {}
sim:
  object: large_box
  robot_start: [0.38, 1.0, 0.0]
  object_start: [1.10, 1.0, 0.0]
  camera: {x: 3.0, y: 2.5, height: 4.0, yaw: 0.0}
  obstacle_height: 0.5
  sensing: vision
  time_limit: 300
  control_rate: 30
  seed: 1
