"""Ship a trained segmenter into assets/policies.

The same as `mjmultion ship-segmenter` (see `mjmultion ship-segmenter --help`).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.ship_segmenter import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
