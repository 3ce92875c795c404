# The simulator's object set, modelled on the paper's Fig. 7 (shapes, sizes,
# friction and mass distributions of the real objects). Body frame: x forward,
# y left, metres; the body origin is where the object's tag lies and what
# World::objectPose() reports. Keys (see sim/object_set.hpp):
#   name, description, mass [kg], height [m] (top face), colour [r, g, b],
#   com_offset [x, y] (centre of mass, body frame; default the origin),
#   contact_friction (robot bumper on the object, Coulomb; default 0.3),
#   shape: list of convex parts {circle: {radius, centre}} |
#          {box: {size: [lx, ly], centre, yaw}} | {polygon: [[x, y], ...]},
#   friction: {coefficient (floor, Coulomb), easy_axis_ratio (friction along
#          the easy axis / across it, 1 = isotropic), easy_axis_yaw (body
#          frame), support_spacing (m), patches: [{centre, radius, scale}]}.
objects:
  - name: small_cylinder
    description: small light cylinder (a tin), r = 0.06 m as in Fig. 8
    mass: 0.3
    height: 0.12
    colour: [220, 180, 40]
    shape:
      - circle: {radius: 0.06}
    friction: {coefficient: 0.35, support_spacing: 0.03}

  - name: large_box
    description: large cardboard box
    mass: 2.0
    height: 0.25
    colour: [190, 140, 90]
    shape:
      - box: {size: [0.30, 0.25]}
    friction: {coefficient: 0.4}

  - name: long_box_offset_com
    description: long box with its centre of mass near one end (tools inside)
    mass: 1.2
    height: 0.12
    colour: [60, 120, 200]
    com_offset: [0.10, 0.02]
    shape:
      - box: {size: [0.34, 0.12]}
    friction: {coefficient: 0.4}

  - name: heavy_box
    description: heavy box with high friction (books)
    mass: 5.0
    height: 0.22
    colour: [120, 70, 40]
    shape:
      - box: {size: [0.24, 0.24]}
    friction: {coefficient: 0.7}

  - name: low_friction_slider
    description: box on a slippery base that keeps sliding after a push
    mass: 0.8
    height: 0.15
    colour: [120, 200, 220]
    shape:
      - box: {size: [0.18, 0.18]}
    friction: {coefficient: 0.08}

  - name: sticky_corner_box
    description: box with one rubber foot at a corner, turns when pushed
    mass: 1.0
    height: 0.18
    colour: [200, 90, 160]
    contact_friction: 0.1    # smooth plastic sides: the bumper slides along them
    shape:
      - box: {size: [0.22, 0.22]}
    friction:
      coefficient: 0.3
      patches:
        - {centre: [0.09, 0.09], radius: 0.06, scale: 12.0}

  - name: wheeled_toy
    description: toy car, rolls easily along its length only (anisotropic)
    mass: 0.8
    height: 0.12
    colour: [230, 40, 40]
    shape:
      - box: {size: [0.26, 0.14]}
    friction: {coefficient: 0.5, easy_axis_ratio: 0.08, easy_axis_yaw: 0.0}

  - name: triangle
    description: triangular prism (a toy block)
    mass: 0.6
    height: 0.10
    colour: [60, 180, 80]
    shape:
      - polygon: [[0.14, 0.0], [-0.08, 0.12], [-0.08, -0.12]]
    friction: {coefficient: 0.35}

  - name: l_shape
    description: L-shaped block (concave, two parts); origin and tag on the corner square
    mass: 0.9
    height: 0.10
    colour: [240, 140, 30]
    com_offset: [0.0142, 0.0142]   # centroid of the uniform L
    shape:
      - box: {size: [0.24, 0.10], centre: [0.04, -0.03]}
      - box: {size: [0.10, 0.24], centre: [-0.03, 0.04]}
    friction: {coefficient: 0.4}

  - name: hexagon_basket
    description: light hexagonal basket
    mass: 0.5
    height: 0.20
    colour: [150, 100, 200]
    shape:
      - polygon: [[0.10, 0.0], [0.05, 0.0866], [-0.05, 0.0866], [-0.10, 0.0], [-0.05, -0.0866], [0.05, -0.0866]]
    friction: {coefficient: 0.45}

  - name: round_cushion
    description: large light cushion with high friction
    mass: 0.4
    height: 0.12
    colour: [240, 220, 200]
    shape:
      - circle: {radius: 0.15}
    friction: {coefficient: 0.6}
