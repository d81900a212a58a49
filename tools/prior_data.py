"""Make the map prior's pairs (the navigator's map mid-episode, where each goal class lies).

The same as `mjmultion prior-data` (see `mjmultion prior-data --help`).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.prior_data import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
