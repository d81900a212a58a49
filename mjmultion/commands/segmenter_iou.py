"""Measure a segmenter on rendered frames: per-class IoU, precision and recall, and a confusion matrix.

    mjmultion segmenter-frames --purpose evaluation --procedural 0 --out runs/segmenter/eval_test
    mjmultion segmenter-frames --purpose evaluation --no-shipped --out runs/segmenter/eval_fresh
    mjmultion segmenter-iou --frames runs/segmenter/eval_test --frames runs/segmenter/eval_fresh \
        --out docs/segmenter [--segmenter PATH]

Pixels below the segmenter's confidence threshold count as "nothing", as in the mapper. OUT gets
iou.json (every figure and the confusion matrix), iou.md (a table per frames directory, and one
over all of them) and confusion.png (over all of them). --meshes adds, per goal class, the IoU on
views of its held-out mesh (chair_2, couch_1, potted_plant_2, bed_1, toilet_1, tv_1) beside the IoU
on views of its other meshes: for a segmenter trained with `segmenter-frames --hold-out-meshes`.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def table(result: dict, title: str) -> list[str]:
    from mjmultion import catalog

    lines = [f"### {title}", "",
             f"Mean IoU over the six goal classes: **{_f(result['goal_miou'])}**; over the "
             f"{result['object_classes_seen']} object classes seen: {_f(result['object_miou'])} "
             f"({result['pixels']:,} pixels, threshold {result['threshold']}).", "",
             "| Class | IoU | Precision | Recall | Pixels |", "| --- | --- | --- | --- | --- |"]
    order = list(catalog.GOAL_CLASSES) + [c.name for c in catalog.CLASSES if c.name not in catalog.GOAL_CLASSES]
    for name in order + ["nothing"]:
        c = result["classes"][name]
        if c["pixels"] == 0 and c["precision"] is None:
            continue
        bold = "**" if name in catalog.GOAL_CLASSES else ""
        lines.append(f"| {bold}{name}{bold} | {_f(c['iou'])} | {_f(c['precision'])} | {_f(c['recall'])} | "
                     f"{c['pixels']:,} |")
    return lines + [""]


def mesh_table(result: dict, frames) -> list[str]:
    lines = [f"### Held-out meshes: {frames} (random views)", "",
             "| Class | Held-out mesh | IoU on its views | Views | IoU on the other meshes' views | Views |",
             "| --- | --- | --- | --- | --- | --- |"]
    for cls, r in result.items():
        if cls != "mean":
            lines.append(f"| {cls} | {r['mesh']} | {_f(r['iou_held_out'])} | {r['frames_held_out']} | "
                         f"{_f(r['iou_seen'])} | {r['frames_seen']} |")
    m = result["mean"]
    return lines + [f"| **mean** | | **{_f(m['held_out'])}** | | **{_f(m['seen'])}** | |", ""]


def _f(v) -> str:
    return "—" if v is None else f"{v:.3f}"


def confusion_png(matrix, path: Path, title: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from mjmultion import catalog

    m = np.asarray(matrix, dtype=np.float64)
    rows = m / np.maximum(m.sum(1, keepdims=True), 1)
    names = ["nothing"] + [c.name for c in catalog.CLASSES]
    fig, ax = plt.subplots(figsize=(7.5, 6.5))
    im = ax.imshow(rows, cmap="viridis", vmin=0, vmax=1)
    ax.set_xticks(range(len(names)), names, rotation=70, fontsize=7)
    ax.set_yticks(range(len(names)), names, fontsize=7)
    ax.set_xlabel("predicted")
    ax.set_ylabel("true (each row sums to 1)")
    ax.set_title(title, fontsize=9)
    fig.colorbar(im, ax=ax, fraction=0.046)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter

    ap = argparse.ArgumentParser(prog="mjmultion segmenter-iou", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("--frames", required=True, type=Path, action="append",
                    help="a frames directory (repeat for several)")
    ap.add_argument("--segmenter", type=Path, default=None, help="the segmenter file (default: the shipped one)")
    ap.add_argument("--out", required=True, type=Path, help="where iou.json, iou.md and confusion.png go")
    ap.add_argument("--meshes", action="store_true", help="the IoU on views of the held-out meshes and of the others")
    args = ap.parse_args(argv)

    import numpy as np

    from mjmultion.mapping.seg_data import HELD_OUT_MESHES
    from mjmultion.mapping.seg_train import evaluate_segmenter, mesh_scores, scores
    from mjmultion.mapping.segmenter import SegmenterError, load_segmenter

    try:
        seg = load_segmenter(args.segmenter)
        results = [evaluate_segmenter(seg, f) for f in args.frames]
        meshes = [mesh_scores(seg, f, HELD_OUT_MESHES) for f in args.frames] if args.meshes else []
    except (SegmenterError, ValueError) as err:
        print(f"mjmultion segmenter-iou: error: {err}", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    total = np.sum([np.asarray(r["confusion"]) for r in results], axis=0)
    overall = {**scores(total), "threshold": seg.threshold}
    doc = {"segmenter": str(seg.path), "segmenter_sha": seg.sha, "threshold": seg.threshold,
           "sets": results, "overall": {**overall, "confusion": total.tolist()}, "meshes": meshes}
    (args.out / "iou.json").write_text(json.dumps(doc, indent=1) + "\n")
    command = "mjmultion segmenter-iou " + " ".join(sys.argv[2:] if argv is None else argv)
    lines = [f"# Segmenter {seg.path.name} ({seg.sha})", "", f"Made by `{command}`.", ""]
    for r in results:
        lines += table(r, f"{r['frames']} ({r['purpose']} frames, {len(r['homes'])} homes)")
    if len(results) > 1:
        lines += table(overall, "All frames")
    for f, m in zip(args.frames, meshes):
        lines += mesh_table(m, f)
    (args.out / "iou.md").write_text("\n".join(lines))
    confusion_png(total, args.out / "confusion.png", f"{seg.path.name}: confusion on {len(args.frames)} frame set(s)")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
