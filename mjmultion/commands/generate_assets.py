"""Generate the furniture assets (MJCF + OBJ meshes + index.json) and the floor/wall textures.

    mjmultion generate-assets [--seed 0] [--out assets/furniture] [--textures assets/textures]

Deterministic: the same seed gives byte-identical files. Furniture and textures draw from two
generators made from the same seed, so a change to one leaves the other's bytes alone.
"""

from __future__ import annotations

import argparse
import pathlib

import numpy as np

from mjmultion.assets import ASSET_DIR, generate_assets, triangle_counts
from mjmultion.cli import HelpFormatter
from mjmultion.textures import TEXTURE_DIR, TEXTURES, generate_textures


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="mjmultion generate-assets", description=__doc__,
                                     formatter_class=HelpFormatter)
    parser.add_argument("--seed", type=int, default=0, help="style jitter seed")
    parser.add_argument("--out", type=pathlib.Path, default=ASSET_DIR,
                        help="furniture output folder")
    parser.add_argument("--textures", type=pathlib.Path, default=TEXTURE_DIR,
                        help="texture output folder")
    args = parser.parse_args(argv)
    from mjmultion.paths import check_writable

    check_writable(args.out, "generate-assets")
    check_writable(args.textures, "generate-assets")
    assets = generate_assets(args.out, np.random.default_rng(args.seed), seed=args.seed)
    for a in assets:
        size = " x ".join(f"{v:.3f}" for v in a.size)
        label = "" if a.labelled else "clutter"
        print(f"{a.name:18s} {size:23s} {a.placement:8s} {label:8s} triangles {triangle_counts(a)} "
              f"materials {list(a.materials)}")
    print(f"wrote {len(assets)} assets to {pathlib.Path(args.out).resolve()}")
    paths = generate_textures(args.textures, np.random.default_rng(args.seed), seed=args.seed)
    for p in paths:
        family, size, repeat, _ = TEXTURES[p.stem]
        print(f"{p.stem:12s} {family:8s} {size} px, repeat {repeat} m")
    print(f"wrote {len(paths)} textures to {pathlib.Path(args.textures).resolve()}")
    return 0
