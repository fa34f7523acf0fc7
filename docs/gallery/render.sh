#!/usr/bin/env bash
# Renders the gallery images from examples/, 480 pixels wide. Run from the repository root:
#   bash docs/gallery/render.sh
# (the `glint` it runs is cargo's release build, in CARGO_TARGET_DIR where that is set).
set -euo pipefail
cargo build --release --quiet
glint="${CARGO_TARGET_DIR:-target}/release/glint"
bash bench/fetch-models.sh   # glass-dragon needs the Stanford dragon
# 480 pixels wide, as tall as the scene's own width and height say.
render_480() {
  "$glint" render "$1" -W 480 -H "$(
    awk -F' *= *' '/^width/ { w = $2 } /^height/ { h = $2 } END { printf "%d", 480 * h / w }' "$1"
  )" -o "$2"
}
for scene in whitted refractive-indices water-glass diamond coloured-shadows many-spheres shapes glass-dragon \
  dispersion absorption metals depth-of-field soft-shadows glossy motion-blur; do
  render_480 "examples/$scene.toml" "docs/gallery/$scene.png"
done
# The built-in scene's glass ball without Fresnel, beside whitted.png in gallery.md: the
# same scene with the ball's material the seed's fixed split, the normal-incidence
# reflectance of glass (4.13%) reflected and the rest refracted at every angle.
fixed_split="$(mktemp --suffix=.toml)"
trap 'rm -f "$fixed_split"' EXIT
sed 's/^material = "glass"$/material = { preset = "glass", reflective = 0.0413, transparency = 0.9587, fresnel = "none" }/' \
  examples/whitted.toml >"$fixed_split"
grep -q 'fresnel = "none"' "$fixed_split" # the glass ball's line was found and replaced
render_480 "$fixed_split" docs/gallery/whitted-fixed-split.png
# The Ray Tracer Challenge's scenes, by the book's rules (640 x 400 as the file says).
"$glint" render examples/rtc/glass-and-mirrors.yml -W 480 -H 300 -o docs/gallery/rtc-glass-and-mirrors.png
