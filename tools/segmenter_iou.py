"""Measure a segmenter on rendered frames.

The same as `mjmultion segmenter-iou` (see `mjmultion segmenter-iou --help`).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from mjmultion.commands.segmenter_iou import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
