# The paper-like object set (Sec. VI, Fig. 7): five objects of the real set's
# sizes, bounding radii 0.06-0.12 m (Fig. 8 uses r_O = 0.06, Fig. 6 r_O = 0.12).
# Five objects x five trials give Table I's 25 trials per cell (its rates are
# multiples of 4 %). Used by `corridor_push eval --protocol paper`. Keys as in
# data/objects.yaml (see sim/object_set.hpp).
objects:
  - name: tin
    description: small light tin, r = 0.06 m as in Fig. 8
    mass: 0.3
    height: 0.12
    colour: [220, 180, 40]
    shape:
      - circle: {radius: 0.06}
    friction: {coefficient: 0.35, support_spacing: 0.03}

  - name: cylinder
    description: plastic cylinder (a bin), r = 0.09 m
    mass: 0.6
    height: 0.20
    colour: [80, 170, 90]
    shape:
      - circle: {radius: 0.09}
    friction: {coefficient: 0.4}

  - name: box
    description: cardboard box 0.17 x 0.17 m, r = 0.12 m as in Fig. 6
    mass: 1.0
    height: 0.17
    colour: [190, 140, 90]
    shape:
      - box: {size: [0.17, 0.17]}
    friction: {coefficient: 0.4}

  - name: offset_com_box
    description: box 0.20 x 0.10 m with its centre of mass near one end, r = 0.11 m
    mass: 0.9
    height: 0.10
    colour: [60, 120, 200]
    com_offset: [0.06, 0.01]
    shape:
      - box: {size: [0.20, 0.10]}
    friction: {coefficient: 0.4}

  - name: toy_car
    description: toy car 0.20 x 0.11 m that rolls more easily along its length, r = 0.11 m
    mass: 0.5
    height: 0.10
    colour: [230, 40, 40]
    shape:
      - box: {size: [0.20, 0.11]}
    friction: {coefficient: 0.45, easy_axis_ratio: 0.3, easy_axis_yaw: 0.0}
