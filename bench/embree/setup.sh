#!/usr/bin/env bash
# Creates the Python environment for the Embree comparison: a venv at bench/.cache/embree-venv
# (an ignored folder) with embreex (Python binding of Embree 4.4) and numpy from PyPI.
# Idempotent: does nothing when both already import.
# Usage (from the repository root or anywhere): bash bench/embree/setup.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
venv="$here/../.cache/embree-venv"
python=${PYTHON:-python3}
if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c 'import embreex.rtcore_scene, numpy' 2>/dev/null; then
  exit 0
fi
mkdir -p "$(dirname "$venv")"
if [ ! -x "$venv/bin/python" ]; then
  "$python" -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check 'embreex==4.4.*' numpy
"$venv/bin/python" -c 'import embreex.rtcore_scene, numpy' 
echo "setup: embreex and numpy are installed in $venv" >&2
