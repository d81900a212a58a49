"""Train the map prior (PONI-style potentials of where each goal class lies) on its pairs.

The same as `mjmultion train-prior` (see `mjmultion train-prior --help`).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.train_prior import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
