"""Train the segmenter on rendered frames.

The same as `mjmultion train-segmenter` (see `mjmultion train-segmenter --help`).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.train_segmenter import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
