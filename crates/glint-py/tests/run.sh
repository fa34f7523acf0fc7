#!/usr/bin/env bash
# Builds the Python module and runs its tests with pytest; .ci/run calls it after `cargo
# test`, whose build of the `glint` command the tests compare against.
#
# The module is built by cargo with the same targets as `cargo test` (`--workspace --lib
# --tests`), so features resolve as they did there and only pyo3 and glint-py compile; a
# maturin (or `-p glint-py`) build resolves features for glint-py alone and compiles the
# other crates again. The library is put beside the Python sources under the name an abi3
# extension has, as maturin would. `pip install ./crates/glint-py` is the way to install it.
set -euo pipefail
root="$(cd "$(dirname "$0")/../../.." && pwd)"
cd "$root"
venv="$root/.venv"
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r crates/glint-py/tests/requirements.txt
cargo build --quiet --workspace --lib --tests
library="target/debug/lib_glint.so"
[ -f "$library" ] || library="target/debug/lib_glint.dylib"
cp "$library" crates/glint-py/python/glint/_glint.abi3.so
export PYTHONPATH="$root/crates/glint-py/python${PYTHONPATH:+:$PYTHONPATH}"
export GLINT_BIN="${GLINT_BIN:-$root/target/debug/glint}"
exec "$venv/bin/python" -m pytest crates/glint-py/tests -q -p no:cacheprovider "$@"
