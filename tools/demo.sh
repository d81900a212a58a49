#!/usr/bin/env bash
# The main job: sets everything up on a fresh clone, then runs the best available agent on one
# test episode offscreen and writes its video, top-down trajectory and metrics (see README.md).
# Extra arguments go to tools/rollout.py (e.g. --scene Birchwood --k 2 --episode 3 --out DIR).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source tools/setup.sh
# frontier is the best agent that does not read the ground truth, until a trained SAM policy ships
.venv/bin/python tools/rollout.py --agent frontier --scene Birchwood --k 3 --episode 0 --out out/demo "$@"
