#!/usr/bin/env python3
"""Writes the diamond of bench/povray/glass-stack.pov: the mesh of examples/glass-stack.toml's
object "diamond" (its OBJ file, its transform) as a POV-Ray mesh2 in world space, replacing the
lines between the markers `// BEGIN diamond mesh` and `// END diamond mesh`. Run it again after
changing the TOML's diamond, so the two files cannot drift apart.

The transform is baked into the vertices here, in double precision, with the matrices glint
uses (glam's right-handed rotations, steps applied in the order written; the same numbers as
POV-Ray's `rotate`, which is also x' = x, y' = y cos - z sin, z' = y sin + z cos for
rotate_x). glint itself moves a mesh into world space in single precision when it builds the
scene. Only the steps the scene uses (scale, rotate_x/y/z, translate) are translated; any
other stops the script.

Usage (from the repository root): python3 bench/povray/glass-stack-diamond.py
"""
import math
import sys
import tomllib
from pathlib import Path

SCENE = Path("examples/glass-stack.toml")
POV = Path("bench/povray/glass-stack.pov")
BEGIN, END = "// BEGIN diamond mesh", "// END diamond mesh"


def step(point, kind, value):
    x, y, z = point
    if kind == "scale":
        sx, sy, sz = value if isinstance(value, list) else [value] * 3
        return [x * sx, y * sy, z * sz]
    if kind == "translate":
        return [x + value[0], y + value[1], z + value[2]]
    if kind in ("rotate_x", "rotate_y", "rotate_z"):
        c, s = math.cos(math.radians(value)), math.sin(math.radians(value))
        if kind == "rotate_x":
            return [x, y * c - z * s, y * s + z * c]
        if kind == "rotate_y":
            return [x * c + z * s, y, -x * s + z * c]
        return [x * c - y * s, x * s + y * c, z]
    sys.exit(f"glass-stack-diamond.py: transform step `{kind}` is not translated")


def main():
    scene = tomllib.loads(SCENE.read_text())
    diamond = next(o for o in scene["object"] if o.get("name") == "diamond")
    steps = [next(iter(s.items())) for s in diamond.get("transform", [])]
    vertices, faces = [], []
    for line in (SCENE.parent / diamond["file"]).read_text().splitlines():
        parts = line.split()
        if parts and parts[0] == "v":
            point = [float(v) for v in parts[1:4]]
            for kind, value in steps:
                point = step(point, kind, value)
            vertices.append(point)
        elif parts and parts[0] == "f":
            corners = [int(c.split("/")[0]) - 1 for c in parts[1:]]
            faces += [(corners[0], corners[i], corners[i + 1]) for i in range(1, len(corners) - 1)]
    block = [BEGIN,
             f"// {SCENE}: object \"diamond\", {diamond['file']} with transform {steps};",
             f"// {len(vertices)} vertices, {len(faces)} triangles, written by bench/povray/glass-stack-diamond.py.",
             "#declare Diamond_Mesh = mesh2 {",
             f"  vertex_vectors {{ {len(vertices)},"]
    block += [f"    <{x:.9f}, {y:.9f}, {z:.9f}>," for x, y, z in vertices]
    block[-1] = block[-1].rstrip(",")
    block += ["  }", f"  face_indices {{ {len(faces)},"]
    block += [f"    <{a}, {c}, {b}>," for a, b, c in faces]
    block[-1] = block[-1].rstrip(",")
    block += ["  }", "  inside_vector <0, 0, 1>", "}", END]
    text = POV.read_text()
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    POV.write_text(head + "\n".join(block) + tail)
    print(f"glass-stack-diamond.py: wrote {len(vertices)} vertices and {len(faces)} triangles into {POV}")


if __name__ == "__main__":
    main()
