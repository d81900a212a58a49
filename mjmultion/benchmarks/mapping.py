"""A scripted survey of a shipped apartment (scan at a few spots, walk between them) and the mapper's benchmark.

`survey_poses` picks navigable spots by farthest-point sampling (the first is the cell with most
clearance), orders them as a nearest-neighbour tour and returns the poses of a robot that turns
12 x 30 deg on each spot and walks the geodesic between consecutive spots in 0.25 m steps.
`render_survey` renders those poses with free cameras at the camera height (no robot in the scene).
"""

from __future__ import annotations

import math
import time

import mujoco
import numpy as np
from scipy import ndimage

from mjmultion.actions import FORWARD_STEP, TURN_ANGLE
from mjmultion.camera import DEFAULT_CAMERA
from mjmultion.scene import navgrid
from mjmultion.scene.scene import Scene, load_scene
from mjmultion.sim.render import CameraPose, Frame, Renderer
from mjmultion.task.geodesics import scene_geodesics

BENCH_SCENE = "Alderbrook"  # a shipped test apartment
TURN = TURN_ANGLE  # the paper's turn action
STEP = FORWARD_STEP  # m, the paper's forward action


def _spots(navigable: np.ndarray, n: int) -> list[tuple[int, int]]:
    clearance = ndimage.distance_transform_edt(navigable)
    first = np.unravel_index(int(np.argmax(clearance)), navigable.shape)
    cells = np.argwhere(navigable)
    # Prefer cells with clearance, so spots are not pressed against furniture.
    roomy = cells[clearance[navigable] >= min(4.0, float(clearance.max()))]
    chosen = [tuple(int(v) for v in first)]
    dist = np.hypot(roomy[:, 0] - first[0], roomy[:, 1] - first[1])
    for _ in range(n - 1):
        k = int(np.argmax(dist))
        chosen.append((int(roomy[k, 0]), int(roomy[k, 1])))
        dist = np.minimum(dist, np.hypot(roomy[:, 0] - roomy[k, 0], roomy[:, 1] - roomy[k, 1]))
    tour, left = [chosen[0]], chosen[1:]
    while left:
        r, c = tour[-1]
        k = min(range(len(left)), key=lambda i: (left[i][0] - r) ** 2 + (left[i][1] - c) ** 2)
        tour.append(left.pop(k))
    return tour


def _walk(navigable: np.ndarray, res: float, a: tuple[int, int], b: tuple[int, int]) -> list[tuple[int, int]]:
    """Cells along the geodesic from a to b (steepest descent of the distance field to b)."""
    source = np.zeros_like(navigable)
    source[b] = True
    field = navgrid.geodesic(source, navigable, res)
    path, cur = [a], a
    offsets = [(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1) if dr or dc]
    while cur != b and len(path) < navigable.size:
        best = min(((cur[0] + dr, cur[1] + dc) for dr, dc in offsets
                    if 0 <= cur[0] + dr < navigable.shape[0] and 0 <= cur[1] + dc < navigable.shape[1]),
                   key=lambda rc: field[rc])
        if not field[best] < field[cur]:
            break  # b unreachable from here (never for spots of one connected region)
        path.append(best)
        cur = best
    return path


def survey_poses(scene: Scene, spots: int = 5, turns: int = 12) -> list[np.ndarray]:
    """Poses [x, y, yaw] of a scan (``turns`` x 30 deg) at each spot and a walk between consecutive spots."""
    geo = scene_geodesics(scene)
    grid, nav = geo.grid, geo.navigable
    tour = _spots(nav, spots)
    poses: list[np.ndarray] = []
    yaw = 0.0
    stride = max(1, int(round(STEP / grid.res)))
    for i, spot in enumerate(tour):
        x, y = (float(v) for v in grid.to_world(*spot))
        for _ in range(turns):
            poses.append(np.array([x, y, yaw]))
            yaw = math.remainder(yaw + TURN, 2 * math.pi)
        if i + 1 < len(tour):
            cells = _walk(nav, grid.res, spot, tour[i + 1])[::stride]
            pts = [tuple(float(v) for v in grid.to_world(*rc)) for rc in cells]
            for (x0, y0), (x1, y1) in zip(pts[:-1], pts[1:]):
                yaw = math.atan2(y1 - y0, x1 - x0)
                poses.append(np.array([x1, y1, yaw]))
    return poses


def render_survey(scene: Scene, poses, width: int = DEFAULT_CAMERA.width, height: int = DEFAULT_CAMERA.height,
                  camera_height: float = DEFAULT_CAMERA.camera_height,
                  passes=("rgb", "depth", "labels")) -> list[Frame]:
    """Frames (rgb, depth and labels by default) of free cameras at the poses (pitch 0)."""
    model = scene.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    with Renderer(model, width, height) as renderer:
        return [renderer.render(data, CameraPose(float(p[0]), float(p[1]), camera_height, float(p[2])), passes)
                for p in poses]


def bench_mapper(quick: bool, scene_name: str = BENCH_SCENE) -> dict:
    """Median time (ms) of one 160 x 120 frame into the default full map, on rendered frames of a test apartment."""
    from mjmultion.mapping.semantic_map import SemanticMap

    scene = load_scene(scene_name, "test")
    poses = survey_poses(scene, spots=2 if quick else 5)
    frames = render_survey(scene, poses)
    smap = SemanticMap()
    times = []
    for _ in range(2 if quick else 5):
        smap.reset(poses[0])
        for f, p in zip(frames, poses):
            t = time.perf_counter()
            smap.update(f.rgb, f.depth, f.labels, p)
            times.append(time.perf_counter() - t)
    return {"mapper_ms": round(1e3 * float(np.median(times)), 3),
            "mapper_ms_p90": round(1e3 * float(np.percentile(times, 90)), 3),
            "mapper_frames": len(times), "mapper_scene": scene.name}
