"""Generate the episode datasets: scenes/episodes/{split}_{k}on.json.gz.

    mjmultion generate-episodes [--split test|train|all] [--seed 0] [--out scenes/episodes]

Test: 200 episodes per test scene for k = 2 and k = 3, and for k = 4 on the scenes
that hold four goal classes (the paper's protocol). Train: 20 episodes per train
scene for each of k = 2 and k = 3 (1000 in all, as the paper's ~1000). Each
(split, k, scene) draws from its own generator seeded by (seed, k, scene index), so
files are reproducible byte for byte.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from mjmultion.scene.scene import list_scenes, load_scene
from mjmultion.task.episodes import (
    EPISODES_DIR,
    episodes_path,
    generate_scene_episodes,
    present_goal_classes,
    save_episodes,
)
from mjmultion.task.geodesics import scene_geodesics

PLAN = {"test": {2: 200, 3: 200, 4: 200}, "train": {2: 20, 3: 20}}


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter, choices_epilog

    ap = argparse.ArgumentParser(prog="mjmultion generate-episodes", description=__doc__, formatter_class=HelpFormatter,
                                 epilog="shipped now:\n" + choices_epilog(agents=False, scenes=False))
    ap.add_argument("--split", choices=["test", "train", "all"], default="all", help="which split's files")
    ap.add_argument("--seed", type=int, default=0, help="episode generator seed")
    ap.add_argument("--out", type=Path, default=EPISODES_DIR, help="output folder")
    args = ap.parse_args(argv)
    from mjmultion.paths import check_writable

    check_writable(args.out, "generate-episodes")
    for split in ("test", "train") if args.split == "all" else (args.split,):
        for k, per_scene in PLAN[split].items():
            t = time.perf_counter()
            episodes = []
            for index, name in enumerate(list_scenes(split)):
                scene = load_scene(name, split)
                geo = scene_geodesics(scene)
                if k > len(present_goal_classes(geo)):
                    continue  # 4-ON only where four goal classes exist
                rng = np.random.default_rng([args.seed, k, index])
                episodes += generate_scene_episodes(scene, geo, k, per_scene, rng, first_id=len(episodes))
            path = episodes_path(split, k, args.out)
            save_episodes(path, split, k, episodes)
            scenes = len({e.scene for e in episodes})
            print(f"{path}: {len(episodes)} episodes over {scenes} scenes, {time.perf_counter() - t:.1f} s")
    return 0
