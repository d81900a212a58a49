"""Generate procedural apartments: NAME.xml + NAME.json + NAME.png per scene.

    mjmultion generate-scenes --seed S --count N --out DIR [--names a,b,...] [--rooms R]
    mjmultion generate-scenes --split train|test     # regenerate the shipped scenes
    mjmultion generate-scenes --make-manifest        # choose the shipped seeds (see below)

Scene i of a run uses seed S + i. The shipped scenes' seeds and names are recorded in
scenes/manifest.json, so --split regenerates exactly the committed files. --make-manifest picks
them by floor area, to span the sizes of real homes: scanning seeds upwards from each split's base
seed, a seed is kept while its home's area band (AREA_BANDS) still has room in that split's quota,
so the test split gets two homes of at least 130 m^2 and a median above 90 m^2, and the train split
five homes in each band from 40 to 170 m^2. Nothing but the area decides: no episode or agent
result is looked at.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

from mjmultion.scene.floorplan import MAX_ROOMS, MIN_ROOMS
from mjmultion.scene.generate import SceneGenerationError, generate_scene, write_scene
from mjmultion.scene.scene import SCENES_DIR

MANIFEST = SCENES_DIR / "manifest.json"
AREA_BANDS = ((40, 60), (60, 85), (85, 110), (110, 130), (130, 175))  # m^2, lower bound included
QUOTA = {"train": (5, 5, 5, 5, 5), "test": (1, 0, 1, 1, 2)}
BASE_SEED = {"train": 1000, "test": 5000}
NAMES = {"train": ["Ashford", "Bramley", "Carrow", "Dalby", "Eastwick", "Fenwick", "Garston", "Hadley", "Ilford",
                   "Jarrow", "Kelso", "Langley", "Marlow", "Norbury", "Oakham", "Penrith", "Quorn", "Radley",
                   "Selby", "Thirsk", "Upton", "Ventnor", "Whitby", "Yarm", "Zennor"],
         "test": ["Alderbrook", "Birchwood", "Cedarvale", "Dunmore", "Elmstead"]}


def make_manifest() -> dict:
    manifest = {"command": "python tools/generate_scenes.py --split train  (and --split test)",  # as shipped
                "note": ("Seeds chosen by tools/generate_scenes.py --make-manifest: scanning upwards from the "
                         "base seed, a home is kept while its floor-area band has room in the split's quota "
                         f"(bands {list(AREA_BANDS)} m^2). Names in seed order.")}
    for split in ("train", "test"):
        left, seeds, seed = list(QUOTA[split]), [], BASE_SEED[split]
        while sum(left):
            area = generate_scene(seed).meta["area"]
            band = next(i for i, (lo, hi) in enumerate(AREA_BANDS) if lo <= area < hi)
            if left[band]:
                left[band] -= 1
                seeds.append(seed)
                print(f"{split}: seed {seed}  {area:.1f} m^2", flush=True)
            seed += 1
        manifest[split] = {"seeds": seeds, "names": NAMES[split]}
    return manifest


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter, choices_epilog

    ap = argparse.ArgumentParser(prog="mjmultion generate-scenes", description=__doc__, formatter_class=HelpFormatter,
                                 epilog="shipped now:\n" + choices_epilog(agents=False, other_refs=False))
    ap.add_argument("--seed", type=int, help="seed of the first scene (a non-negative integer)")
    ap.add_argument("--count", type=int, default=1, help="number of scenes (default 1)")
    ap.add_argument("--out", type=Path, help="output folder")
    ap.add_argument("--names", help="comma-separated scene names (default apt_<seed>)")
    ap.add_argument("--rooms", type=int, help=f"rooms per apartment, {MIN_ROOMS}..{MAX_ROOMS} (default: drawn)")
    ap.add_argument("--split", choices=["train", "test"], help="regenerate a shipped split from the manifest")
    ap.add_argument("--make-manifest", action="store_true", help="choose the shipped seeds by area, write the manifest")
    args = ap.parse_args(argv)

    from mjmultion.paths import check_writable

    if args.make_manifest or args.split:
        check_writable(MANIFEST if args.make_manifest else SCENES_DIR, "generate-scenes")
    if args.make_manifest:
        MANIFEST.write_text(json.dumps(make_manifest(), indent=1) + "\n")
        print(f"wrote {MANIFEST}")
        return 0
    if args.split:
        entry = json.loads(MANIFEST.read_text())[args.split]
        seeds, names, out = entry["seeds"], entry["names"], SCENES_DIR / args.split
    else:
        if args.seed is None or args.out is None:
            ap.error("--seed and --out are required (or --split)")
        if args.seed < 0:
            ap.error(f"--seed must be a non-negative integer, not {args.seed}")
        if args.count < 1:
            ap.error(f"--count must be at least 1, not {args.count}")
        if args.out.exists() and not args.out.is_dir():
            ap.error(f"--out {args.out} is a file, not a folder")
        seeds, out = [args.seed + i for i in range(args.count)], args.out
        names = args.names.split(",") if args.names else [f"apt_{s:05d}" for s in seeds]
        if len(names) != args.count:
            ap.error(f"--names gives {len(names)} names for --count {args.count}")
        bad = [n for n in names if not n or n != Path(n).name or n.startswith(".")]
        if bad:
            ap.error(f"scene names must be plain file names (no folders, not hidden): {bad[0]!r}")
    if args.rooms is not None and not MIN_ROOMS <= args.rooms <= MAX_ROOMS:
        ap.error(f"--rooms must be between {MIN_ROOMS} and {MAX_ROOMS}, not {args.rooms}")
    try:  # a folder below a file, or where nothing may be written: said now, not after generating
        out.mkdir(parents=True, exist_ok=True)
        if not os.access(out, os.W_OK):
            raise PermissionError(f"no permission to write into {out}")
    except OSError as err:
        ap.error(f"--out {out} cannot be used as the output folder: {err.strerror or err}")
    for seed, name in zip(seeds, names):
        t = time.perf_counter()
        try:
            scene = generate_scene(seed, name=name, n_rooms=args.rooms)
        except SceneGenerationError as err:
            print(f"error: {err}", file=sys.stderr)
            return 1
        try:
            path = write_scene(scene, out)
        except OSError as err:
            print(f"error: cannot write {name} into {out}: {err}", file=sys.stderr)
            return 1
        m = scene.meta
        print(f"{path}  seed {seed}  {len(m['rooms'])} rooms  {m['area']:.0f} m^2 {m['outline']}  "
              f"{len(m['objects'])} objects + {len(m['clutter'])} other pieces  {time.perf_counter() - t:.2f} s")
    return 0
