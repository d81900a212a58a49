#!/usr/bin/env bash
# The test suite: sets everything up on a fresh clone (with the distributed extra, Ray), then runs ruff and pytest.
# Extra arguments go to pytest (e.g. bash tools/test.sh -k render).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source tools/setup.sh
ensure_browser
ensure_distributed
.venv/bin/python -m ruff check mjmultion tools tests examples
.venv/bin/python -m pytest -q "$@"
