"""Speed of the FMM local policy in episode-like runs of the real environment, on the navigator's full map.

`bench_planner(quick)` drives the robot of `mjmultion.load(scene, k=2)` with `FMMPlanner` to each
target class's success region in turn (an oracle long-term goal), on the navigator's full map
(34 m at 5 cm) with the apartment's ground-truth obstacles embedded in it, two ways:

- "revealed" (what an agent with a mapper sees): the map starts empty and after every step the
  obstacle cells within SemExp's 5 m vision range and 79 deg field of view are added (no occlusion:
  a stand-in for the semantic mapper, which the planner's cost depends on only through how often
  the map changes near the path);
- "static": the whole ground-truth obstacle map from the start.

Only the `act` calls are timed. Keys: planner_ms (median per act, revealed map), planner_ms_p90,
planner_ms_static, planner_replan_frac (share of revealed-map acts that marched a field),
planner_acts, planner_found_frac (target classes found / targets, revealed map).
"""

from __future__ import annotations

import math
import time

import numpy as np

from mjmultion.camera import DEFAULT_CAMERA
from mjmultion.geometry import GridSpec
from mjmultion.mapping.semantic_map import MapConfig
from mjmultion.planning.fmm import FMMPlanner, PlannerConfig

MAP_CELLS = MapConfig().size  # the navigator's full map (SemExp's is 480: 2400 cm at 5 cm)
VISION_CELLS = 100  # SemExp: 5 m vision range
HFOV_DEG = DEFAULT_CAMERA.hfov_deg  # the robot's camera (SemExp's 79 deg)


def full_map_grid(grid: GridSpec, cells: int = MAP_CELLS) -> tuple[GridSpec, int, int]:
    """A cells x cells grid centred on `grid`, aligned to its cells; also the (row, col) offset of `grid`."""
    if grid.rows > cells or grid.cols > cells:
        raise ValueError(f"a {grid.rows}x{grid.cols} grid does not fit in a {cells}x{cells} map")
    r_off, c_off = (cells - grid.rows) // 2, (cells - grid.cols) // 2
    return GridSpec(grid.x0 - c_off * grid.res, grid.y0 - r_off * grid.res, cells, cells, grid.res), r_off, c_off


def reveal(known: np.ndarray, truth: np.ndarray, grid: GridSpec, pose) -> None:
    """Add the true obstacles within the vision range and field of view of `pose` to `known` (in place)."""
    x, y, yaw = (float(v) for v in pose)
    row, col = grid.to_cell(x, y)
    r0, r1 = max(int(row) - VISION_CELLS, 0), min(int(row) + VISION_CELLS + 1, grid.rows)
    c0, c1 = max(int(col) - VISION_CELLS, 0), min(int(col) + VISION_CELLS + 1, grid.cols)
    cx, cy = grid.to_world(np.arange(c0, c1)[None, :], np.arange(r0, r1)[:, None])
    dx, dy = cx - x, cy - y
    ang = np.abs(np.mod(np.arctan2(dy, dx) - yaw + math.pi, 2 * math.pi) - math.pi)
    seen = (np.hypot(dx, dy) <= VISION_CELLS * grid.res) & (ang <= math.radians(HFOV_DEG / 2))
    known[r0:r1, c0:c1] |= truth[r0:r1, c0:c1] & seen


def _run(env, geo, revealed: bool, max_steps: int, config: PlannerConfig) -> dict:
    big, r_off, c_off = full_map_grid(geo.grid)
    truth = np.zeros(big.shape, dtype=bool)
    truth[r_off:r_off + geo.grid.rows, c_off:c_off + geo.grid.cols] = geo.obstacles
    known = np.zeros_like(truth) if revealed else truth
    planner = FMMPlanner(config)
    planner.reset(big)
    ts = env.reset()
    targets = env.episode_stats()["targets"]
    times, replans, last = [], 0, None
    for cls in targets:
        goal = np.zeros(big.shape, dtype=bool)
        goal[r_off:r_off + geo.grid.rows, c_off:c_off + geo.grid.cols] = geo.class_region(cls)
        while cls not in env.episode_stats()["found_steps"] and len(times) < max_steps and not ts.last():
            obs = ts.observation
            if revealed:
                reveal(known, truth, big, obs["pose"])
            t = time.perf_counter()
            res = planner.act(known, obs["pose"], goal, last_action=last, last_displacement=obs["displacement"])
            times.append(time.perf_counter() - t)
            replans += res.replanned
            ts, last = env.step(res.action), res.action
    found = len(env.episode_stats()["found_steps"])
    return {"times": times, "replans": replans, "found": found, "targets": len(targets)}


def bench_planner(quick: bool = False, scenes: tuple[str, ...] = ("Alderbrook", "Birchwood", "Cedarvale")) -> dict:
    """Median time of one `FMMPlanner.act` in episode-like runs (module docstring); times in ms."""
    import mjmultion
    from mjmultion.scene.scene import load_scene
    from mjmultion.task.geodesics import scene_geodesics

    runs = [(scenes[0], 0)] if quick else [(s, e) for s in scenes for e in (0, 1)]
    max_steps = 150 if quick else 400
    config = PlannerConfig()
    out = {"revealed": [], "static": []}
    for scene, episode in runs:
        env = mjmultion.load(scene, k=2, episode=episode, width=32, height=24)
        geo = scene_geodesics(load_scene(scene, "test"))
        try:
            for mode in out:
                out[mode].append(_run(env, geo, mode == "revealed", max_steps, config))
        finally:
            env.close()
    rev = [t for r in out["revealed"] for t in r["times"]]
    sta = [t for r in out["static"] for t in r["times"]]
    return {
        "planner_ms": round(float(np.median(rev)) * 1e3, 3),
        "planner_ms_p90": round(float(np.percentile(rev, 90)) * 1e3, 3),
        "planner_ms_static": round(float(np.median(sta)) * 1e3, 3),
        "planner_replan_frac": round(sum(r["replans"] for r in out["revealed"]) / max(len(rev), 1), 3),
        "planner_acts": len(rev),
        "planner_found_frac": round(sum(r["found"] for r in out["revealed"]) /
                                    max(sum(r["targets"] for r in out["revealed"]), 1), 3),
    }


if __name__ == "__main__":
    import json
    import sys

    print(json.dumps(bench_planner(quick="--quick" in sys.argv), indent=1))
