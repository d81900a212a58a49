"""Write (or rewrite) an evaluation directory's report.html: tables, plots and a gallery of episodes.

    mjmultion report DIR [--videos] [--no-gallery]

mjmultion evaluate writes the report at the end of every run; this remakes it without running
anything, e.g. with videos of the gallery's episodes (--videos: each is replayed once more with
its video, under DIR/gallery/). See mjmultion/evaluation/report.py for what the page shows.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter

    ap = argparse.ArgumentParser(prog="mjmultion report", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("dir", type=Path, help="an evaluation's output directory (mjmultion evaluate --out)")
    ap.add_argument("--videos", action="store_true", help="also make a video of each gallery episode")
    ap.add_argument("--no-gallery", action="store_true", help="tables and plots only (replays nothing)")
    args = ap.parse_args(argv)

    from mjmultion.evaluation.report import write_report
    from mjmultion.evaluation.store import CONFIG_NAME

    if not (args.dir / CONFIG_NAME).is_file():
        print(f"error: {args.dir} is not an evaluation's directory (no {CONFIG_NAME}); give mjmultion evaluate's --out",
              file=sys.stderr)
        return 2
    print(f"report: {write_report(args.dir, gallery=not args.no_gallery, videos=args.videos)}")
    return 0
