#!/usr/bin/env bash
# glint bench and Embree 4 (embreex) side by side on the same mesh and the same rays.
# Usage, from the repository root:  bash bench/embree/compare.sh
#   1. bench/embree/setup.sh: the venv bench/.cache/embree-venv with embreex and numpy (once);
#   2. bench/fetch-models.sh: the Stanford dragon, if missing;
#   3. glint bench --json --export-rays bench/.cache/rays (figures, and the rays it traced);
#   4. embree_bench.py --worker for each of glint's thread counts, on those rays;
#   5. one table: figure, glint, Embree, glint/Embree, per thread count.
# Each timed run (3 and each of 4) goes through bench/idle_gate.py, which waits for an idle
# machine and rejects and retries a run that overlapped other CPU load; the table says which runs
# it rejected. Environment: GLINT (default target/release/glint, or under $CARGO_TARGET_DIR;
# not rebuilt here), GATED (default 1; 0 runs each once, ungated), GATE_TRIES (default 8:
# attempts per run), OUT (default bench/.cache/embree-compare: the raw results), RAYS (default
# bench/.cache/rays), BENCH_ARGS (more arguments for glint bench, e.g.
# `--mesh bench/.cache/models/dragon-4.ply --rays 100000 --repeat 1` for a quick check; Embree
# reads the mesh rays.json names), EMBREE_ARGS (more arguments for embree_bench.py, e.g.
# `--repeat 1`).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
glint=${GLINT:-${CARGO_TARGET_DIR:-target}/release/glint}
gate_mode=(--tries "${GATE_TRIES:-8}")
[ "${GATED:-1}" = 1 ] || gate_mode=(--ungated)
out=${OUT:-bench/.cache/embree-compare}
rays=${RAYS:-bench/.cache/rays}
read -r -a bench_args <<<"${BENCH_ARGS:-}"
read -r -a embree_args <<<"${EMBREE_ARGS:-}"
python=bench/.cache/embree-venv/bin/python

bash bench/embree/setup.sh
if [ ! -f bench/.cache/models/dragon.ply ]; then
  bash bench/fetch-models.sh
fi
if [ ! -x "$glint" ]; then
  echo "compare: $glint is missing: build it first (cargo build --release)" >&2
  exit 2
fi

mkdir -p "$out"
rm -f "$out"/*.out "$out"/*.out.attempts "$out"/*.log "$out"/table.txt

gated() { # gated NAME CMD...: runs CMD through bench/idle_gate.py, its JSON into $out/NAME.out
  local name=$1; shift
  if ! python3 bench/idle_gate.py --out "$out/$name.out" "${gate_mode[@]}" -- "$@" 2>>"$out/$name.log"; then
    echo "compare: no accepted run of $name:" >&2
    python3 -c 'import json,sys
for line in open(sys.argv[1]):
    a = json.loads(line)["idle_gate"]
    print("  attempt %(attempt)s rejected: other load %(other_cpus).2f CPUs, rc %(rc)s" % a)' \
      "$out/$name.out.attempts" >&2 || true
    echo "compare: the machine is busy or the run failed; try again later, or raise GATE_TRIES (details: $out/$name.log)" >&2
    return 1
  fi
}

echo "compare: glint bench..." >&2
gated glint "$glint" bench --json --export-rays "$rays" "${bench_args[@]}"
threads=$(python3 -c 'import json,sys; print(" ".join(str(r["threads"]) for r in json.loads(open(sys.argv[1]).read().splitlines()[-1])["runs"]))' "$out/glint.out")
for n in $threads; do
  echo "compare: Embree, $n thread(s)..." >&2
  gated "embree-$n" "$python" bench/embree/embree_bench.py --worker --threads "$n" --rays "$rays" "${embree_args[@]}"
done
python3 bench/embree/compare_table.py "$out" | tee "$out/table.txt"
