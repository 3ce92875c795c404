#!/usr/bin/env python3
"""Generates the maps in data/maps/ (ROS map_server YAML + binary PGM).

Reproducible: no randomness, plain Python (no numpy). Run from the repository
root:  python3 planning/tools/make_maps.py [OUT_DIR]   (default data/maps)

Every map is drawn in world metres onto a grid whose row 0 is the *top* of
the image (as map_server expects); obstacles are 0 (black), free space 254.
"""
import math
import os
import sys

FREE = 254
OCCUPIED = 0


class Canvas:
    def __init__(self, width_m, height_m, resolution):
        self.res = resolution
        self.w = int(round(width_m / resolution))
        self.h = int(round(height_m / resolution))
        self.px = bytearray([FREE]) * (self.w * self.h)

    def _set(self, cx, cy, value):
        # cy counts from the bottom (world y); the image row counts from the top.
        if 0 <= cx < self.w and 0 <= cy < self.h:
            self.px[(self.h - 1 - cy) * self.w + cx] = value

    def rect(self, x0, y0, x1, y1, value=OCCUPIED):
        """Fills the axis-aligned box [x0, x1] x [y0, y1] (metres)."""
        cx0, cx1 = int(math.floor(x0 / self.res + 1e-9)), int(math.ceil(x1 / self.res - 1e-9))
        cy0, cy1 = int(math.floor(y0 / self.res + 1e-9)), int(math.ceil(y1 / self.res - 1e-9))
        for cy in range(cy0, cy1):
            for cx in range(cx0, cx1):
                self._set(cx, cy, value)

    def disc(self, x, y, r, value=OCCUPIED):
        for cy in range(int((y - r) / self.res) - 1, int((y + r) / self.res) + 2):
            for cx in range(int((x - r) / self.res) - 1, int((x + r) / self.res) + 2):
                px, py = (cx + 0.5) * self.res, (cy + 0.5) * self.res
                if (px - x) ** 2 + (py - y) ** 2 <= r * r:
                    self._set(cx, cy, value)

    def border(self, thickness):
        W, H = self.w * self.res, self.h * self.res
        self.rect(0, 0, W, thickness)
        self.rect(0, H - thickness, W, H)
        self.rect(0, 0, thickness, H)
        self.rect(W - thickness, 0, W, H)

    def save(self, out_dir, name, origin=(0.0, 0.0, 0.0)):
        pgm = name + ".pgm"
        with open(os.path.join(out_dir, pgm), "wb") as f:
            f.write(b"P5\n# corridor_push planning/tools/make_maps.py\n%d %d\n255\n" % (self.w, self.h))
            f.write(bytes(self.px))
        with open(os.path.join(out_dir, name + ".yaml"), "w") as f:
            f.write("image: %s\n" % pgm)
            f.write("resolution: %.3f\n" % self.res)
            f.write("origin: [%.3f, %.3f, %.3f]\n" % origin)
            f.write("negate: 0\n")
            f.write("occupied_thresh: 0.65\n")
            f.write("free_thresh: 0.196\n")


def room():
    """The demo room (paper Fig. 1): 6 m x 5 m, furniture and toys. From the
    start (0.9, 1.1) to the goal (5.0, 3.6) every path passes between the
    bookshelf and the cabinet, a gap 1.6 m wide (the corridor's bottleneck)."""
    c = Canvas(6.0, 5.0, 0.05)
    c.border(0.10)
    c.rect(0.10, 4.20, 2.00, 4.90)   # sofa along the top-left wall
    c.rect(0.10, 2.70, 0.60, 3.60)   # armchair
    c.rect(3.00, 0.10, 3.40, 2.00)   # bookshelf from the bottom wall
    c.rect(3.00, 3.60, 3.60, 4.90)   # cabinet from the top wall
    c.rect(4.40, 1.00, 5.30, 1.60)   # coffee table
    c.rect(0.10, 1.90, 0.50, 2.40)   # low box against the wall
    c.disc(2.20, 0.60, 0.12)         # toys on the floor
    c.disc(1.00, 3.70, 0.10)
    c.disc(4.60, 4.50, 0.08)
    c.disc(5.50, 0.40, 0.10)
    c.disc(2.50, 4.50, 0.10)
    return c


def home():
    """A flat, 12 m x 8 m: a hallway 1.5 m wide across the middle, two rooms
    below and three above, each with a door 0.9-1.0 m wide onto the hallway."""
    c = Canvas(12.0, 8.0, 0.05)
    t = 0.10
    c.border(t)
    # Hallway walls at y = 3.5 (below) and y = 5.0 (above), with door gaps.
    def wall_x(y, x0, x1, doors):
        x = x0
        for d0, d1 in sorted(doors):
            if d0 > x:
                c.rect(x, y, d0, y + t)
            x = d1
        if x < x1:
            c.rect(x, y, x1, y + t)
    wall_x(3.40, 0.0, 12.0, [(2.00, 3.00), (8.50, 9.45)])             # living room, kitchen
    wall_x(5.00, 0.0, 12.0, [(1.50, 2.45), (5.00, 5.90), (9.00, 10.00)])  # bed 1, bath, bed 2
    # Room partitions (vertical walls).
    c.rect(6.00, 0.0, 6.00 + t, 3.50)   # living | kitchen
    c.rect(4.00, 5.0, 4.00 + t, 8.0)    # bed 1 | bath
    c.rect(7.00, 5.0, 7.00 + t, 8.0)    # bath | bed 2
    # Furniture.
    c.rect(0.10, 0.10, 2.20, 1.00)      # sofa
    c.rect(3.20, 1.20, 4.40, 2.20)      # living-room table
    c.rect(6.10, 0.10, 11.90, 0.70)     # kitchen counter
    c.rect(8.00, 1.60, 9.40, 2.50)      # kitchen table
    c.rect(0.10, 6.00, 2.00, 7.90)      # bed 1
    c.rect(7.10, 6.20, 9.20, 7.90)      # bed 2
    c.rect(4.10, 7.20, 5.00, 7.90)      # bathtub
    c.disc(4.80, 0.80, 0.10)            # toys
    c.disc(10.50, 2.80, 0.10)
    return c


def warehouse():
    """40 m x 40 m at 5 cm: rack rows 1.2 m deep and 14 m long, aisles 2.4 m
    wide, a main cross aisle 4 m wide and side aisles along the walls."""
    c = Canvas(40.0, 40.0, 0.05)
    c.border(0.20)
    rack_depth, aisle = 1.2, 2.4
    for block_y0, block_y1 in ((3.0, 17.0), (23.0, 37.0)):
        x = 4.0
        while x + rack_depth <= 36.0:
            c.rect(x, block_y0, x + rack_depth, block_y1)
            x += rack_depth + aisle
    # Pallets parked in the cross aisle and by the loading bay.
    c.rect(10.0, 19.0, 11.2, 20.2)
    c.rect(27.0, 20.4, 28.2, 21.6)
    c.rect(1.0, 1.0, 2.5, 2.2)
    return c


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "data/maps"
    os.makedirs(out, exist_ok=True)
    room().save(out, "room")
    home().save(out, "home")
    warehouse().save(out, "warehouse")


if __name__ == "__main__":
    main()
