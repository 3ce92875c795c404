# The simulated overhead camera of the demo room: 1280x720, a wide lens
# (about 100 deg horizontal) with mild barrel distortion, 4 m over the floor.
image_width: 1280
image_height: 720
camera_name: overhead
camera_matrix: {rows: 3, cols: 3, data: [540.0, 0.0, 640.0, 0.0, 540.0, 360.0, 0.0, 0.0, 1.0]}
distortion_model: plumb_bob
distortion_coefficients: {rows: 1, cols: 5, data: [-0.02, 0.004, 0.0, 0.0, 0.0]}
rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}
projection_matrix: {rows: 3, cols: 4, data: [540.0, 0.0, 640.0, 0.0, 0.0, 540.0, 360.0, 0.0, 0.0, 0.0, 1.0, 0.0]}
