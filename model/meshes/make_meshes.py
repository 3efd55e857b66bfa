#!/usr/bin/env python3
"""Writes the gangway's visual meshes (Wavefront OBJ) into this folder.

Each mesh is in its URDF link's frame (x along the boom, z up, metres), so the
URDF visuals need no origin offset. Proportions follow the spec (appendix B:
tower about 20 m, walkway 1.5 m to 1.2 m wide, handrails 1.3 m, boom 19.96 m,
telescope stroke 10 m). Run: python3 model/meshes/make_meshes.py
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


class Mesh:
    def __init__(self):
        self.v, self.f = [], []

    def quad(self, a, b, c, d):
        self.f += [(a, b, c), (a, c, d)]

    def box(self, lo, hi):
        (x0, y0, z0), (x1, y1, z1) = lo, hi
        n = len(self.v)
        self.v += [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
        i = lambda k: n + k
        self.quad(i(0), i(2), i(3), i(1))  # bottom
        self.quad(i(4), i(5), i(7), i(6))  # top
        self.quad(i(0), i(1), i(5), i(4))  # -y
        self.quad(i(2), i(6), i(7), i(3))  # +y
        self.quad(i(0), i(4), i(6), i(2))  # -x
        self.quad(i(1), i(3), i(7), i(5))  # +x

    def prism(self, centre, radius, z0, z1, sides=24):
        """Vertical n-gon prism (a cylinder for the eye)."""
        cx, cy = centre
        n = len(self.v)
        for z in (z0, z1):
            for k in range(sides):
                t = 2 * math.pi * k / sides
                self.v.append((cx + radius * math.cos(t), cy + radius * math.sin(t), z))
        self.v += [(cx, cy, z0), (cx, cy, z1)]
        c0, c1 = n + 2 * sides, n + 2 * sides + 1
        for k in range(sides):
            a, b = n + k, n + (k + 1) % sides
            self.quad(a, b, b + sides, a + sides)
            self.f += [(c0, b, a), (c1, a + sides, b + sides)]

    def hull(self, x_aft, x_bow, half_beam, z_keel, z_deck):
        """A ship-like hull: a box aft and a pointed bow."""
        x_shoulder = x_bow - 2.5 * half_beam
        n = len(self.v)
        for z in (z_keel, z_deck):
            self.v += [(x_aft, -half_beam, z), (x_shoulder, -half_beam, z), (x_bow, 0.0, z),
                       (x_shoulder, half_beam, z), (x_aft, half_beam, z)]
        bot = [n + k for k in range(5)]
        top = [n + 5 + k for k in range(5)]
        for k in range(5):
            a, b = bot[k], bot[(k + 1) % 5]
            self.quad(a, b, top[(k + 1) % 5], top[k])
        self.f += [(bot[0], bot[2], bot[1]), (bot[0], bot[3], bot[2]), (bot[0], bot[4], bot[3])]
        self.f += [(top[0], top[1], top[2]), (top[0], top[2], top[3]), (top[0], top[3], top[4])]

    def write(self, name, comment):
        with open(os.path.join(HERE, name), "w") as out:
            out.write(f"# {comment}\n# written by make_meshes.py\n")
            for x, y, z in self.v:
                out.write(f"v {x:.4f} {y:.4f} {z:.4f}\n")
            for a, b, c in self.f:
                out.write(f"f {a + 1} {b + 1} {c + 1}\n")


def walkway(m, length, half_width, floor_z, rail_z, x0=0.0):
    """Floor plate, two side trusses (top chord, bottom chord, posts)."""
    m.box((x0, -half_width, floor_z[0]), (x0 + length, half_width, floor_z[1]))
    for s in (-1, 1):
        y0, y1 = sorted((s * half_width, s * (half_width - 0.08)))
        m.box((x0, y0, rail_z - 0.08), (x0 + length, y1, rail_z))  # handrail
        m.box((x0, y0, floor_z[1]), (x0 + length, y1, floor_z[1] + 0.15))  # toe board
        posts = max(2, int(length / 2.0) + 1)
        for k in range(posts):
            x = x0 + k * (length - 0.08) / (posts - 1)
            m.box((x, y0, floor_z[1]), (x + 0.08, y1, rail_z))


vessel = Mesh()
vessel.hull(-60.0, 25.0, 9.0, -6.0, 4.0)
vessel.box((-60.0, -9.0, 4.0), (-35.0, 9.0, 14.0))  # aft superstructure
vessel.write("vessel.obj", "service operation vessel hull, vessel frame (waterline origin)")

tower = Mesh()
tower.prism((0.0, 0.0), 1.4, 0.0, 19.4)
tower.prism((0.0, 0.0), 1.9, 19.4, 20.0)  # pedestal ring under the slew bearing
tower.write("tower.obj", "tower and pedestal, 20 m, tower frame (deck origin)")

king = Mesh()
king.prism((0.0, 0.0), 1.7, 0.0, 0.35)  # slew ring
king.box((-1.6, -1.3, 0.35), (0.9, 1.3, 1.6))  # housing
for s in (-1, 1):  # boom pivot lugs and luff cylinder lugs
    y0, y1 = sorted((s * 1.0, s * 0.8))
    king.box((-0.5, y0, 1.6), (0.6, y1, 2.5))
    king.box((0.9, y0, 0.2), (1.35, y1, 0.6))
king.write("king.obj", "king housing with slew ring, king frame (slew bearing origin)")

boom = Mesh()
walkway(boom, 19.96, 0.75, (-0.35, 0.10), 1.30)
boom.box((-0.3, -0.8, -0.3), (0.3, 0.8, 0.3))  # pivot tube
boom.box((3.45, -0.5, -0.35), (3.85, 0.5, -0.15))  # luff cylinder lug
boom.write("boom.obj", "boom walkway 19.96 m x 1.5 m, boom frame (luff pivot origin)")

telescope = Mesh()
walkway(telescope, 19.76, 0.60, (-0.15, 0.0), 1.10)
telescope.box((19.76, -0.6, -0.25), (20.06, 0.6, 0.45))  # tip bumper
telescope.write("telescope.obj", "telescope walkway 19.76 m x 1.2 m, telescope frame")
