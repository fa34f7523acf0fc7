#!/usr/bin/env python3
"""Writes examples/meshes/brilliant.obj: a round brilliant cut, closed, with flat facets.

Proportions after Tolkowsky, "Diamond Design" (1919): table 53% of the diameter, crown
angle 34.5 degrees, pavilion angle 40.75 degrees, a thin girdle. The facets follow the
round brilliant's eightfold plan: a table, 8 star facets, 8 bezels, 16 upper girdle
facets, the girdle band, 16 lower girdle facets and 8 pavilion mains meeting at the culet.
Every facet faces away from the stone's centre, so each triangle is oriented outward against
it, which the renderer needs to know inside from outside. Each pavilion main, the kite from a
girdle point down to the culet, is two triangles in one plane, as a cut stone's is one flat
facet, so the stone is convex (every vertex lies on or behind every facet's plane). Radius 1,
girdle at y = 0, table up.
Usage: python3 examples/generate/brilliant-cut.py
"""
import math
from pathlib import Path

RADIUS = 1.0
TABLE = 0.53 * RADIUS
CROWN_ANGLE = math.radians(34.5)
PAVILION_ANGLE = math.radians(40.75)
GIRDLE = 0.02 * 2 * RADIUS

crown_height = (RADIUS - TABLE) * math.tan(CROWN_ANGLE)
pavilion_depth = RADIUS * math.tan(PAVILION_ANGLE)
top = GIRDLE / 2
bottom = -GIRDLE / 2

vertices = []


def vertex(radius, angle_degrees, y):
    angle = math.radians(angle_degrees)
    vertices.append((radius * math.cos(angle), y, radius * math.sin(angle)))
    return len(vertices) - 1


table = [vertex(TABLE, 45 * k, top + crown_height) for k in range(8)]
# The bezel points, halfway down the crown between table corners.
star = [vertex((TABLE + RADIUS) / 2, 45 * k + 22.5, top + crown_height / 2) for k in range(8)]
girdle_top = [vertex(RADIUS, 22.5 * j, top) for j in range(16)]
girdle_bottom = [vertex(RADIUS, 22.5 * j, bottom) for j in range(16)]
# Where the lower girdle facets meet the pavilion mains: on the plane of the main between
# them, which the culet and the girdle point at the main's middle span at the pavilion angle,
# so each main (two triangles) is one flat kite.
PAVILION_POINT = 0.45 * RADIUS
main_span = PAVILION_POINT * math.cos(math.radians(22.5)) / RADIUS
pavilion = [vertex(PAVILION_POINT, 45 * k, bottom - pavilion_depth * (1 - main_span)) for k in range(8)]
culet = vertex(0.0, 0.0, bottom - pavilion_depth)

faces = []
faces += [(table[0], table[k], table[k + 1]) for k in range(1, 7)]
for k in range(8):
    t0, t1 = table[k], table[(k + 1) % 8]
    s_prev, s = star[(k - 1) % 8], star[k]
    g = lambda j: girdle_top[j % 16]
    faces.append((t0, t1, s))  # star facet
    faces += [(t0, s_prev, g(2 * k)), (t0, g(2 * k), s)]  # bezel
    faces += [(s, g(2 * k), g(2 * k + 1)), (s, g(2 * k + 1), g(2 * k + 2))]  # upper girdle
for j in range(16):
    a, b = girdle_top[j], girdle_top[(j + 1) % 16]
    c, d = girdle_bottom[(j + 1) % 16], girdle_bottom[j]
    faces += [(a, b, c), (a, c, d)]  # girdle band
for k in range(8):
    b = lambda j: girdle_bottom[j % 16]
    p, p_next = pavilion[k], pavilion[(k + 1) % 8]
    faces += [(b(2 * k - 1), b(2 * k), p), (b(2 * k), b(2 * k + 1), p)]  # lower girdle
    faces.append((p, b(2 * k + 1), p_next))
    faces.append((p, p_next, culet))  # pavilion main

centre = (0.0, (top + crown_height + bottom - pavilion_depth) / 2, 0.0)


def outward(face):
    a, b, c = (vertices[i] for i in face)
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    middle = [(a[i] + b[i] + c[i]) / 3 - centre[i] for i in range(3)]
    return face if sum(n[i] * middle[i] for i in range(3)) > 0 else (face[0], face[2], face[1])


lines = [
    "# A round brilliant cut (Tolkowsky proportions), written by examples/generate/brilliant-cut.py.",
    f"# {len(vertices)} vertices, {len(faces)} triangles; radius 1, girdle at y = 0, table up.",
    "o brilliant",
]
lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in vertices]
lines += ["f " + " ".join(str(i + 1) for i in outward(face)) for face in faces]
target = Path(__file__).resolve().parent.parent / "meshes" / "brilliant.obj"
target.write_text("\n".join(lines) + "\n")
