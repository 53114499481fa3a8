#!/usr/bin/env python3
# Writes the ASCII STL test files of tests/geometry/data (run from that folder); the binary
# STLs are written by the tests themselves. Boxes are exact in float32: +-0.5, +-1 etc.


def box(x0, x1, y0, y1, z0, z1):
    """The 12 triangles of an axis-aligned box, each counter-clockwise seen from outside."""
    c = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    tris = []
    for a, b, cc, d in quads:
        tris += [(c[a], c[b], c[cc]), (c[a], c[cc], c[d])]
    return tris


def write_ascii(name, tris, solid="body", end=True):
    with open(name, "w") as f:
        f.write("solid %s\n" % solid)
        for t in tris:
            f.write("  facet normal 0 0 0\n    outer loop\n")
            for p in t:
                f.write("      vertex %r %r %r\n" % p)
            f.write("    endloop\n  endfacet\n")
        if end:
            f.write("endsolid %s\n" % solid)


prism = box(-0.5, 0.5, -0.5, 0.5, -1.0, 1.0)
write_ascii("square_prism.stl", prism, "square_prism")
write_ascii("open_prism.stl", prism[:-2], "open_prism")  # one side face missing
write_ascii("two_prisms.stl", box(-1.5, -0.5, -0.5, 0.5, -1, 1) + box(0.5, 1.5, -0.5, 0.5, -1, 1),
            "two_prisms")
# Cut in the middle of a facet, without 'endsolid': a file whose copy was interrupted.
with open("truncated.stl", "w") as f:
    f.write("solid cut_short\n  facet normal 0 0 0\n    outer loop\n"
            "      vertex -0.5 -0.5 -1.0\n      vertex 0.5 -0.5 -1.0\n      vertex 0.5 0.5")
