# Box carts on casters (0.30 x 0.20 m, 1.2 kg, floor friction 0.4): the
# easy (rolling) axis at five directions in the body frame x three ratios of
# the friction along it to the friction across it (format: data/objects.yaml).
# cart_y0.785_r0.15 is the diagonal cart of control/README.md ("Learning each
# object's response"). Use: corridor_push eval --objects-file data/objects_carts.yaml
objects:
  - name: cart_y0_r0.15
    description: box cart, easy axis 0 rad in its body frame, ratio 0.15
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.15, easy_axis_yaw: 0}

  - name: cart_y0_r0.3
    description: box cart, easy axis 0 rad in its body frame, ratio 0.3
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.3, easy_axis_yaw: 0}

  - name: cart_y0_r0.6
    description: box cart, easy axis 0 rad in its body frame, ratio 0.6
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.6, easy_axis_yaw: 0}

  - name: cart_y0.4_r0.15
    description: box cart, easy axis 0.4 rad in its body frame, ratio 0.15
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.15, easy_axis_yaw: 0.4}

  - name: cart_y0.4_r0.3
    description: box cart, easy axis 0.4 rad in its body frame, ratio 0.3
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.3, easy_axis_yaw: 0.4}

  - name: cart_y0.4_r0.6
    description: box cart, easy axis 0.4 rad in its body frame, ratio 0.6
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.6, easy_axis_yaw: 0.4}

  - name: cart_y0.785_r0.15
    description: box cart, easy axis 0.785 rad in its body frame, ratio 0.15
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.15, easy_axis_yaw: 0.785}

  - name: cart_y0.785_r0.3
    description: box cart, easy axis 0.785 rad in its body frame, ratio 0.3
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.3, easy_axis_yaw: 0.785}

  - name: cart_y0.785_r0.6
    description: box cart, easy axis 0.785 rad in its body frame, ratio 0.6
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.6, easy_axis_yaw: 0.785}

  - name: cart_y1.2_r0.15
    description: box cart, easy axis 1.2 rad in its body frame, ratio 0.15
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.15, easy_axis_yaw: 1.2}

  - name: cart_y1.2_r0.3
    description: box cart, easy axis 1.2 rad in its body frame, ratio 0.3
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.3, easy_axis_yaw: 1.2}

  - name: cart_y1.2_r0.6
    description: box cart, easy axis 1.2 rad in its body frame, ratio 0.6
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.6, easy_axis_yaw: 1.2}

  - name: cart_y1.571_r0.15
    description: box cart, easy axis 1.571 rad in its body frame, ratio 0.15
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.15, easy_axis_yaw: 1.571}

  - name: cart_y1.571_r0.3
    description: box cart, easy axis 1.571 rad in its body frame, ratio 0.3
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.3, easy_axis_yaw: 1.571}

  - name: cart_y1.571_r0.6
    description: box cart, easy axis 1.571 rad in its body frame, ratio 0.6
    mass: 1.2
    height: 0.2
    colour: [100, 100, 220]
    shape:
      - box: {size: [0.30, 0.20]}
    friction: {coefficient: 0.4, easy_axis_ratio: 0.6, easy_axis_yaw: 1.571}
