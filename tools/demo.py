"""The demo: generate one apartment, render RGB / depth / labels from a view in each room.

    python tools/demo.py --out out/demo [--seed 0] [--size 320x240]

Writes under --out: the apartment (scene/NAME.xml, .json, .png), frames.png (one
row per view: RGB | depth | labels) and topdown.png (the map with each view's
camera marked and numbered).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import cv2  # noqa: E402
import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from mjmultion import catalog  # noqa: E402
from mjmultion.evaluation.plots import colour_depth  # noqa: E402
from mjmultion.evaluation.rollout import parse_size  # noqa: E402
from mjmultion.scene import navgrid  # noqa: E402
from mjmultion.scene.generate import generate_scene, write_scene  # noqa: E402
from mjmultion.sim.render import CameraPose, Renderer  # noqa: E402


def room_views(scene) -> list[CameraPose]:
    """One camera per room: at the navigable cell nearest the room centre, facing its biggest goal object."""
    nav, meta = scene.nav, scene.meta
    goal = set(catalog.GOAL_CLASSES)
    poses = []
    for i, room in enumerate(meta["rooms"]):
        cells = np.argwhere(navgrid.rooms_mask(nav.grid, [room]) & nav.navigable)
        if len(cells) == 0:
            continue
        poly = np.array(room["polygon"])
        centre = poly.mean(axis=0)
        xs, ys = nav.grid.to_world(cells[:, 0], cells[:, 1])
        k = int(np.argmin((xs - centre[0]) ** 2 + (ys - centre[1]) ** 2))
        x, y = float(xs[k]), float(ys[k])
        targets = [o for o in meta["objects"] if o["room"] == i and o["class"] in goal]
        if targets:
            big = max(targets, key=lambda o: o["size"][0] * o["size"][1])
            yaw = float(np.arctan2(big["position"][1] - y, big["position"][0] - x))
        else:
            yaw = float(np.arctan2(centre[1] - y, centre[0] - x)) if np.hypot(*(centre - (x, y))) > 0.1 else 0.0
        poses.append(CameraPose(x, y, 0.88, yaw, -0.15))
    return poses


def mark_views(picture: np.ndarray, meta: dict, poses: list[CameraPose]) -> np.ndarray:
    a = np.array(meta["topdown"]["world_to_pixel"])
    img = picture.copy()
    for n, p in enumerate(poses, 1):
        c, r = a @ np.array([p.x, p.y, 1.0])
        tip = a @ np.array([p.x + 0.5 * np.cos(p.yaw), p.y + 0.5 * np.sin(p.yaw), 1.0])
        cv2.arrowedLine(img, (int(c), int(r)), (int(tip[0]), int(tip[1])), (0, 0, 0), 2, tipLength=0.4)
        cv2.circle(img, (int(c), int(r)), 6, (255, 255, 255), -1)
        cv2.putText(img, str(n), (int(c) - 4, int(r) + 4), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (0, 0, 0), 1)
    return img


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=Path("out/demo"))
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--size", default="320x240", help="frame size WxH (default 320x240)")
    args = ap.parse_args(argv)
    try:
        width, height = parse_size(args.size)
    except ValueError as err:
        ap.error(str(err))

    t = time.perf_counter()
    scene = generate_scene(args.seed)
    xml = write_scene(scene, args.out / "scene")
    print(f"apartment {scene.name} (seed {args.seed}): {len(scene.meta['rooms'])} rooms, "
          f"{len(scene.meta['objects'])} objects, generated in {time.perf_counter() - t:.2f} s -> {xml}")

    model = mujoco.MjModel.from_xml_path(str(xml))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    poses = room_views(scene)
    rows = []
    palette = catalog.palette()
    with Renderer(model, width, height) as renderer:
        far = renderer.depth_range[1]
        for pose in poses:
            frame = renderer.render(data, pose)
            labels = palette[frame.labels]
            rows.append(np.hstack([frame.rgb, colour_depth(frame.depth, far), labels]))
            seen = sorted({catalog.class_name(int(c)) for c in np.unique(frame.labels) if c})
            print(f"  view {len(rows)} at ({pose.x:.2f}, {pose.y:.2f}) yaw {np.degrees(pose.yaw):.0f} deg "
                  f"sees: {', '.join(seen) or 'no objects'}")
    args.out.mkdir(parents=True, exist_ok=True)
    strip = np.vstack(rows)
    cv2.imwrite(str(args.out / "frames.png"), cv2.cvtColor(strip, cv2.COLOR_RGB2BGR))
    top = mark_views(scene.picture(), scene.meta, poses)
    cv2.imwrite(str(args.out / "topdown.png"), cv2.cvtColor(top, cv2.COLOR_RGB2BGR))
    print(f"wrote {args.out / 'frames.png'} (rows: views; columns: RGB | depth | labels) "
          f"and {args.out / 'topdown.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
