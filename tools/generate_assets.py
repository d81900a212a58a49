"""Generate the furniture assets (MJCF + OBJ meshes + index.json).

    python tools/generate_assets.py [--seed 0] [--out assets/furniture]

Deterministic: the same seed gives byte-identical files.
"""

from __future__ import annotations

import argparse
import pathlib

import numpy as np

from mjmultion.assets import ASSET_DIR, generate_assets, triangle_counts


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0, help="style jitter seed (default 0)")
    parser.add_argument("--out", type=pathlib.Path, default=ASSET_DIR,
                        help=f"output folder (default {ASSET_DIR})")
    args = parser.parse_args(argv)
    assets = generate_assets(args.out, np.random.default_rng(args.seed), seed=args.seed)
    for a in assets:
        size = " x ".join(f"{v:.3f}" for v in a.size)
        print(f"{a.name:16s} {size:23s} {a.placement:8s} triangles {triangle_counts(a)}")
    print(f"wrote {len(assets)} assets to {pathlib.Path(args.out).resolve()}")


if __name__ == "__main__":
    main()
