#!/usr/bin/env python3
# Writes the ready body outlines of cases/shapes (run from that folder): polygon files in
# the body frame (origin = the body's `center`) and ASCII STL prisms cut by slice_z = 0.
import math


def write_poly(name, header, pts):
    with open(name, "w") as f:
        for line in header:
            f.write("# %s\n" % line)
        for x, y in pts:
            f.write("%.9f %.9f\n" % (x, y))


def write_prism(name, pts, z0=-0.5, z1=0.5):
    """Extrudes a CCW polygon into a closed prism: sides as two triangles, caps as fans."""
    n = len(pts)
    cx = sum(p[0] for p in pts) / n
    cy = sum(p[1] for p in pts) / n
    tris = []
    for k in range(n):
        (ax, ay), (bx, by) = pts[k], pts[(k + 1) % n]
        tris.append(((ax, ay, z0), (bx, by, z0), (bx, by, z1)))
        tris.append(((ax, ay, z0), (bx, by, z1), (ax, ay, z1)))
        tris.append(((cx, cy, z1), (ax, ay, z1), (bx, by, z1)))  # top cap, normal +z
        tris.append(((cx, cy, z0), (bx, by, z0), (ax, ay, z0)))  # bottom cap, normal -z
    with open(name, "w") as f:
        f.write("solid %s\n" % name[:-4])
        for t in tris:
            f.write("  facet normal 0 0 0\n    outer loop\n")
            for p in t:
                f.write("      vertex %.9f %.9f %.9f\n" % p)
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid %s\n" % name[:-4])


square = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
write_poly("square.poly", ["Square of side 1 centred on the body-frame origin.",
                           "One vertex 'x y' per line; the outline closes by itself."], square)
write_prism("square_prism.stl", square)

# NACA 0012, chord 1 along x from x = -0.5 (leading edge) to 0.5 (trailing edge), with the
# closed-trailing-edge coefficient -0.1036; cosine spacing, 100 panels a side.
def thickness(x, t=0.12):
    return 5 * t * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3
                    - 0.1036 * x**4)

n = 100
xs = [0.5 * (1 - math.cos(math.pi * k / n)) for k in range(n + 1)]
lower = [(x - 0.5, -thickness(x)) for x in reversed(xs)]  # trailing edge to leading edge
upper = [(x - 0.5, thickness(x)) for x in xs[1:-1]]       # leading edge to trailing edge
write_poly("naca0012.poly", ["NACA 0012 section, chord 1 along x, leading edge at x = -0.5,",
                             "trailing edge (a sharp corner) at x = 0.5; CW or CCW both fine."],
           lower + upper)

cylinder = [(0.5 * math.cos(2 * math.pi * k / 128), 0.5 * math.sin(2 * math.pi * k / 128))
            for k in range(128)]
write_prism("cylinder_prism.stl", cylinder)
