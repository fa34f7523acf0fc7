#!/usr/bin/env bash
# Renders the gallery images from examples/, 480 pixels wide. Run from the repository root:
#   bash docs/gallery/render.sh
set -euo pipefail
cargo build --release --quiet
bash bench/fetch-models.sh   # glass-dragon needs the Stanford dragon
for scene in whitted refractive-indices water-glass diamond coloured-shadows many-spheres shapes glass-dragon; do
  ./target/release/glint render "examples/$scene.toml" -W 480 -H "$(
    awk -F' *= *' '/^width/ { w = $2 } /^height/ { h = $2 } END { printf "%d", 480 * h / w }' "examples/$scene.toml"
  )" -o "docs/gallery/$scene.png"
done
# The Ray Tracer Challenge's scenes, by the book's rules (640 x 400 as the file says).
./target/release/glint render examples/rtc/glass-and-mirrors.yml -W 480 -H 300 -o docs/gallery/rtc-glass-and-mirrors.png
