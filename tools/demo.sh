#!/usr/bin/env bash
# The main job: sets everything up on a fresh clone, then runs the shipped SAM policy on one
# test episode offscreen and writes its video, top-down trajectory and metrics (see README.md).
# Extra arguments go to tools/rollout.py (e.g. --scene Birchwood --k 2 --episode 3 --out DIR).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source tools/setup.sh
# the shipped SAM policy (assets/policies/sam.pt): the paper's agent
.venv/bin/python tools/rollout.py --agent sam --scene Birchwood --k 3 --episode 0 --out out/demo "$@"
