"""Benchmarks of mjmultion's hot paths; the same as `mjmultion bench` (see `mjmultion bench --help`)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.bench import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
