"""Render frames to train or measure the segmenter.

The same as `mjmultion segmenter-frames` (see `mjmultion segmenter-frames --help`).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.segmenter_frames import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
