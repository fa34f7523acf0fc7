#!/usr/bin/env bash
# glint against POV-Ray 3.7 in time to equal quality, on the sampled effects of issue 31: an
# area light (`area_light ... adaptive 1 jitter`), focal blur (`focal_blur`) and adaptive
# anti-aliasing (`+A0.3`). A faster but noisier image must not win, so each renderer runs a
# ladder of settings, every image is compared with a converged reference, and the table gives
# the time each needs to reach the same PSNR (bench/PEERS.md, "Time to equal quality").
#
# Usage, from anywhere in the repository:
#   bench/quality.sh [--quick] [--runs N] [--out DIR]
#     --quick   320x180, 1 run, no idle gating, short ladders: checks the harness end to end
#               in about a minute. Its times mean nothing.
#     --runs N  timed runs of each step (default 2, or $RUNS), alternating glint and POV-Ray
#     --out DIR results folder (default /tmp/quality, or $OUT): records, images, tables
# Environment: RUNS, OUT, THREADS (default: nproc), WIDTH/HEIGHT (default 960x540), PAIRS
# (default "area-light focal-blur adaptive-aa"), GATE_TRIES (default 8, bench/idle_gate.py),
# CARGO_TARGET_DIR (passed to cargo).
# Then, or again later: python3 bench/quality_table.py DIR (quality.sh runs it at the end).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

quick=0
runs=${RUNS:-2}
out=${OUT:-/tmp/quality}
while [ $# -gt 0 ]; do
  case $1 in
    --quick) quick=1 ;;
    --runs) runs=$2; shift ;;
    --out) out=$2; shift ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "quality: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
threads=${THREADS:-$(nproc)}
width=${WIDTH:-960}
height=${HEIGHT:-540}
tries=${GATE_TRIES:-8}
gate=1
if [ "$quick" = 1 ]; then
  runs=1; width=${WIDTH:-320}; height=${HEIGHT:-180}; gate=0
fi
glint=${CARGO_TARGET_DIR:-target}/release/glint

log() { echo "quality: $*" >&2; }

if ! command -v povray >/dev/null; then
  log "installing POV-Ray (apt-get install -y povray)"
  apt-get update -qq && apt-get install -y -qq povray
fi
log "building glint (cargo build --release)"
cargo build --release --quiet

mkdir -p "$out/raw" "$out/images" "$out/scenes"
rm -f "$out"/raw/* "$out"/images/* "$out"/scenes/* "$out"/steps.tsv "$out"/tables.md
# POV-Ray may write only to . and /tmp (Debian's povray.conf): its images go through /tmp.
povtmp=$(mktemp -d /tmp/quality-pov.XXXXXX)
trap 'rm -rf "$povtmp"' EXIT

{
  echo "date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
  echo "mode: $([ "$quick" = 1 ] && echo quick || echo full), runs $runs, ${width}x${height}, threads $threads, gated by idle_gate: $([ "$gate" = 1 ] && echo yes || echo no)"
  echo "glint: $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- crates Cargo.toml Cargo.lock || echo ' plus uncommitted changes') (cargo build --release)"
  echo "povray: $(povray --version 2>&1 | grep -m1 '^POV-Ray' || echo unknown)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'), $(nproc) CPUs"
} >"$out/meta.txt"
cat "$out/meta.txt" >&2

# timed NAME CMD...: one timed run through bench/idle_gate.py, appended to raw/NAME.jsonl.
timed() {
  local name=$1; shift
  local how=(--tries "$tries")
  [ "$gate" = 1 ] || how=(--ungated)
  python3 bench/idle_gate.py --out "$out/raw/$name.jsonl" "${how[@]}" -- "$@" 2>>"$out/raw/idle_gate.log" \
    || log "no accepted run of $name (see raw/idle_gate.log)"
}

# area_scene N ADAPTIVE: bench/quality/area-light.toml with an N x N light, adaptive or not.
area_scene() {
  local file="$out/scenes/area-light-$1-$2.toml"
  sed -e "s/^samples = 5 .*/samples = $1/" \
      -e "$([ "$2" = adaptive ] && echo 's/^adaptive = 1$/&/' || echo 's/^adaptive = 1$//')" \
      bench/quality/area-light.toml >"$file"
  echo "$file"
}

# The ladders: one line a step, "pair|renderer|series|setting|command". The command writes
# the image to @IMG. Each renderer's converged image is its "reference" step, untimed; glint's
# is the reference every image is measured against, POV-Ray's checks it (their PSNR is the
# two models' difference, the most any step of POV-Ray can reach against glint's reference).
steps() {
  local gl=("$glint" render) pov=(povray -D +WT"$threads" +W"$width" +H"$height" +FN)
  local size=(-W "$width" -H "$height" -t "$threads" -q)
  local area_n="2 3 5 9 17" blur_s="2 3 4 6 8 12" blur_b="4 9 16 36 64 144" blur_t="0.04 0.02 0.01 0.005" blur_a="3 4 6 8" aa_s="2 3 4 6" aa_r="2 3 4 5"
  if [ "$quick" = 1 ]; then
    area_n="3 9"; blur_s="3 6"; blur_b="9 36"; blur_t="0.02"; blur_a="4"; aa_s="2 4"; aa_r="2 4"
  fi
  for pair in ${PAIRS:-area-light focal-blur adaptive-aa}; do
    case $pair in
      area-light)
        echo "$pair|glint|reference|32x32 full|${gl[*]} $(area_scene 32 full) ${size[*]} -s 1 -o @IMG"
        echo "$pair|povray|reference|33x33 full|${pov[*]} -A +Ibench/quality/area-light.pov Declare=Area_N=33 Declare=Area_Adaptive=100 +O@IMG"
        for n in $area_n; do
          echo "$pair|glint|adaptive 1 jitter|$n x $n|${gl[*]} $(area_scene "$n" adaptive) ${size[*]} -s 1 -o @IMG"
          echo "$pair|glint|jitter|$n x $n|${gl[*]} $(area_scene "$n" full) ${size[*]} -s 1 -o @IMG"
          echo "$pair|povray|adaptive 1 jitter|$n x $n|${pov[*]} -A +Ibench/quality/area-light.pov Declare=Area_N=$n +O@IMG"
        done ;;
      focal-blur)
        echo "$pair|glint|reference|-s 16|${gl[*]} bench/quality/focal-blur.toml ${size[*]} -s 16 -o @IMG"
        echo "$pair|povray|reference|blur_samples 256, variance 0|${pov[*]} -A +Ibench/quality/focal-blur.pov Declare=Blur_Samples=256 Declare=Blur_Variance=0 +O@IMG"
        for s in $blur_s; do
          echo "$pair|glint|stratified|-s $s|${gl[*]} bench/quality/focal-blur.toml ${size[*]} -s $s -o @IMG"
        done
        for s in $blur_a; do
          echo "$pair|glint|--adaptive=0.1|-s $s|${gl[*]} bench/quality/focal-blur.toml ${size[*]} -s $s --adaptive=0.1 -o @IMG"
        done
        for t in $blur_t; do
          echo "$pair|glint|-s 12 --noise-target|$t|${gl[*]} bench/quality/focal-blur.toml ${size[*]} -s 12 --noise-target $t -o @IMG"
        done
        for b in $blur_b; do
          echo "$pair|povray|confidence 0.9, variance 1/128|blur_samples $b|${pov[*]} -A +Ibench/quality/focal-blur.pov Declare=Blur_Samples=$b +O@IMG"
        done ;;
      adaptive-aa)
        local whitted="$out/scenes/whitted.toml"
        sed -e 's/material = "glass"/material = { preset = "glass", fresnel = "none" }/' examples/whitted.toml >"$whitted"
        echo "$pair|glint|reference|-s 16|${gl[*]} $whitted ${size[*]} -s 16 -o @IMG"
        echo "$pair|povray|reference|+A0.0 +AM1 +R8 -J|${pov[*]} +A0.0 +AM1 +R8 -J +Ibench/povray/whitted.pov +O@IMG"
        for s in $aa_s; do
          echo "$pair|glint|--adaptive=0.3|-s $s|${gl[*]} $whitted ${size[*]} -s $s --adaptive=0.3 -o @IMG"
          echo "$pair|glint|--adaptive=0.1|-s $s|${gl[*]} $whitted ${size[*]} -s $s --adaptive=0.1 -o @IMG"
        done
        for r in $aa_r; do
          echo "$pair|povray|+A0.3 +AM1|+R$r|${pov[*]} +A0.3 +AM1 +R$r +Ibench/povray/whitted.pov +O@IMG"
        done ;;
      *) log "unknown pair $pair"; exit 2 ;;
    esac
  done
}
steps >"$out/steps.txt"

# One untimed run of each renderer first, so the first timed run starts as the others do.
"$glint" render examples/whitted.toml -W 64 -H 64 -s 1 -q -o "$povtmp/warm-up.png" >/dev/null 2>&1 || true
povray -D -A +W64 +H64 +FN +Ibench/povray/whitted.pov +O"$povtmp/warm-up-pov.png" >/dev/null 2>&1 || true

# Every step: its image (in images/, named by its line in steps.txt), timed unless it is a
# reference. Runs alternate glint and POV-Ray steps as the lines do.
index=0
while IFS='|' read -r pair renderer series setting command; do
  index=$((index + 1))
  name=$(printf '%s-%02d-%s' "$pair" "$index" "$renderer")
  image="$povtmp/$name.png"
  run=${command//@IMG/$image}
  if [ "$series" = reference ]; then
    log "$pair: $renderer reference ($setting), untimed"
    sh -c "$run" >"$out/raw/$name.log" 2>&1 || log "the $renderer reference of $pair failed (raw/$name.log)"
  else
    for r in $(seq "$runs"); do
      log "$pair: $renderer $series, $setting, run $r of $runs"
      timed "$name" sh -c "$run 2>&1"
    done
  fi
  cp "$image" "$out/images/$name.png" 2>/dev/null || log "no image for $name"
  printf '%s\t%s\t%s\t%s\t%s\n' "$name" "$pair" "$renderer" "$series" "$setting" >>"$out/steps.tsv"
done <"$out/steps.txt"

python3 bench/quality_table.py "$out" --glint "$glint" | tee "$out/tables.md"
log "records in $out/raw, images in $out/images, tables in $out/tables.md"
