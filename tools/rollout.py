"""Run one episode offscreen: video, trajectory figure and metrics.

The same as `mjmultion rollout` (see `mjmultion rollout --help`).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.rollout import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
