# The simulated onboard camera of the Robotino: a USB webcam like the one on
# the robot's mast (the Robotino REST server's /cam0), 640x480, about 70 deg
# horizontal field of view (fx = 320 / tan(35 deg) = 457 px), square pixels,
# principal point near the centre, mild barrel distortion. Its pose on the
# robot is the scene's camera.on_robot (core/tag_mount.hpp).
image_width: 640
image_height: 480
camera_name: onboard
camera_matrix: {rows: 3, cols: 3, data: [457.0, 0.0, 319.5, 0.0, 457.0, 239.5, 0.0, 0.0, 1.0]}
distortion_model: plumb_bob
distortion_coefficients: {rows: 1, cols: 5, data: [-0.04, 0.008, 0.0, 0.0, 0.0]}
rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}
projection_matrix: {rows: 3, cols: 4, data: [457.0, 0.0, 319.5, 0.0, 0.0, 457.0, 239.5, 0.0, 0.0, 0.0, 1.0, 0.0]}
