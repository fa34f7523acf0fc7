#!/usr/bin/env python3
"""Writes bench/povray/many-spheres.pov, the POV-Ray 3.7 equivalent of examples/many-spheres.toml.

Reads the glint scene with tomllib, so the two files never drift apart: run it again after
changing the TOML (or examples/generate/many-spheres.py). It translates only what the scene
uses (spheres, planes, point and directional lights, solid-colour materials built from the
defaults, a ready material or another material) and stops with an error on anything else
rather than write a scene that renders differently. README.md explains each mapping.

Usage (from the repository root):
    python3 bench/povray/many-spheres-pov.py [--scene examples/many-spheres.toml]
                                             [--output bench/povray/many-spheres.pov]
                                             [--max-depth 8]

--max-depth is glint's max_depth; the default 8 is the benchmark's `glint render -d 8`, not the
TOML's own value. POV-Ray's max_trace_level is max_depth + 1 (see README.md). A render may also
override it with `Declare=Max_Depth=N` on the povray command line.
"""
import argparse
import math
import sys
import tomllib
from pathlib import Path

# glint-core/src/material/mod.rs: Material::default()
DEFAULT = dict(color=[0.8] * 3, ambient=[0.1] * 3, diffuse=0.9, specular=[0.0] * 3, shininess=32.0,
               specular_model="phong", emissive=[0.0] * 3, reflective=[0.0] * 3,
               transparency=[0.0] * 3, ior=1.0)


def r0(ior):
    """Normal-incidence Fresnel reflectance against vacuum (glint's normal_incidence_reflectance)."""
    return ((ior - 1.0) / (ior + 1.0)) ** 2


def dielectric(ior, tint, shininess):
    r = r0(ior)
    return dict(DEFAULT, color=[1.0] * 3, ambient=[0.0] * 3, diffuse=0.0, specular=[1.0] * 3,
                shininess=shininess, reflective=[r] * 3, transparency=[c * (1.0 - r) for c in tint], ior=ior)


# glint-core/src/material/ready.rs: ReadyMaterial::material()
READY = {
    "glass": dielectric(1.51, [1.0, 1.0, 1.0], 300.0),
    "water": dielectric(1.333, [0.9, 0.96, 1.0], 200.0),
    "diamond": dielectric(2.417, [1.0, 1.0, 1.0], 800.0),
    "mirror": dict(DEFAULT, color=[0.0] * 3, ambient=[0.0] * 3, diffuse=0.0, specular=[1.0] * 3,
                   shininess=1000.0, reflective=[0.9] * 3),
    "chrome": dict(DEFAULT, color=[0.55, 0.56, 0.6], ambient=[0.05] * 3, diffuse=0.15, specular=[0.8] * 3,
                   shininess=250.0, reflective=[0.6, 0.62, 0.66]),
    "plastic": dict(DEFAULT, color=[0.8] * 3, ambient=[0.1] * 3, diffuse=0.8, specular=[0.6] * 3,
                    shininess=80.0, specular_model="blinn"),
    "matte": dict(DEFAULT, color=[0.8] * 3, ambient=[0.1] * 3, diffuse=0.9, specular=[0.0] * 3),
}
COLOR_KEYS = {"color", "ambient", "specular", "emissive", "reflective", "transparency"}
KNOWN_KEYS = COLOR_KEYS | {"preset", "extends", "diffuse", "shininess", "specular_model", "ior"}


def fail(message):
    sys.exit(f"many-spheres-pov.py: {message}")


def colour(value, what):
    if isinstance(value, (int, float)):
        return [float(value)] * 3
    if isinstance(value, list) and len(value) == 3 and all(isinstance(v, (int, float)) for v in value):
        return [float(v) for v in value]
    fail(f"{what}: only [r, g, b] or a number is translated, not {value!r} (patterns, hex colours)")


def resolve(name, definitions, seen=()):
    """A glint material name, resolved like glint-scene/src/schema/materials.rs."""
    if name in definitions:
        if name in seen:
            fail(f"material `{name}` extends itself")
        dto = definitions[name]
        unknown = set(dto) - KNOWN_KEYS
        if unknown:
            fail(f"material `{name}`: keys {sorted(unknown)} are not translated")
        if "preset" in dto:
            base = dict(READY[dto["preset"]])
        elif "extends" in dto:
            base = resolve(dto["extends"], definitions, seen + (name,))
        else:
            base = dict(DEFAULT)
        for key, value in dto.items():
            if key in COLOR_KEYS:
                base[key] = colour(value, f"material `{name}` key `{key}`")
            elif key in ("diffuse", "shininess"):
                base[key] = float(value)
            elif key == "ior":
                if not isinstance(value, (int, float)):
                    fail(f"material `{name}`: named ior {value!r} is not translated")
                base[key] = float(value)
            elif key == "specular_model":
                base[key] = value
        return base
    if name in READY:
        return dict(READY[name])
    fail(f"unknown material `{name}`")


def vec(v):
    return "<" + ", ".join(f"{x:.10g}" for x in v) + ">"


def rgb(c):
    return f"rgb {c[0]:.10g}" if c[0] == c[1] == c[2] else "rgb " + vec(c)


def pov_texture(m, name, inside=False):
    """A POV-Ray texture for a resolved glint material (README.md, "Materials")."""
    t = m["transparency"]
    if t[0] != t[1] or t[1] != t[2]:
        fail(f"material `{name}`: coloured transparency is not translated")
    t = t[0]
    a = 1.0 - t  # POV-Ray scales ambient, emission and diffuse by the opacity 1 - f - t; glint does not
    local = not inside
    if local and a <= 0.0 and (m["diffuse"] > 0 or max(m["ambient"]) > 0 or max(m["emissive"]) > 0):
        fail(f"material `{name}`: fully transparent with diffuse, ambient or emissive cannot be matched")
    scale = 1.0 / a if a > 0 else 0.0
    pigment = f"rgbt <{m['color'][0]:.10g}, {m['color'][1]:.10g}, {m['color'][2]:.10g}, {t:.10g}>" if t > 0 \
        else rgb(m["color"])
    finish = []
    if local:
        finish.append(f"ambient {rgb([k * scale for k in m['ambient']])}")
        finish.append(f"diffuse {m['diffuse'] * scale:.10g}")
        if max(m["emissive"]) > 0:
            if min(m["color"]) <= 0:
                fail(f"material `{name}`: emissive on a colour with a zero channel is not translated")
            # POV-Ray's emission is multiplied by the pigment; glint's emissive is not.
            finish.append(f"emission {rgb([e / c * scale for e, c in zip(m['emissive'], m['color'])])}")
        else:
            finish.append("emission 0")
    else:
        finish.append("ambient 0 diffuse 0 emission 0")
    s = m["specular"]
    if s[0] != s[1] or s[1] != s[2]:
        fail(f"material `{name}`: coloured specular is not translated")
    if local and s[0] > 0 and m["specular_model"] == "blinn":
        # POV-Ray's specular is Blinn (N.H)^(1/roughness)
        finish.append(f"phong 0 specular {s[0]:.10g} roughness {1.0 / m['shininess']:.10g}")
    elif local and s[0] > 0:
        # POV-Ray's phong is (R.L)^phong_size with R the mirrored view ray = glint's (R.V)^n
        finish.append(f"phong {s[0]:.10g} phong_size {m['shininess']:.10g} specular 0")
    else:
        finish.append("phong 0 specular 0")
    finish.append(f"reflection {rgb(m['reflective'])}")
    return f"texture {{\n  pigment {{ {pigment} }}\n  finish {{ {' '.join(finish)} }}\n}}"


def pov_name(name):
    return "M_" + "".join(ch if ch.isalnum() else "_" for ch in name)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default="examples/many-spheres.toml")
    ap.add_argument("--output", default="bench/povray/many-spheres.pov")
    ap.add_argument("--max-depth", type=int, default=8)
    args = ap.parse_args()
    scene = tomllib.loads(Path(args.scene).read_text())
    render = scene.get("render", {})
    unknown = set(render) - {"width", "height", "samples", "max_depth", "background", "ambient", "min_weight"}
    if unknown:
        fail(f"[render] keys {sorted(unknown)} are not translated")
    background = colour(render.get("background", 0.0), "background")
    ambient = colour(render.get("ambient", 1.0), "ambient")
    min_weight = float(render.get("min_weight", 0.001))
    camera = scene["camera"]
    if set(camera) - {"position", "look_at", "fov", "up"}:
        fail(f"[camera] keys {sorted(set(camera) - {'position', 'look_at', 'fov', 'up'})} are not translated")
    definitions = scene.get("materials", {})

    out = [f"""// POV-Ray 3.7 equivalent of {args.scene} (glint). Generated by bench/povray/many-spheres-pov.py
// from that file: edit the generator or the TOML, not this file. See README.md in this folder.
// Render: povray -D +WT2 -A +W1920 +H1080 +FN +Ibench/povray/many-spheres.pov +O/tmp/pov-many-spheres.png
#version 3.7;

// glint's max_depth (the benchmark's -d {args.max_depth}; the TOML says {render.get('max_depth', 8)}): override
// with Declare=Max_Depth=N. max_trace_level N + 1 shades N + 1 hits along a path, as glint does.
#ifndef (Max_Depth) #declare Max_Depth = {args.max_depth}; #end
// glint's min_weight (--min-weight): override with Declare=Min_Weight=W
#ifndef (Min_Weight) #declare Min_Weight = {min_weight:.10g}; #end

global_settings {{
  assumed_gamma 1.0
  ambient_light {rgb(ambient)}
  max_trace_level Max_Depth + 1
  adc_bailout Min_Weight
}}

background {{ {rgb(background)} }}

// glint's fov is vertical; POV-Ray's angle is horizontal
camera {{
  perspective
  location {vec(camera['position'])}
  sky {vec(camera.get('up', [0, 1, 0]))}
  up y
  right x * image_width / image_height
  angle 2 * degrees(atan(tan(radians({camera['fov']} / 2)) * image_width / image_height))
  look_at {vec(camera['look_at'])}
}}
"""]

    for i, light in enumerate(scene.get("light", [])):
        kind = light.get("type", "point")
        if set(light) - {"type", "position", "direction", "intensity", "color"}:
            fail(f"light {i + 1}: keys {sorted(set(light) - {'type', 'position', 'direction', 'intensity', 'color'})}"
                 " are not translated")
        c = [k * float(light.get("intensity", 1.0)) for k in colour(light.get("color", 1.0), "light color")]
        if kind == "point":
            out.append(f"light_source {{ {vec(light['position'])} color {rgb(c)} }}")
        elif kind == "directional":
            d = light["direction"]
            n = math.sqrt(sum(x * x for x in d))
            d = [x / n for x in d]
            # A parallel light: L = normalize(location - point_at) everywhere. Its shadow feelers
            # stop at the plane through `location`, so put that far beyond the scene.
            far = [-1.0e4 * x for x in d]
            out.append(f"light_source {{ {vec(far)} color {rgb(c)} parallel point_at <0, 0, 0> }}")
        else:
            fail(f"light {i + 1}: type {kind!r} is not translated")
    out.append("")

    objects = scene.get("object", [])
    used = []
    for obj in objects:
        name = obj.get("material")
        if not isinstance(name, str):
            fail(f"object {obj.get('name', '?')}: only named materials are translated")
        if name not in used:
            used.append(name)
    for name in used:
        m = resolve(name, definitions)
        out.append(f"// material `{name}`")
        out.append(f"#declare {pov_name(name)} = {pov_texture(m, name)}")
        if max(m["transparency"]) > 0:
            # glint adds no local colour at hits from inside a transparent object
            out.append(f"#declare {pov_name(name)}_inside = {pov_texture(m, name, inside=True)}")
    out.append("")

    for i, obj in enumerate(objects):
        if set(obj) - {"name", "type", "center", "radius", "point", "normal", "material"}:
            fail(f"object {i + 1}: keys {sorted(set(obj) - {'name', 'type', 'center', 'radius', 'point', 'normal', 'material'})}"
                 " are not translated")
        m = resolve(obj["material"], definitions)
        tex = f"texture {{ {pov_name(obj['material'])} }}"
        if max(m["transparency"]) > 0:
            tex += f" interior_texture {{ {pov_name(obj['material'])}_inside }} interior {{ ior {m['ior']:.10g} }}"
        kind = obj["type"]
        if kind == "sphere":
            out.append(f"sphere {{ {vec(obj.get('center', [0, 0, 0]))}, {obj.get('radius', 1.0):.10g} {tex} }}")
        elif kind == "plane":
            n = obj.get("normal", [0, 1, 0])
            norm = math.sqrt(sum(x * x for x in n))
            n = [x / norm for x in n]
            p = obj.get("point", [0, 0, 0])
            out.append(f"plane {{ {vec(n)}, {sum(a * b for a, b in zip(n, p)):.10g} {tex} }}")
        else:
            fail(f"object {i + 1}: type {kind!r} is not translated")
    Path(args.output).write_text("\n".join(out) + "\n")
    print(f"wrote {args.output}: {len(objects)} objects, {len(scene.get('light', []))} lights, "
          f"{len(used)} materials", file=sys.stderr)


if __name__ == "__main__":
    main()
