#!/usr/bin/env bash
# Times glint against POV-Ray 3.7 on whitted and many-spheres: 1920x1080, 1 sample per pixel,
# max depth 8, both cores. Each run goes through bench/idle_gate.py (waits until the machine is
# idle, discards runs disturbed by other load); glint and POV-Ray alternate.
# Usage, from anywhere in the repository: bench/povray/bench.sh [RUNS=5] [RESULTS_DIR=/tmp/povbench]
# Environment: GLINT (default target/release/glint, or under $CARGO_TARGET_DIR), GATE_TRIES
# (default 8: attempts per run), GATED (default 1; 0 runs each once, ungated, to check the
# script: its times mean nothing).
# Then: python3 bench/povray/summarize.py RESULTS_DIR
set -euo pipefail
RUNS=${1:-5}
DIR=$(mkdir -p "${2:-/tmp/povbench}" && cd "${2:-/tmp/povbench}" && pwd)
cd "$(dirname "$0")/../.."
GLINT=${GLINT:-${CARGO_TARGET_DIR:-target}/release/glint}
GATE=bench/idle_gate.py
GATE_MODE=(--tries "${GATE_TRIES:-8}")
[ "${GATED:-1}" = 1 ] || GATE_MODE=(--ungated)
command -v povray >/dev/null || { apt-get update -qq && apt-get install -y -qq povray; }
[ -x "$GLINT" ] || cargo build --release --quiet
ls -l --time-style=full-iso "$GLINT" > "$DIR/glint-binary.txt"
povray --version 2>&1 | grep -m1 '^POV-Ray' > "$DIR/povray-version.txt" || true
for scene in whitted many-spheres; do
  for run in $(seq "$RUNS"); do
    python3 "$GATE" --out "$DIR/glint-$scene.jsonl" "${GATE_MODE[@]}" -- sh -c \
      "$GLINT render examples/$scene.toml -W 1920 -H 1080 -s 1 -d 8 -o /tmp/glint-$scene.png --stats 2>&1"
    # POV-Ray writes its statistics (Trace Time) to stderr: 2>&1 keeps them in the record.
    python3 "$GATE" --out "$DIR/pov-$scene.jsonl" "${GATE_MODE[@]}" -- sh -c \
      "povray -D +WT2 -A +W1920 +H1080 +FN +Ibench/povray/$scene.pov +O/tmp/pov-$scene.png 2>&1"
  done
done
ls -l --time-style=full-iso "$GLINT" >> "$DIR/glint-binary.txt"
for scene in whitted many-spheres; do
  echo "== $scene"
  "$GLINT" diff "/tmp/glint-$scene.png" "/tmp/pov-$scene.png" | tee "$DIR/diff-$scene.txt"
done
