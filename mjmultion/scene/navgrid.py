"""The navigable grid (5 cm cells) for a round robot, validity checks and top-down pictures.

Obstacles are the compiled model's collision geoms (what physics sees) whose
height range meets the robot's body (OBSTACLE_BAND); a free cell is navigable
when the robot's disk centred there touches no obstacle, it lies inside the
apartment and it belongs to the largest connected free region.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import mujoco
import numpy as np
import skfmm

from mjmultion import catalog
from mjmultion.geometry import CELL, GridSpec, footprint_corners

ROBOT_RADIUS = 0.18  # LoCoBot, as SemExp's agent radius
OBSTACLE_BAND = (0.02, 1.0)  # metres: geoms below the robot's top (camera mast ~0.9 m) block it
SUCCESS_DISTANCE = 1.0  # d_s of the paper
DOOR_REACH = 0.2  # metres: a navigable cell this close to a doorway's centre
MIN_ROOM_CELLS = 40  # a room counts as reachable with at least 0.1 m^2 of navigable floor


@dataclass
class NavGrid:
    grid: GridSpec
    obstacles: np.ndarray  # bool (rows, cols): a collision geom in the robot's height band
    inside: np.ndarray  # bool: inside a room
    navigable: np.ndarray  # bool: where the robot's centre may be (largest connected region)


def _poly_cells(grid: GridSpec, xy: np.ndarray) -> np.ndarray:
    """Polygon vertices in (col, row) cell coordinates for cv2, 4 fractional bits."""
    cols = (xy[:, 0] - grid.x0) / grid.res - 0.5
    rows = (xy[:, 1] - grid.y0) / grid.res - 0.5
    return np.round(np.stack([cols, rows], axis=1) * 16).astype(np.int32)


def fill_polygon(mask: np.ndarray, grid: GridSpec, xy: np.ndarray) -> None:
    cv2.fillConvexPoly(mask, _poly_cells(grid, np.asarray(xy, dtype=np.float64)), 1, lineType=cv2.LINE_8, shift=4)


def obstacle_mask(model: mujoco.MjModel, data: mujoco.MjData, grid: GridSpec,
                  band: tuple[float, float] = OBSTACLE_BAND) -> np.ndarray:
    """Cells covered by collision geoms (boxes, cylinders, capsules, spheres) within the height band."""
    mask = np.zeros(grid.shape, dtype=np.uint8)
    for i in range(model.ngeom):
        if model.geom_contype[i] == 0 and model.geom_conaffinity[i] == 0:
            continue
        gtype, size = int(model.geom_type[i]), model.geom_size[i]  # int: numpy ints are never "in" enum tuples
        pos, rot = data.geom_xpos[i], data.geom_xmat[i].reshape(3, 3)
        if gtype == mujoco.mjtGeom.mjGEOM_BOX:
            half = np.abs(rot) @ size
            corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * size
            xy = (corners @ rot.T + pos)[:, :2]
        elif gtype in (mujoco.mjtGeom.mjGEOM_CYLINDER, mujoco.mjtGeom.mjGEOM_CAPSULE, mujoco.mjtGeom.mjGEOM_SPHERE):
            r, axis = size[0], rot[:, 2]
            h = 0.0 if gtype == mujoco.mjtGeom.mjGEOM_SPHERE else size[1]
            cap = gtype != mujoco.mjtGeom.mjGEOM_CYLINDER
            half = np.array([0.0, 0.0, abs(axis[2]) * h + (r if cap else r * np.sqrt(max(0.0, 1 - axis[2] ** 2)))])
            t = np.linspace(0, 2 * np.pi, 17)[:-1]
            ring = np.stack([np.cos(t), np.sin(t)], axis=1) * r
            xy = np.concatenate([ring + pos[:2] + axis[:2] * h, ring + pos[:2] - axis[:2] * h])
        else:
            continue  # planes (the floor) and meshes (never used for collision here)
        zlo, zhi = pos[2] - half[2], pos[2] + half[2]
        if zhi < band[0] or zlo > band[1]:
            continue
        hull = cv2.convexHull(xy.astype(np.float32)).reshape(-1, 2)
        fill_polygon(mask, grid, hull)
    return mask.astype(bool)


def rooms_mask(grid: GridSpec, rooms: list[dict]) -> np.ndarray:
    mask = np.zeros(grid.shape, dtype=np.uint8)
    for room in rooms:
        fill_polygon(mask, grid, np.array(room["polygon"], dtype=np.float64))
    return mask.astype(bool)


def compute_navgrid(model: mujoco.MjModel, data: mujoco.MjData, bounds, rooms: list[dict],
                    radius: float = ROBOT_RADIUS, res: float = CELL) -> NavGrid:
    grid = GridSpec.covering(bounds, res=res, margin=0.25)
    obstacles = obstacle_mask(model, data, grid)
    inside = rooms_mask(grid, rooms)
    clear = cv2.distanceTransform((~obstacles).astype(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE) * res
    free = inside & (clear > radius)
    n, comp, stats, _ = cv2.connectedComponentsWithStats(free.astype(np.uint8), connectivity=8)
    if n <= 1:
        return NavGrid(grid, obstacles, inside, np.zeros_like(free))
    main = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    return NavGrid(grid, obstacles, inside, comp == main)


def footprint_mask(grid: GridSpec, obj: dict) -> np.ndarray:
    mask = np.zeros(grid.shape, dtype=np.uint8)
    fill_polygon(mask, grid, footprint_corners(obj["position"], obj["size"], obj["yaw"]))
    if not mask.any():  # smaller than a cell: mark the cell under its centre
        row, col = grid.to_cell(obj["position"][0], obj["position"][1])
        mask[int(row), int(col)] = 1
    return mask.astype(bool)


def geodesic(source: np.ndarray, domain: np.ndarray, res: float = CELL) -> np.ndarray:
    """Geodesic distance (m, fast marching) within `domain` from the edge of `source`.

    0 on the source cells, inf outside the domain and where the domain does not connect.
    """
    if not source.any():
        return np.full(source.shape, np.inf, dtype=np.float32)
    phi = np.ma.MaskedArray(np.where(source, -1.0, 1.0), mask=~(domain | source))
    try:
        dist = np.ma.filled(skfmm.distance(phi, dx=res), np.inf)
    except ValueError:  # no free cell touches the source: nothing is reachable
        dist = np.where(source, 0.0, np.inf)
    return np.maximum(dist, 0.0).astype(np.float32)


def success_region(nav: NavGrid, obj: dict, distance: float = SUCCESS_DISTANCE) -> np.ndarray:
    """Navigable cells within `distance` geodesic of an object's footprint (the paper's d_s rule).

    The distance runs through free space (not shrunk by the robot's radius) from the footprint's edge,
    and across the top or shelf of the piece an object stands on (`obj["support"]`); it is
    computed on a crop around the object: nothing farther than `distance` can count.
    """
    foot = footprint_mask(nav.grid, obj)
    free = ~nav.obstacles & nav.inside
    if obj.get("support") is not None:
        free = free | footprint_mask(nav.grid, obj["support"])
    rows, cols = np.nonzero(foot)
    pad = int(np.ceil(distance / nav.grid.res)) + 2
    r0, r1 = max(rows.min() - pad, 0), min(rows.max() + pad + 1, nav.grid.rows)
    c0, c1 = max(cols.min() - pad, 0), min(cols.max() + pad + 1, nav.grid.cols)
    crop = (slice(r0, r1), slice(c0, c1))
    geo = geodesic(foot[crop], free[crop], nav.grid.res)
    region = np.zeros_like(nav.navigable)
    region[crop] = nav.navigable[crop] & (geo <= distance)
    return region


def validate(nav: NavGrid, rooms: list[dict], objects: list[dict], doors: list[dict] = ()) -> list[str]:
    """What makes an apartment invalid for navigation; empty when it is valid.

    Every room must be reachable, every object must have a navigable cell within d_s, and the robot
    must be able to stand in every doorway (nothing blocks a door).
    """
    problems = []
    for door in doors:
        row, col = nav.grid.to_cell(*door["center"])
        r = int(np.ceil(DOOR_REACH / nav.grid.res))
        if not nav.navigable[max(row - r, 0):row + r + 1, max(col - r, 0):col + r + 1].any():
            problems.append(f"the door between rooms {door['rooms'][0]} and {door['rooms'][1]} is blocked")
    for room in rooms:
        cells = int((rooms_mask(nav.grid, [room]) & nav.navigable).sum())
        if cells < MIN_ROOM_CELLS:
            problems.append(f"{room['name']} ({room['type']}) is not reachable")
    for obj in objects:
        if not success_region(nav, obj).any():
            problems.append(f"{obj['body']} has no reachable cell within {SUCCESS_DISTANCE} m")
    return problems


# ---- pictures ------------------------------------------------------------------------------
CLUTTER_COLOR = (165, 165, 165)  # furniture outside the catalogue (labelled 0)
RUG_COLOR = (214, 204, 186)
def topdown_transform(bounds, res: float, margin: float = 0.25) -> dict:
    """Picture geometry: [col, row] = A @ [x, y, 1], pixel centres at integer coordinates, row 0 at the top."""
    grid = GridSpec.covering(bounds, res=res, margin=margin)
    a = [[1 / res, 0.0, -grid.x0 / res - 0.5], [0.0, -1 / res, grid.rows - 0.5 + grid.y0 / res]]
    return {"resolution": res, "width": grid.cols, "height": grid.rows,
            "world_to_pixel": [[round(v, 6) for v in row] for row in a], "origin": [grid.x0, grid.y0]}


def draw_topdown(meta: dict, res: float = 0.025) -> np.ndarray:
    """RGB picture of the apartment from above: room floors, walls, objects coloured by class."""
    grid = GridSpec.covering(meta["bounds"], res=res, margin=0.25)
    img = np.full(grid.shape + (3,), 255, dtype=np.uint8)
    for room in meta["rooms"]:
        m = rooms_mask(grid, [room])
        tint = np.array(room["floor_color"]) * 0.35 + 0.65
        img[m] = (np.array(catalog.FLOOR_COLOR) * tint).astype(np.uint8)
    walls = np.zeros(grid.shape, dtype=np.uint8)
    for w in meta["walls"]:
        fill_polygon(walls, grid, np.array(w))
    img[walls.astype(bool)] = catalog.WALL_COLOR
    # furniture outside the catalogue in grey, rugs first (under everything else)
    for obj in sorted(meta.get("clutter", []), key=lambda o: o["kind"] != "rug"):
        m = np.zeros(grid.shape, dtype=np.uint8)
        fill_polygon(m, grid, footprint_corners(obj["position"], obj["size"], obj["yaw"]))
        img[m.astype(bool)] = RUG_COLOR if obj["kind"] == "rug" else CLUTTER_COLOR
    for obj in sorted(meta["objects"], key=lambda o: o["on"] is not None):
        m = np.zeros(grid.shape, dtype=np.uint8)
        fill_polygon(m, grid, footprint_corners(obj["position"], obj["size"], obj["yaw"]))
        img[m.astype(bool)] = catalog.class_by_name(obj["class"]).color
    return img[::-1].copy()  # rows flipped for display: north up
