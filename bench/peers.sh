#!/usr/bin/env bash
# glint against its peers, in one command (issue 6): POV-Ray 3.7 on four scene pairs, glint's
# thread scaling, start-up time, and Embree 4 on the dragon. bench/PEERS.md describes it all.
#
# Usage, from anywhere in the repository:
#   bench/peers.sh [--quick] [--runs N] [--out DIR] [--no-embree] [--pgo]
#     --quick      320x180, 1 run, no idle gating, Embree on a small mesh with few rays:
#                  checks the whole harness end to end in about a minute. Its times mean nothing.
#     --runs N     timed runs of each renderer per case (default 3, or $RUNS), alternating A B A B
#     --out DIR    results folder (default /tmp/peers, or $OUT): raw records, images, tables
#     --no-embree  skip the Embree comparison
#     --pgo        time glint's profile-guided build (bench/pgo-build.sh, about 7 minutes more)
# Environment: RUNS, OUT, THREADS (default: nproc; POV-Ray +WT$THREADS and glint -t $THREADS),
# WIDTH/HEIGHT (default 1920x1080), PAIRS (the scene pairs, default
# "whitted:8 glass-stack:10 many-spheres:8 optics:8": name:depth), GATE_TRIES (default 8: attempts of each timed run, see
# bench/idle_gate.py), CARGO_BUILD_JOBS and CARGO_TARGET_DIR (passed to cargo).
# Then, or again later: python3 bench/peers_table.py DIR (peers.sh runs it at the end).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

quick=0
embree=1
pgo=0
runs=${RUNS:-3}
out=${OUT:-/tmp/peers}
while [ $# -gt 0 ]; do
  case $1 in
    --quick) quick=1 ;;
    --runs) runs=$2; shift ;;
    --out) out=$2; shift ;;
    --no-embree) embree=0 ;;
    --pgo) pgo=1 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "peers: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
threads=${THREADS:-$(nproc)}
width=${WIDTH:-1920}
height=${HEIGHT:-1080}
tries=${GATE_TRIES:-8}
gate=1
if [ "$quick" = 1 ]; then
  runs=1; width=${WIDTH:-320}; height=${HEIGHT:-180}; gate=0
fi
# Where `cargo build --release` puts the binary: target/, or $CARGO_TARGET_DIR when set.
glint=${CARGO_TARGET_DIR:-target}/release/glint

log() { echo "peers: $*" >&2; }

# --- what it needs -------------------------------------------------------------------------
if ! command -v povray >/dev/null; then
  log "installing POV-Ray (apt-get install -y povray)"
  apt-get update -qq && apt-get install -y -qq povray
fi
log "building glint (cargo build --release)"
cargo build --release --quiet
build="cargo build --release"
if [ "$pgo" = 1 ]; then
  log "building glint with profile-guided optimisation (bench/pgo-build.sh)"
  glint=$(bash bench/pgo-build.sh --print-path)
  build="profile-guided, bench/pgo-build.sh"
fi
if [ "$embree" = 1 ]; then
  bash bench/embree/setup.sh
fi

mkdir -p "$out/raw" "$out/images"
rm -f "$out"/raw/* "$out"/images/* "$out"/diff-*.txt "$out"/tables.md
# POV-Ray may write only to . and /tmp (Debian's povray.conf): its images go through /tmp.
povtmp=$(mktemp -d /tmp/peers-pov.XXXXXX)
trap 'rm -rf "$povtmp"' EXIT

{
  echo "date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
  echo "mode: $([ "$quick" = 1 ] && echo quick || echo full), runs $runs, ${width}x${height}, threads $threads, gated by idle_gate: $([ "$gate" = 1 ] && echo yes || echo no)"
  echo "glint: $(ls -l --time-style=full-iso "$glint" | awk '{print $6, $7}') $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- crates Cargo.toml Cargo.lock || echo ' plus uncommitted changes') ($build)"
  echo "povray: $(povray --version 2>&1 | grep -m1 '^POV-Ray' || echo unknown)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'), $(nproc) CPUs"
} >"$out/meta.txt"
cat "$out/meta.txt" >&2

# timed NAME CMD...: one timed run through bench/idle_gate.py, its record appended to
# raw/NAME.jsonl (a JSON line, then the command's output). Gated, it waits for an idle machine
# and retries a run that overlapped other load; a case with no accepted run is left out of the
# tables, not fatal. Ungated (--quick), it runs once.
timed() {
  local name=$1; shift
  local how=(--tries "$tries")
  [ "$gate" = 1 ] || how=(--ungated)
  python3 bench/idle_gate.py --out "$out/raw/$name.jsonl" "${how[@]}" -- "$@" 2>>"$out/raw/idle_gate.log" \
    || log "no accepted run of $name (see raw/idle_gate.log)"
}

# One untimed run of each renderer first, so that the first timed run starts as the others do
# and not right after the build: in the run of 2026-12-13 22:53 the first timed glint run took
# 0.58 s against 0.50 and 0.52 s for the next two, with a fifth more CPU time.
log "warming up: one untimed run of each renderer"
"$glint" render examples/whitted.toml -W 64 -H 64 -s 1 -q -o "$povtmp/warm-up.png" >/dev/null 2>&1 || true
povray -D -A +W64 +H64 +FN +Ibench/povray/whitted.pov +O"$povtmp/warm-up-pov.png" >/dev/null 2>&1 || true

# The pairs: glint scene, POV-Ray scene, glint's max_depth (the .pov files default to the same).
# The first three are the seed's model on both sides: their POV-Ray scenes have no Fresnel, so
# glint renders its examples with the ready dielectrics' fixed split (`fresnel = "none"` on
# glass, water and diamond, what they were before issue 30), written to $out/scenes. The
# optics pair (Fresnel, fade, dispersion; bench/PEERS.md) has its glint half beside its .pov.
pairs=${PAIRS:-"whitted:8 glass-stack:10 many-spheres:8 optics:8"}
mkdir -p "$out/scenes"
ln -sfn "$root/examples/meshes" "$out/scenes/meshes"   # glass-stack's brilliant
glint_scene() {
  local scene=$1
  if [ -f "bench/povray/$scene.toml" ]; then
    echo "bench/povray/$scene.toml"
    return
  fi
  sed -e 's/^preset = "\(glass\|water\|diamond\)"$/&\nfresnel = "none"/' \
      -e 's/material = "\(glass\|water\|diamond\)"/material = { preset = "\1", fresnel = "none" }/' \
      "examples/$scene.toml" >"$out/scenes/$scene.toml"
  echo "$out/scenes/$scene.toml"
}

# --- 1. POV-Ray against glint: 1 sample per pixel, and 3x3 ----------------------------------
# 3x3 in POV-Ray: sampling method 1 with threshold 0 supersamples every pixel on a regular 3x3
# grid (+R3, jitter off) and averages it with the pixel's first, centre ray: 10 camera rays per
# pixel. glint -s 3: 9 jittered samples, one per cell of the 3x3 grid (see PEERS.md).
for setting in 1spp 3x3; do
  case $setting in
    1spp) gs="-s 1"; ps="-A" ;;
    3x3) gs="-s 3"; ps="+A0.0 +AM1 +R3 -J" ;;
  esac
  for pair in $pairs; do
    scene=${pair%%:*}; depth=${pair##*:}
    gimg="$out/images/$scene-$setting-glint.png"
    pimg="$povtmp/$scene-$setting-pov.png"
    for run in $(seq "$runs"); do
      log "$scene $setting, run $run of $runs: glint, then POV-Ray"
      timed "glint-$scene-$setting" sh -c \
        "$glint render $(glint_scene "$scene") -W $width -H $height $gs -d $depth -t $threads -q -o $gimg 2>&1"
      # POV-Ray prints its statistics (Trace Time, rays, samples) on stderr: 2>&1 keeps them.
      timed "pov-$scene-$setting" sh -c \
        "povray -D +WT$threads $ps +W$width +H$height +FN +Ibench/povray/$scene.pov +O$pimg 2>&1"
    done
    cp "$pimg" "$out/images/" 2>/dev/null || log "no POV-Ray image for $scene $setting"
    "$glint" diff "$gimg" "$out/images/$scene-$setting-pov.png" >"$out/diff-$scene-$setting.txt" 2>&1 || true
  done
done

# --- 2. glint's thread scaling: -t 1 against -t THREADS, 1 sample per pixel -----------------
# startup_probe.py times each run to the microsecond, from inside the gate's record: the
# speedup of a run as short as whitted's on 2 threads needs the finer figure.
for pair in $pairs; do
  scene=${pair%%:*}; depth=${pair##*:}
  for run in $(seq "$runs"); do
    for t in 1 "$threads"; do
      log "$scene threads $t, run $run of $runs"
      timed "threads-$scene-$t" python3 bench/startup_probe.py \
        "$glint" render "$(glint_scene "$scene")" -W "$width" -H "$height" -s 1 -d "$depth" -t "$t" -q -o "$povtmp/threads.png"
    done
  done
done

# --- 3. start-up: process start to the first finished tile, whitted at 64x64 ---------------
# glint measures it itself (--stats: from the top of main to the end of the first tile);
# POV-Ray's console line for its first finished block bounds it from above. startup_probe.py
# times each run to the microsecond and keeps every output chunk with its arrival time.
for run in $(seq "$runs"); do
  log "start-up, run $run of $runs"
  timed startup-glint python3 bench/startup_probe.py \
    "$glint" render examples/whitted.toml -W 64 -H 64 -s 1 -d 8 -t "$threads" -q --stats=json -o "$povtmp/startup.png"
  timed startup-pov python3 bench/startup_probe.py \
    povray -D +WT"$threads" -A +W64 +H64 +FN +Ibench/povray/whitted.pov +O"$povtmp/startup-pov.png"
done

# --- 4. Embree 4 on the dragon --------------------------------------------------------------
if [ "$embree" = 1 ]; then
  if [ ! -f bench/.cache/models/dragon.ply ]; then
    bash bench/fetch-models.sh || log "fetch-models.sh failed: no dragon, no Embree comparison"
  fi
  if [ -f bench/.cache/models/dragon.ply ]; then
    log "Embree comparison (bench/embree/compare.sh)"
    embree_env=(OUT="$out/embree" RAYS="$out/embree-rays" GATE_TRIES="$tries" GLINT="$glint" GATED="$gate")
    if [ "$quick" = 1 ]; then
      embree_env+=(BENCH_ARGS="--mesh bench/.cache/models/dragon-4.ply --rays 100000 --width 320 --height 180 --repeat 1" EMBREE_ARGS="--repeat 1")
    fi
    env "${embree_env[@]}" bash bench/embree/compare.sh >"$out/embree.log" 2>&1 \
      || log "compare.sh failed (see $out/embree.log)"
    # Embree picks AVX2 at run time; glint's eight-wide AVX hierarchy needs a build for the
    # CPU (docs/performance.md), measured here on the same rays where the CPU has AVX2 (not
    # with --quick: the second build takes minutes).
    if [ "$quick" = 0 ] && grep -qw avx2 /proc/cpuinfo; then
      log "building glint for x86-64-v3 (target/x86-64-v3) and comparing it with Embree"
      RUSTFLAGS="-C target-cpu=x86-64-v3" cargo build --release --quiet --target-dir target/x86-64-v3
      embree_env=("${embree_env[@]/#OUT=*/OUT=$out/embree-x86-64-v3}")
      env "${embree_env[@]}" GLINT=target/x86-64-v3/release/glint bash bench/embree/compare.sh \
        >"$out/embree-x86-64-v3.log" 2>&1 || log "compare.sh failed (see $out/embree-x86-64-v3.log)"
    fi
  fi
fi

python3 bench/peers_table.py "$out" | tee "$out/tables.md"
log "raw records in $out/raw, images in $out/images, tables in $out/tables.md"
