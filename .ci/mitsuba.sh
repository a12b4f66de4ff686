#!/usr/bin/env bash
# The path tracer against Mitsuba 3: installs Mitsuba (scalar_rgb) and numpy from PyPI into a
# virtual environment (PEP 668 forbids pip into a Debian-managed interpreter; a venv works with
# any python3 >= 3.8), then runs examples/pathtracer/mitsuba_check.py. Arguments go to the
# driver (e.g. --only cornell-box). About 40 s for the install on a new machine, 20 s warm.
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${VZOREK_MITSUBA_VENV:-target/mitsuba-venv}"
if ! "$venv/bin/python" -c 'import mitsuba, numpy' 2>/dev/null; then
  python3 -m venv "$venv"
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check 'mitsuba==3.9.1' numpy
fi
cargo build --release -p pathtracer
exec "$venv/bin/python" examples/pathtracer/mitsuba_check.py --no-build "$@"
