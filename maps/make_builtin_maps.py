#!/usr/bin/python3
"""Draws the built-in floor plans of maps/ as ROS map_server YAML + PGM.

The PGMs in this folder are this script's output (run it from anywhere; it writes next to
itself). Each plan is a list of rectangles in metres: the building's interior is free,
walls and furniture are occupied, the outside is unknown. `lab_scan` is drawn like a
real SLAM map: grey unknown background, anti-aliased walls, furniture speckle and laser
fans reaching out of a doorway into unknown space.
"""
import os

import numpy as np

RES = 0.05
MARGIN = 0.5
FREE, OCC, UNKNOWN = 254, 0, 205
OUTER = 0.15  # outer wall thickness
WALL = 0.10


class Plan:
    def __init__(self, width, height):
        self.w, self.h = width, height
        self.cols = int(round((width + 2 * MARGIN) / RES))
        self.rows = int(round((height + 2 * MARGIN) / RES))
        self.img = np.full((self.rows, self.cols), UNKNOWN, dtype=np.uint8)
        self.fill(-OUTER, -OUTER, width + OUTER, height + OUTER, OCC)
        self.fill(0, 0, width, height, FREE)

    def cells(self, x0, y0, x1, y1):
        """Image slices of the cells whose centres lie in [x0,x1]x[y0,y1] (metres)."""
        c0 = int(np.ceil((x0 + MARGIN) / RES - 0.5))
        c1 = int(np.floor((x1 + MARGIN) / RES - 0.5))
        r0 = int(np.ceil((y0 + MARGIN) / RES - 0.5))
        r1 = int(np.floor((y1 + MARGIN) / RES - 0.5))
        # Image rows grow downwards; map y grows upwards.
        return slice(self.rows - 1 - r1, self.rows - r0), slice(c0, c1 + 1)

    def fill(self, x0, y0, x1, y1, value):
        rs, cs = self.cells(x0, y0, x1, y1)
        self.img[rs, cs] = value

    def hwall(self, y, x0, x1, doors=()):
        self.fill(x0, y - WALL / 2, x1, y + WALL / 2, OCC)
        for d0, d1 in doors:
            self.fill(d0, y - WALL, d1, y + WALL, FREE)

    def vwall(self, x, y0, y1, doors=()):
        self.fill(x - WALL / 2, y0, x + WALL / 2, y1, OCC)
        for d0, d1 in doors:
            self.fill(x - WALL, d0, x + WALL, d1, FREE)

    def save(self, name, folder):
        pgm = os.path.join(folder, name + ".pgm")
        with open(pgm, "wb") as f:
            f.write(b"P5\n%d %d\n255\n" % (self.cols, self.rows))
            f.write(self.img.tobytes())
        with open(os.path.join(folder, name + ".yaml"), "w") as f:
            f.write("image: %s.pgm\nresolution: %.3f\norigin: [%.3f, %.3f, 0.0]\n"
                    "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n"
                    % (name, RES, -MARGIN, -MARGIN))


def apartment():
    """Living room, kitchen and bedroom around a loop; a table and a kitchen island."""
    p = Plan(12.0, 9.0)
    p.vwall(6.0, 0.0, 9.0, doors=[(1.0, 1.9), (6.5, 7.4)])
    p.hwall(4.5, 6.0, 12.0, doors=[(9.0, 9.9)])
    p.fill(2.0, 3.5, 3.5, 5.0, OCC)     # dining table
    p.fill(8.5, 1.8, 10.0, 2.6, OCC)    # kitchen island
    p.fill(10.8, 7.6, 12.0, 9.0, OCC)   # wardrobe against the wall (not a hole)
    return p


def office_loop():
    """A ring corridor around two offices and a storage core: geodesics beyond 15 m."""
    p = Plan(18.0, 9.0)
    p.fill(1.5, 1.5, 16.5, 7.5, OCC)
    p.fill(1.6, 1.6, 8.0, 7.4, FREE)     # office A
    p.fill(10.0, 1.6, 16.4, 7.4, FREE)   # office B
    p.fill(4.0, 1.4, 4.9, 1.7, FREE)     # door A (south)
    p.fill(13.0, 7.3, 13.9, 7.6, FREE)   # door B (north)
    p.fill(5.2, 4.0, 6.6, 5.0, OCC)      # desk block in office A
    return p


def gallery():
    """A hall with two rows of pillars and a free-standing exhibition wall."""
    p = Plan(12.0, 10.0)
    for x in (3.0, 6.0, 9.0):
        for y in (3.0, 7.0):
            p.fill(x - 0.3, y - 0.3, x + 0.3, y + 0.3, OCC)
    p.fill(4.5, 4.9, 7.5, 5.1, OCC)
    p.hwall(8.8, 0.0, 2.2)  # a cloakroom niche
    return p


def house():
    """Rooms off a long corridor, one door each: a tree, no loops."""
    p = Plan(14.0, 8.0)
    p.hwall(3.2, 0.0, 14.0, doors=[(3.0, 3.9), (10.0, 10.9)])
    p.hwall(4.8, 0.0, 14.0, doors=[(1.5, 2.4), (6.5, 7.4), (12.0, 12.9)])
    p.vwall(7.0, 0.0, 3.2)
    p.vwall(4.65, 4.8, 8.0)
    p.vwall(9.35, 4.8, 8.0)
    p.fill(11.0, 6.2, 12.6, 7.0, OCC)  # a bed against nothing: a hole in the last room
    return p


def lab_scan():
    """An L-shaped lab as a SLAM map would show it: noisy, grey background, laser fans."""
    rng = np.random.RandomState(7)
    p = Plan(11.0, 9.0)
    # The L: cut the top-right corner back to unknown, behind a wall.
    p.fill(6.5, 5.5, 11.0 + OUTER + 0.01, 9.0 + OUTER + 0.01, UNKNOWN)
    p.fill(6.5, 5.5, 6.5 + OUTER, 9.0 + OUTER, OCC)
    p.fill(6.5, 5.5, 11.0 + OUTER, 5.5 + OUTER, OCC)
    p.fill(3.0, 2.5, 5.0, 3.5, OCC)          # lab bench (a hole)
    p.fill(7.2, 1.2, 7.8, 3.8, OCC)          # shelving (a hole)
    p.fill(2.0, -OUTER - 0.01, 2.9, 0.01, FREE)  # open doorway in the south wall
    # Laser fans: thin free rays leaving the doorway into unknown space.
    rows, cols = p.img.shape
    for angle in np.linspace(-2.2, -0.9, 14):
        for t in np.arange(0.0, 0.45, RES / 2):
            x, y = 2.45 + t * np.cos(angle), -OUTER + t * np.sin(angle)
            r = rows - 1 - int((y + MARGIN) / RES)
            c = int((x + MARGIN) / RES)
            if 0 <= r < rows and 0 <= c < cols:
                p.img[r, c] = FREE
    # Furniture speckle: single occupied or unknown pixels in the free space.
    free = np.argwhere(p.img == FREE)
    for r, c in free[rng.choice(len(free), 60, replace=False)]:
        p.img[r, c] = OCC if rng.rand() < 0.7 else 150
    # Anti-aliasing: blur the wall/free boundary into greys (values between the thresholds).
    img = p.img.astype(float)
    known = p.img != UNKNOWN
    blurred = img.copy()
    blurred[1:-1, 1:-1] = (img[1:-1, 1:-1] * 4 + img[:-2, 1:-1] + img[2:, 1:-1]
                           + img[1:-1, :-2] + img[1:-1, 2:]) / 8.0
    edge = known & (np.abs(blurred - img) > 20)
    p.img[edge] = np.clip(blurred[edge], 0, 254).astype(np.uint8)
    return p


PLANS = {"apartment": apartment, "office_loop": office_loop, "gallery": gallery,
         "house": house, "lab_scan": lab_scan}

if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    for name, make in PLANS.items():
        make().save(name, here)
        print("wrote", name)
