#!/usr/bin/env bash
# The main job: sets everything up on a fresh clone, then runs the demo (see README.md).
# Extra arguments go to tools/demo.py (e.g. --seed 7).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source tools/setup.sh
.venv/bin/python tools/demo.py --out out/demo "$@"
