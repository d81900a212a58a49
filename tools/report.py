"""Write (or rewrite) an evaluation's report.html, optionally with videos.

The same as `mjmultion report` (see `mjmultion report --help`).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.report import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
