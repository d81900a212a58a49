"""Render frames (RGB, depth, ground-truth labels) for training or measuring the segmenter.

    mjmultion segmenter-frames --out runs/segmenter/frames                       (training frames)
    mjmultion segmenter-frames --purpose validation --out runs/segmenter/val     (choosing threshold, epoch)
    mjmultion segmenter-frames --purpose evaluation --out runs/segmenter/eval    (the IoU tables)

Per home: --views random views (a navigable cell, a uniform heading) and the frames of --episodes
frontier-explorer episodes (every --stride-th step of at most --max-steps). Training frames come only
from the train split's homes and procedural apartments of the training seed range (100000-999999,
drawn from --seed); validation frames from procedural:7100000-7100019; evaluation frames from the
five test homes and procedural:7200000-7200019, which nothing trains on. --hold-out-meshes makes
training frames whose homes never hold one mesh of each goal class (chair_2, couch_1, potted_plant_2,
bed_1, toilet_1, tv_1): its procedural homes are generated without them, train homes holding one are
left out (a segmenter trained on them shows whether it learned classes or meshes). One shard per home
(OUT/<home>.npz) is written when the home is done: a rerun with the same options resumes.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def _render(job):
    index, ref, config, out = job
    from mjmultion.mapping import seg_data

    frames = seg_data.render_home(ref, config, seg_data.home_rng(config, index), Path(out))
    seg_data.write_shard(Path(out), ref, frames)
    return ref, len(frames["rgb"])


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter

    ap = argparse.ArgumentParser(prog="mjmultion segmenter-frames", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("--out", required=True, type=Path, help="the frames directory (resumed if it exists)")
    ap.add_argument("--purpose", default="train", choices=("train", "validation", "evaluation"),
                    help="which homes: training, validation or evaluation ones")
    ap.add_argument("--procedural", type=int, default=None,
                    help="procedural apartments (default: 150 for train, 20 otherwise)")
    ap.add_argument("--no-shipped", action="store_true", help="leave out the shipped homes (train or test split)")
    ap.add_argument("--views", type=int, default=200, help="random views per home")
    ap.add_argument("--episodes", type=int, default=2, help="frontier-explorer episodes per home")
    ap.add_argument("--stride", type=int, default=4, help="an explorer frame every STRIDE steps")
    ap.add_argument("--max-steps", type=int, default=300, help="steps of an explorer episode")
    ap.add_argument("--seed", type=int, default=0, help="draws the training apartments, the views and the episodes")
    ap.add_argument("--hold-out-meshes", action="store_true",
                    help="training homes without one mesh of each goal class (for the mesh test)")
    ap.add_argument("--workers", type=int, default=2, help="processes rendering homes in parallel")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = ap.parse_args(argv)

    from tqdm import tqdm

    from mjmultion.mapping import seg_data

    try:
        procedural = args.procedural if args.procedural is not None else (150 if args.purpose == "train" else 20)
        config = seg_data.FrameConfig(purpose=args.purpose, procedural=procedural,
                                      shipped=not args.no_shipped and args.purpose != "validation",
                                      views=args.views, episodes=args.episodes, stride=args.stride,
                                      max_steps=args.max_steps, seed=args.seed,
                                      hold_out=seg_data.HELD_OUT_MESHES if args.hold_out_meshes else ())
        if args.workers < 1:
            raise ValueError(f"--workers must be at least 1, got {args.workers}")
        refs = seg_data.homes(config)
        seg_data.write_config(args.out, config, refs)
    except ValueError as err:
        print(f"mjmultion segmenter-frames: error: {err}", file=sys.stderr)
        return 2
    jobs = [(i, ref, config, str(args.out)) for i, ref in enumerate(refs)
            if not seg_data.shard_path(args.out, ref).is_file()]
    bar = tqdm(total=len(refs), initial=len(refs) - len(jobs), unit="home", disable=args.no_progress,
               dynamic_ncols=True)
    frames = 0
    if args.workers == 1 or len(jobs) <= 1:
        results = map(_render, jobs)
    else:
        import multiprocessing

        pool = multiprocessing.get_context("spawn").Pool(args.workers)
        results = pool.imap_unordered(_render, jobs)
    for ref, n in results:
        frames += n
        bar.update(1)
        bar.set_postfix_str(f"{ref}: {n} frames")
    bar.close()
    print(f"{args.out}: {len(refs)} homes, {frames} frames rendered now "
          f"({len(refs) - len(jobs)} homes were already there)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
