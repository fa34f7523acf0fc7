#!/usr/bin/env bash
# Builds the Python module into the virtual environment .venv/ (made here if missing, with
# the pinned packages of requirements.txt) and runs its tests with pytest. .ci/run calls it
# after `cargo test`, whose build of the `glint` command the tests compare against.
set -euo pipefail
root="$(cd "$(dirname "$0")/../../.." && pwd)"
cd "$root"
venv="$root/.venv"
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r crates/glint-py/tests/requirements.txt
# The dev profile, as `cargo test` builds: the module shares its compiled dependencies.
(cd crates/glint-py && VIRTUAL_ENV="$venv" "$venv/bin/maturin" develop --quiet)
export GLINT_BIN="${GLINT_BIN:-$root/target/debug/glint}"
if [ ! -x "$GLINT_BIN" ]; then
    cargo build --quiet --bin glint
fi
exec "$venv/bin/python" -m pytest crates/glint-py/tests -q -p no:cacheprovider "$@"
