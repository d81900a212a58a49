"""Agents on fresh procedural apartments, every stuck episode listed.

The same as `mjmultion fuzz` (see `mjmultion fuzz --help`).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.fuzz import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
