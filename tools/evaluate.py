"""Evaluate agents (built-in or one's own) over a split's episodes: tables, report.

The same as `mjmultion evaluate` (see `mjmultion evaluate --help`).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.evaluate import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
