"""Generate procedural apartments (or regenerate the shipped ones).

The same as `mjmultion generate-scenes` (see `mjmultion generate-scenes --help`).
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.generate_scenes import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
