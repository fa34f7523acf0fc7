#!/usr/bin/env bash
# Builds `glint` with profile-guided optimisation (PGO): an instrumented build renders a
# training set, LLVM merges the counts, and a second build lays out and inlines the code by
# them. Same source, same arithmetic: the script checks that the result renders every example
# byte for byte as `cargo build --release` does, and fails if not. docs/performance.md has its
# gain (the row "profile-guided optimisation").
#
# Usage, from anywhere in the repository:
#   bench/pgo-build.sh [--print-path]
#     --print-path   print only the built binary's path on stdout (for bench/peers.sh --pgo)
# Environment: RUSTFLAGS_EXTRA (added to both builds, e.g. "-C target-cpu=x86-64-v3"; the
# check then compares against a plain build with the same flags), CARGO_BUILD_JOBS.
#
# The training set leaves out the three scenes that bench/peers.sh times against POV-Ray
# (whitted, glass-stack, many-spheres), so that they are not their own training: it renders
# the other examples that need no download, and runs `glint bench` on the examples' bunny.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

print_path=0
case ${1:-} in
  --print-path) print_path=1 ;;
  "") ;;
  -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
  *) echo "pgo-build: unknown argument $1 (see --help)" >&2; exit 2 ;;
esac
log() { echo "pgo-build: $*" >&2; }

host=$(rustc -vV | sed -n 's/^host: //p')
profdata="$(rustc --print sysroot)/lib/rustlib/$host/bin/llvm-profdata"
if [ ! -x "$profdata" ]; then
  log "installing llvm-profdata (rustup component add llvm-tools)"
  rustup component add llvm-tools >&2 || { log "cannot install llvm-tools: no PGO build"; exit 1; }
fi

extra=${RUSTFLAGS_EXTRA:-}
work="$root/target/pgo-work"
profiles="$work/profiles"
rm -rf "$profiles"
mkdir -p "$profiles"
# --target: RUSTFLAGS then reach only the target's crates, so build scripts and proc macros
# are neither instrumented nor optimised by the profile.
log "1/4 instrumented build (target/pgo-work)"
RUSTFLAGS="$extra -C profile-generate=$profiles" \
  cargo build --release --quiet -p glint-cli --target "$host" --target-dir "$work" >&2
instrumented="$work/$host/release/glint"

log "2/4 training renders"
training=$(mktemp -d /tmp/pgo-training.XXXXXX)
trap 'rm -rf "$training"' EXIT
for scene in coloured-shadows diamond refractive-indices shapes water-glass; do
  "$instrumented" render "examples/$scene.toml" -W 320 -H 180 -q -o "$training/$scene.png" >&2
done
"$instrumented" bench --mesh examples/meshes/bunny.ply --rays 100000 --width 320 --height 180 --repeat 1 >/dev/null

log "3/4 merging the profiles, then the optimised build (target/pgo)"
"$profdata" merge -o "$work/merged.profdata" "$profiles"
RUSTFLAGS="$extra -C profile-use=$work/merged.profdata" \
  cargo build --release --quiet -p glint-cli --target "$host" --target-dir target/pgo >&2
optimised="$root/target/pgo/$host/release/glint"

log "4/4 checking it renders every example as the plain build does"
if [ -n "$extra" ]; then
  RUSTFLAGS="$extra" cargo build --release --quiet -p glint-cli --target "$host" --target-dir target/pgo-plain >&2
  plain="$root/target/pgo-plain/$host/release/glint"
else
  cargo build --release --quiet -p glint-cli >&2
  plain="$root/target/release/glint"
fi
for file in examples/*.toml; do
  scene=$(basename "$file" .toml)
  # The glass dragon needs bench/fetch-models.sh's download.
  if [ "$scene" = glass-dragon ] && [ ! -f bench/.cache/models/dragon.ply ]; then
    log "no dragon (bench/fetch-models.sh): $file not compared"
    continue
  fi
  "$plain" render "$file" -W 160 -H 90 -q -o "$training/$scene-plain.png" >/dev/null
  "$optimised" render "$file" -W 160 -H 90 -q -o "$training/$scene-pgo.png" >/dev/null
  if ! cmp -s "$training/$scene-plain.png" "$training/$scene-pgo.png"; then
    log "the PGO build renders $file differently from the plain build: not using it"
    rm -f "$optimised"
    exit 1
  fi
done

if [ "$print_path" = 1 ]; then
  echo "$optimised"
else
  log "built $optimised"
fi
