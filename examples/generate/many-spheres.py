#!/usr/bin/env python3
"""Writes examples/many-spheres.toml: a 32 x 32 grid of small balls of mixed materials.

Deterministic (its own linear congruential generator, not Python's `random`), so running it
again writes the same file. Usage: python3 examples/generate/many-spheres.py
"""
from pathlib import Path

SIDE = 32
SPACING = 0.9


def lcg(seed):
    """Numerical Recipes' 32-bit LCG, as floats in [0, 1)."""
    state = seed
    while True:
        state = (1664525 * state + 1013904223) % 2**32
        yield state / 2**32


PALETTE = ["red", "orange", "yellow", "green", "teal", "blue", "violet", "white"]
COMMENT = '''# 1,024 balls of mixed materials on a grid, under three lights: a stress test of many
# objects, and the scene the performance comparison uses. Written by
# examples/generate/many-spheres.py; edit that, not this file.
#
# The objects come first because they are one inline array, `object = [...]`: in TOML a
# plain key after a [table] header belongs to that table.
'''
HEADER = '''
[render]
width = 960
height = 540
samples = 2
max_depth = 6
background = [0.55, 0.65, 0.8]

[camera]
position = [0.0, 9.0, -21.0]
look_at = [0.0, 0.0, -1.0]
fov = 42

[materials.ground]
color = [0.55, 0.55, 0.55]
ambient = 0.2
diffuse = 0.7
reflective = 0.15

[materials.red]
preset = "plastic"
color = [0.8, 0.1, 0.08]

[materials.orange]
preset = "plastic"
color = [0.9, 0.4, 0.05]

[materials.yellow]
preset = "plastic"
color = [0.9, 0.75, 0.1]

[materials.green]
preset = "plastic"
color = [0.15, 0.6, 0.15]

[materials.teal]
preset = "plastic"
color = [0.05, 0.55, 0.55]

[materials.blue]
preset = "plastic"
color = [0.1, 0.25, 0.8]

[materials.violet]
preset = "plastic"
color = [0.5, 0.15, 0.7]

[materials.white]
preset = "plastic"
color = [0.85, 0.85, 0.85]

[[light]]
type = "point"
position = [-12.0, 14.0, -12.0]
intensity = 0.55

[[light]]
type = "point"
position = [14.0, 10.0, -6.0]
intensity = 0.35

[[light]]
type = "directional"
direction = [0.2, -1.0, 0.4]
intensity = 0.25

'''


def main():
    uniform = lcg(2026)
    lines = [COMMENT, "object = [", '  { name = "ground", type = "plane", material = "ground" },']
    half = (SIDE - 1) * SPACING / 2
    for row in range(SIDE):
        for column in range(SIDE):
            radius = 0.2 + 0.18 * next(uniform)
            x = column * SPACING - half + (next(uniform) - 0.5) * 0.2
            z = row * SPACING - half + (next(uniform) - 0.5) * 0.2
            pick = next(uniform)
            if pick < 0.10:
                material = "glass"
            elif pick < 0.18:
                material = "mirror"
            elif pick < 0.30:
                material = "chrome"
            else:
                material = PALETTE[int(next(uniform) * len(PALETTE))]
            lines.append(
                f'  {{ type = "sphere", center = [{x:.3f}, {radius:.3f}, {z:.3f}], radius = {radius:.3f}, material = "{material}" }},'
            )
    lines.append("]")
    lines.append(HEADER)
    target = Path(__file__).resolve().parent.parent / "many-spheres.toml"
    target.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
