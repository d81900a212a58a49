"""Generate procedural apartments: NAME.xml + NAME.json + NAME.png per scene.

    python tools/generate_scenes.py --seed S --count N --out DIR [--names a,b,...]
    python tools/generate_scenes.py --split train|test     # regenerate the shipped scenes

Scene i of a run uses seed S + i. The shipped scenes' seeds and names are recorded
in scenes/manifest.json, so --split regenerates exactly the committed files.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mjmultion.scene.generate import generate_scene, write_scene  # noqa: E402
from mjmultion.scene.scene import SCENES_DIR  # noqa: E402

MANIFEST = SCENES_DIR / "manifest.json"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, help="seed of the first scene")
    ap.add_argument("--count", type=int, default=1, help="number of scenes")
    ap.add_argument("--out", type=Path, help="output folder")
    ap.add_argument("--names", help="comma-separated scene names (default apt_<seed>)")
    ap.add_argument("--rooms", type=int, help="rooms per apartment, 3..8 (default: drawn)")
    ap.add_argument("--split", choices=["train", "test"], help="regenerate a shipped split from the manifest")
    args = ap.parse_args(argv)

    if args.split:
        entry = json.loads(MANIFEST.read_text())[args.split]
        seed, names, out = entry["seed"], entry["names"], SCENES_DIR / args.split
    else:
        if args.seed is None or args.out is None:
            ap.error("--seed and --out are required (or --split)")
        if args.count < 1:
            ap.error(f"--count must be at least 1, not {args.count}")
        seed, out = args.seed, args.out
        names = args.names.split(",") if args.names else [f"apt_{seed + i:05d}" for i in range(args.count)]
        if len(names) != args.count:
            ap.error(f"--names gives {len(names)} names for --count {args.count}")
    for i, name in enumerate(names):
        t = time.perf_counter()
        scene = generate_scene(seed + i, name=name, n_rooms=args.rooms)
        path = write_scene(scene, out)
        rooms = len(scene.meta["rooms"])
        print(f"{path}  seed {seed + i}  {rooms} rooms  {len(scene.meta['objects'])} objects  "
              f"{time.perf_counter() - t:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
