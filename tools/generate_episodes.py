"""Generate the shipped episode files of the splits.

The same as `mjmultion generate-episodes` (see `mjmultion generate-episodes --help`).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.generate_episodes import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
