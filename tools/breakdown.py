"""Where one agent's G-SPL edge over another comes from.

The same as `mjmultion breakdown` (see `mjmultion breakdown --help`).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.breakdown import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
