"""The demo: generate one apartment, render RGB / depth / labels from an informative view in each room.

    mjmultion demo --out out/demo [--seed 0] [--size 320x240]

Writes under --out: the apartment (scene/NAME.xml, .json, .png), frames.png (one labelled row
per room: the room and what the view sees | RGB | depth | labels, with a depth colour bar and a
legend of the classes seen) and topdown.png (the apartment from above with each view's camera
marked by its row number, and a legend).

Each room's view is chosen by rendering candidates (navigable spots 0.4 m apart in the room, 8 headings)
at low resolution: a view must see far enough (median depth >= 1.2 m, at least 75% valid
depth) and scores by the room's objects it sees (goal classes twice; objects of other rooms a
quarter), each in full from 12% of the frame (as the square root of its share below that), less
when one object fills more than half of it.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import cv2
import mujoco
import numpy as np

from mjmultion import catalog
from mjmultion.cli import HelpFormatter
from mjmultion.evaluation import plots
from mjmultion.evaluation.rollout import parse_size
from mjmultion.evaluation.store import EvaluationError
from mjmultion.scene import navgrid
from mjmultion.scene.generate import generate_scene, write_scene
from mjmultion.sim.render import CameraPose, Renderer

PITCH = -0.15  # radians: slightly down, so that the floor and low objects show
CANDIDATE_SPACING = 8  # cells (0.4 m) between candidate camera spots
HEADINGS = 8
MIN_MEDIAN_DEPTH, MIN_VALID = 1.2, 0.75  # an informative view sees the room, not a wall or a bed's edge
MIN_CLASS_FRACTION = 0.005  # of the frame: a class counts as seen from this many pixels
FULL_CREDIT_FRACTION = 0.12  # of the frame: an object this big counts fully in a view's score (smaller: sqrt)
LABEL_W = 190  # the row labels' column in frames.png


def view_score(depth: np.ndarray, instances: np.ndarray, instance_weight: dict[int, float]) -> float | None:
    """How informative a view is (None: it sees too little depth to be worth showing): each object seen
    counts by its weight, in full from 12% of the frame, less when one object fills more than half of it."""
    valid = depth > 0
    if valid.mean() < MIN_VALID or np.median(depth[valid]) < MIN_MEDIAN_DEPTH:
        return None
    ids, counts = np.unique(instances[instances > 0], return_counts=True)
    fractions = counts / instances.size
    score = sum(instance_weight.get(int(i), 0.0) * min(1.0, float(np.sqrt(f / FULL_CREDIT_FRACTION)))
                for i, f in zip(ids, fractions) if f >= MIN_CLASS_FRACTION)
    biggest = float(fractions.max()) if len(fractions) else 0.0
    return score - 2.0 * max(0.0, biggest - 0.5) + 0.05 * float(np.median(depth[valid]))


def _instance_weights(scene, renderer: Renderer, room: int) -> dict[int, float]:
    """Objects of the room count (goal classes twice); objects seen through a door count a quarter."""
    rooms = {(o["class"], int(o["instance"])): o["room"] for o in scene.meta["objects"]}
    weights = {}
    for iid, key in renderer.instance_table.items():
        w = 2.0 if key[0] in catalog.GOAL_CLASSES else 1.0
        weights[iid] = w if rooms.get(key) == room else 0.25 * w
    return weights


def room_views(scene, data: mujoco.MjData, renderer: Renderer) -> list[tuple[int, CameraPose]]:
    """(room index, camera) for each room with navigable space: the best-scoring candidate view."""
    nav = scene.nav
    views = []
    for i, room in enumerate(scene.meta["rooms"]):
        cells = np.argwhere(navgrid.rooms_mask(nav.grid, [room]).astype(bool) & nav.navigable)
        if len(cells) == 0:
            continue
        spots = cells[(cells[:, 0] % CANDIDATE_SPACING == 0) & (cells[:, 1] % CANDIDATE_SPACING == 0)]
        if len(spots) == 0:
            spots = cells[len(cells) // 2:len(cells) // 2 + 1]
        xs, ys = nav.grid.to_world(spots[:, 0], spots[:, 1])
        weights = _instance_weights(scene, renderer, i)
        best, best_pose, fallback = None, None, (-1.0, None)
        for x, y in zip(xs, ys):
            for yaw in np.linspace(-np.pi, np.pi, HEADINGS, endpoint=False):
                pose = CameraPose(float(x), float(y), yaw=float(yaw), pitch=PITCH)
                f = renderer.render(data, pose, passes=("depth", "instances"))
                score = view_score(f.depth, f.instances, weights)
                valid = f.depth[f.depth > 0]
                median = float(np.median(valid)) if len(valid) else 0.0
                if median > fallback[0]:
                    fallback = (median, pose)
                if score is not None and (best is None or score > best):
                    best, best_pose = score, pose
        views.append((i, best_pose if best_pose is not None else fallback[1]))
    return views


def _text_block(height: int, width: int, lines: list[tuple[str, float, int]]) -> np.ndarray:
    img = np.full((height, width, 3), 255, dtype=np.uint8)
    y = 22
    for text, scale, thick in lines:
        plots.put_text(img, text, (8, y), scale, plots.TEXT_COLOR, thick)
        y += int(34 * scale) + 6
    return img


def _wrap(words: list[str], width: int, scale: float) -> list[str]:
    lines, line = [], ""
    for w in words:
        trial = f"{line}, {w}" if line else w
        if line and plots.text_width(trial, scale) > width:
            lines.append(line + ",")
            line = w
        else:
            line = trial
    return lines + ([line] if line else [])


def frames_figure(rows: list[dict], width: int, height: int, far: float) -> np.ndarray:
    """Labelled rows (room, what it sees | RGB | depth | labels), column titles, colour bar and class legend."""
    head = np.full((26, LABEL_W + 3 * width, 3), 255, dtype=np.uint8)
    for j, title in enumerate(("view", "RGB", "depth", "labels (class of each pixel)")):
        x = 8 if j == 0 else LABEL_W + (j - 1) * width + 8
        plots.put_text(head, title, (x, 18), 0.55, (0, 0, 0), 1)
    body = []
    for n, row in enumerate(rows, 1):
        lines = [(f"{n}: {row['room'].replace('_', ' ')}", 0.55, 2), (f"({row['x']:.1f}, {row['y']:.1f}) m, "
                 f"{row['yaw_deg']:.0f} deg", 0.4, 1), ("sees:", 0.4, 1)]
        lines += [(t, 0.4, 1) for t in _wrap(row["seen"] or ["no objects"], LABEL_W - 16, 0.4)]
        label = _text_block(height, LABEL_W, lines)
        strip = np.hstack([label, row["rgb"], plots.colour_depth(row["depth"], far),
                           plots.colour_labels(row["labels"])])
        strip[:, LABEL_W + width - 1:LABEL_W + width + 1] = 255  # thin gaps between the panels
        strip[:, LABEL_W + 2 * width - 1:LABEL_W + 2 * width + 1] = 255
        strip[-2:] = 255
        body.append(strip)
    total_w = LABEL_W + 3 * width
    seen = sorted({c for row in rows for c in row["seen"]}, key=catalog.class_id)
    entries = [plots.LegendEntry("box", catalog.FLOOR_COLOR, "no object (label 0)")] + plots.class_entries(seen)
    col_w = plots.column_width(entries, 0.45, 140)
    _, legend_h = plots.legend_size(entries, total_w - LABEL_W - 16, col_w, 20)
    foot = np.full((56 + legend_h + 12, total_w, 3), 255, dtype=np.uint8)
    foot[4:50, LABEL_W + width:LABEL_W + 2 * width] = plots.depth_colour_bar(width, far=far)
    plots.put_text(foot, "labels:", (8, 70), 0.45)
    plots.draw_legend(foot, entries, LABEL_W + 8, 56, total_w - LABEL_W - 16, col_w, 20, 0.45)
    return np.vstack([head] + body + [foot])


def topdown_figure(scene, views: list[tuple[int, CameraPose]], min_width: int = 900) -> np.ndarray:
    """The apartment from above, scaled to at least min_width, each camera numbered by its row in frames.png."""
    pic = scene.picture()
    a = np.array(scene.meta["topdown"]["world_to_pixel"], dtype=np.float64)
    s = max(1, int(np.ceil(min_width / pic.shape[1])))
    img = cv2.resize(pic, (pic.shape[1] * s, pic.shape[0] * s), interpolation=cv2.INTER_NEAREST)

    def screen(x, y):
        c, r = a @ np.array([x, y, 1.0])
        return int(round((c + 0.5) * s - 0.5)), int(round((r + 0.5) * s - 0.5))

    px_per_m = abs(a[0, 0]) * s
    for n, (_, p) in enumerate(views, 1):
        centre = screen(p.x, p.y)
        for side in (-1, 1):  # the field of view's edges, 1 m long
            edge = p.yaw + side * np.radians(39.5)
            cv2.line(img, centre, screen(p.x + np.cos(edge), p.y + np.sin(edge)), (0, 0, 0), 1, cv2.LINE_AA)
        cv2.arrowedLine(img, centre, screen(p.x + 0.6 * np.cos(p.yaw), p.y + 0.6 * np.sin(p.yaw)), (0, 0, 0), 3,
                        cv2.LINE_AA, tipLength=0.35)
        r = max(10, int(0.2 * px_per_m))
        cv2.circle(img, centre, r, (255, 255, 255), -1, cv2.LINE_AA)
        cv2.circle(img, centre, r, (0, 0, 0), 2, cv2.LINE_AA)
        label = str(n)
        tw = plots.text_width(label, 0.55, 2)
        plots.put_text(img, label, (centre[0] - tw // 2, centre[1] + 6), 0.55, (0, 0, 0), 2)
    entries = plots.apartment_entries(scene) + [plots.LegendEntry("circle", (255, 255, 255),
                                                                  "n: camera of view n (frames.png), its view")]
    w = img.shape[1]
    col_w = plots.column_width(entries, 0.45, 150)
    _, legend_h = plots.legend_size(entries, w - 20, col_w, 20)
    out = np.full((img.shape[0] + legend_h + 44, w, 3), 255, dtype=np.uint8)
    out[:img.shape[0]] = img
    y = img.shape[0] + 20
    plots.put_text(out, f"{scene.name}: {len(scene.meta['rooms'])} rooms, {scene.meta['area']:.0f} m^2, "
                        f"north up, 1 m = {px_per_m:.0f} px", (10, y), 0.5, (0, 0, 0), 1)
    plots.draw_legend(out, entries, 10, y + 6, w - 20, col_w, 20, 0.45)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="mjmultion demo", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("--out", type=Path, default=Path("out/demo"), help="output directory")
    ap.add_argument("--seed", type=int, default=0, help="apartment generator seed")
    ap.add_argument("--size", default="320x240", help="frame size WxH")
    args = ap.parse_args(argv)
    try:
        width, height = parse_size(args.size)
    except EvaluationError as err:
        ap.error(str(err))

    t = time.perf_counter()
    scene = generate_scene(args.seed)
    xml = write_scene(scene, args.out / "scene")
    print(f"apartment {scene.name} (seed {args.seed}): {len(scene.meta['rooms'])} rooms, "
          f"{len(scene.meta['objects'])} objects, generated in {time.perf_counter() - t:.2f} s -> {xml}")

    model = mujoco.MjModel.from_xml_path(str(xml))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    t = time.perf_counter()
    with Renderer(model, 64, 48) as small:
        views = room_views(scene, data, small)
    print(f"chose {len(views)} views in {time.perf_counter() - t:.1f} s")
    rows = []
    with Renderer(model, width, height) as renderer:
        far = renderer.depth_range[1]
        for room, pose in views:
            frame = renderer.render(data, pose)
            counts = np.bincount(frame.labels.ravel(), minlength=catalog.NUM_CLASSES + 1)[1:] / frame.labels.size
            seen = [catalog.class_name(i + 1) for i in np.nonzero(counts >= MIN_CLASS_FRACTION)[0]]
            rows.append({"room": scene.meta["rooms"][room]["type"], "x": pose.x, "y": pose.y,
                         "yaw_deg": np.degrees(pose.yaw), "seen": seen, "rgb": frame.rgb, "depth": frame.depth,
                         "labels": frame.labels})
            valid = frame.depth[frame.depth > 0]
            print(f"  view {len(rows)} ({rows[-1]['room']}) at ({pose.x:.2f}, {pose.y:.2f}) yaw "
                  f"{np.degrees(pose.yaw):.0f} deg, median depth {np.median(valid) if len(valid) else 0:.1f} m, "
                  f"sees: {', '.join(seen) or 'no objects'}")
    args.out.mkdir(parents=True, exist_ok=True)
    plots.write_png(args.out / "frames.png", frames_figure(rows, width, height, far))
    plots.write_png(args.out / "topdown.png", topdown_figure(scene, views))
    print(f"wrote {args.out / 'frames.png'} (rows: views; columns: RGB | depth | labels) "
          f"and {args.out / 'topdown.png'}")
    return 0
