"""Ship a trained segmenter: copy a run's segmenter.pt to assets/policies with what documents it.

    mjmultion train-segmenter ... --out runs/segmenter/train
    mjmultion segmenter-iou --frames runs/segmenter/eval_test --frames runs/segmenter/eval_fresh \\
        --segmenter runs/segmenter/train/segmenter.pt --out docs/segmenter
    mjmultion ship-segmenter runs/segmenter/train --iou docs/segmenter [--name segmenter_heldout]

Writes assets/policies/<name>.pt (checked by loading it back; at most 20 MB) and <name>.json: the
run's record (its frames, recipe, updates, hours, threshold and validation scores), the file's sha256
and, with --iou, the IoU tables and confusion matrix of `mjmultion segmenter-iou` (copied beside it
as <name>_iou.md and <name>_confusion.png, which the report page shows). The name is "segmenter"
(what --semantics predicted loads by default) unless --name gives another beginning "segmenter_".
The .json of a file it replaces is kept as assets/policies/previous/<name>_<sha256>.json.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path

MAX_BYTES = 20 * 2 ** 20


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter

    ap = argparse.ArgumentParser(prog="mjmultion ship-segmenter", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("run", type=Path, help="the train-segmenter run directory")
    ap.add_argument("--iou", type=Path, default=None, help="a segmenter-iou output directory of this segmenter")
    ap.add_argument("--name", default="segmenter", help='the shipped name ("segmenter" or "segmenter_...")')
    args = ap.parse_args(argv)

    from mjmultion import paths
    from mjmultion.mapping.segmenter import SegmenterError, load_segmenter

    def fail(message: str) -> int:
        print(f"mjmultion ship-segmenter: error: {message}", file=sys.stderr)
        return 2

    if not (args.name == "segmenter" or args.name.startswith("segmenter_")) or not args.name.isidentifier():
        return fail(f"--name {args.name!r} must be 'segmenter' or begin with 'segmenter_' (letters, digits, _)")
    source, record = args.run / "segmenter.pt", args.run / "segmenter.json"
    try:
        seg = load_segmenter(source)
    except SegmenterError as err:
        return fail(f"{err} (is {args.run} a finished train-segmenter run?)")
    if source.stat().st_size > MAX_BYTES:
        return fail(f"{source} is {source.stat().st_size / 2 ** 20:.1f} MB, over the 20 MB a shipped file may be")
    doc = json.loads(record.read_text()) if record.is_file() else dict(seg.meta)
    iou = None
    if args.iou is not None:
        iou_json = args.iou / "iou.json"
        if not iou_json.is_file():
            return fail(f"{args.iou} holds no iou.json: make it with mjmultion segmenter-iou --out {args.iou}")
        iou = json.loads(iou_json.read_text())
        if iou.get("segmenter_sha") != seg.sha:
            return fail(f"{iou_json} measured the segmenter {iou.get('segmenter_sha')}, not {source} ({seg.sha})")
    policies = paths.POLICIES_DIR
    dest, dest_doc = policies / f"{args.name}.pt", policies / f"{args.name}.json"
    if dest.is_file() and dest_doc.is_file():
        previous = policies / "previous"
        previous.mkdir(parents=True, exist_ok=True)
        old = paths.file_sha(dest)
        (previous / f"{args.name}_{old}.json").write_text(
            json.dumps({**json.loads(dest_doc.read_text()), "sha256": old}, indent=1) + "\n")
    shutil.copyfile(source, dest)
    doc = {"run": str(args.run), "sha256": paths.file_sha(dest), "threshold": seg.threshold, **doc}
    if iou is not None:
        shutil.copyfile(args.iou / "iou.md", policies / f"{args.name}_iou.md")
        shutil.copyfile(args.iou / "confusion.png", policies / f"{args.name}_confusion.png")
        doc["evaluation"] = {"iou_md": f"{args.name}_iou.md", "confusion_png": f"{args.name}_confusion.png",
                             "sets": [{k: s[k] for k in ("frames", "purpose", "goal_miou", "object_miou")}
                                      for s in iou["sets"]], "meshes": iou.get("meshes", [])}
    dest_doc.write_text(json.dumps(doc, indent=1) + "\n")
    load_segmenter(dest)
    print(f"shipped {dest} ({dest.stat().st_size / 2 ** 20:.2f} MB, sha256 {doc['sha256']}) and {dest_doc}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
