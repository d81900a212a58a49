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


def obstacle_hulls(model: mujoco.MjModel, data: mujoco.MjData, band: tuple[float, float] = OBSTACLE_BAND,
                   ring: int = 16) -> list[np.ndarray]:
    """Floor-plane convex hulls (k, 2) of the collision geoms (boxes, cylinders, capsules, spheres) within the
    height band; round geoms as `ring`-gons inscribed in their circles."""
    hulls = []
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
            t = np.linspace(0, 2 * np.pi, ring + 1)[:-1]
            ring_xy = np.stack([np.cos(t), np.sin(t)], axis=1) * r
            xy = np.concatenate([ring_xy + pos[:2] + axis[:2] * h, ring_xy + pos[:2] - axis[:2] * h])
        else:
            continue  # planes (the floor) and meshes (never used for collision here)
        zlo, zhi = pos[2] - half[2], pos[2] + half[2]
        if zhi < band[0] or zlo > band[1]:
            continue
        hulls.append(cv2.convexHull(xy.astype(np.float32)).reshape(-1, 2))
    return hulls


def obstacle_mask(model: mujoco.MjModel, data: mujoco.MjData, grid: GridSpec,
                  band: tuple[float, float] = OBSTACLE_BAND) -> np.ndarray:
    """Cells covered by collision geoms (boxes, cylinders, capsules, spheres) within the height band."""
    mask = np.zeros(grid.shape, dtype=np.uint8)
    for hull in obstacle_hulls(model, data, band):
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


# ---- the robot's true clearance -------------------------------------------------------------
EXACT_RING = 64  # vertices of a round geom's hull in the exact check: within 0.12% of its radius
FINE_STEP = 0.01  # metres between the points that decide a cut cell centres see


def _polygon_distance(px: np.ndarray, py: np.ndarray, hull: np.ndarray) -> np.ndarray:
    """Euclidean distance (m) from points to a convex polygon (k, 2); 0 inside it."""
    a = hull.astype(np.float64)
    e = np.roll(a, -1, axis=0) - a
    dx, dy = px[:, None] - a[:, 0], py[:, None] - a[:, 1]
    t = np.clip((dx * e[:, 0] + dy * e[:, 1]) / np.maximum((e ** 2).sum(axis=1), 1e-18), 0.0, 1.0)
    dist = np.hypot(dx - t * e[:, 0], dy - t * e[:, 1]).min(axis=1)
    cross = e[:, 0] * dy - e[:, 1] * dx
    return np.where((cross >= 0).all(axis=1) | (cross <= 0).all(axis=1), 0.0, dist)


def _clearance_at(x: np.ndarray, y: np.ndarray, hulls: list[np.ndarray], radius: float) -> np.ndarray:
    """Exact distance (m) from points to the nearest hull, where it is below `radius`; inf elsewhere."""
    best = np.full(len(x), np.inf)
    for hull in hulls:
        lo, hi = hull.min(axis=0) - radius, hull.max(axis=0) + radius
        near = np.nonzero((x >= lo[0]) & (x <= hi[0]) & (y >= lo[1]) & (y <= hi[1]))[0]
        if len(near):
            best[near] = np.minimum(best[near], _polygon_distance(x[near], y[near], hull))
    return best


def true_clearance(nav: NavGrid, hulls: list[np.ndarray], radius: float = ROBOT_RADIUS) -> np.ndarray:
    """Exact distance (m) from each navigable cell's centre to the nearest obstacle hull, where it can be
    below `radius`; inf elsewhere.

    The grid measures clearance between cell centres of the rasterised obstacles, which over-estimates it by
    up to about 0.035 m (measured on the shipped scenes); cells whose grid clearance is within two cells of
    the radius are measured exactly, the rest keep inf.
    """
    grid = nav.grid
    clear = cv2.distanceTransform((~nav.obstacles).astype(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE) * grid.res
    rows, cols = np.nonzero(nav.navigable & (clear < radius + 2 * grid.res))
    out = np.full(grid.shape, np.inf)
    out[rows, cols] = _clearance_at(*grid.to_world(rows, cols), hulls, radius)
    return out


def _bottleneck(nav: NavGrid, hulls: list[np.ndarray], piece: np.ndarray, rest: np.ndarray, radius: float,
                pad: int = 6) -> float:
    """The clearance (m, at most `radius`, to 1 mm) of the widest way from the cells of `piece` to those of
    `rest`, through points FINE_STEP apart within `pad` cells of the box around the piece and the cell of
    `rest` nearest it: a cut that cell centres see may be an artefact of where they fall."""
    g, k = nav.grid, int(round(nav.grid.res / FINE_STEP))
    to_piece = cv2.distanceTransform((~piece).astype(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
    nearest = np.unravel_index(np.argmin(np.where(rest, to_piece, np.inf)), piece.shape)
    rows, cols = np.nonzero(piece)
    rows, cols = np.append(rows, nearest[0]), np.append(cols, nearest[1])
    r0, r1 = max(rows.min() - pad, 0), min(rows.max() + pad + 1, g.rows)
    c0, c1 = max(cols.min() - pad, 0), min(cols.max() + pad + 1, g.cols)
    x = g.x0 + c0 * g.res + (np.arange((c1 - c0) * k) + 0.5) * FINE_STEP
    y = g.y0 + r0 * g.res + (np.arange((r1 - r0) * k) + 0.5) * FINE_STEP
    lo, hi = np.array([x[0], y[0]]) - radius, np.array([x[-1], y[-1]]) + radius
    near = [h for h in hulls if (h.max(axis=0) >= lo).all() and (h.min(axis=0) <= hi).all()]

    def fine(mask: np.ndarray) -> np.ndarray:
        return np.kron(mask[r0:r1, c0:c1], np.ones((k, k), dtype=bool))

    inside, a, b = fine(nav.inside), fine(piece), fine(rest)
    xx, yy = np.meshgrid(x, y)
    clear = np.full(inside.shape, -1.0)
    clear[inside] = _clearance_at(xx[inside], yy[inside], near, radius)

    def joined(c: float) -> bool:
        fits = clear >= c
        _, label = cv2.connectedComponents(fits.astype(np.uint8), connectivity=8)
        return bool(np.intersect1d(label[fits & a], label[fits & b]).size)

    if joined(radius):
        return radius
    worst, best = 0.0, radius  # joined at 0 (every point inside the rooms), not at the radius
    while best - worst > 0.001:
        mid = (worst + best) / 2
        worst, best = (mid, best) if joined(mid) else (worst, mid)
    return worst


def validate_for_robot(nav: NavGrid, model: mujoco.MjModel, data: mujoco.MjData, rooms: list[dict],
                       objects: list[dict], doors: list[dict] = (), radius: float = ROBOT_RADIUS) -> list[str]:
    """`validate`'s rules on the cells where the robot's disk really fits, and no gap the grid calls passable
    that is narrower than the robot; empty when the apartment is valid.

    A navigable cell fits the robot when the exact distance from its centre to every collision hull
    (`obstacle_hulls`, round geoms as EXACT_RING-gons) is at least `radius`. Removing the cells that do not fit
    (mostly a rim of one cell along walls and furniture) must leave the navigable region in one piece: any
    other piece, however small, holds cells the grid connects (episode starts are drawn from every navigable
    cell) behind a gap that physics does not let the robot through. Where cell centres see such a cut, points
    FINE_STEP apart around the piece decide, and measure the gap (one up to half a cell wider than the robot
    can fall between cell centres). The remaining region must then meet `validate`'s rules; passing this implies passing
    `validate` on the grid itself.
    """
    hulls = obstacle_hulls(model, data, ring=EXACT_RING)
    clearance = true_clearance(nav, hulls, radius)
    fits = nav.navigable & (clearance >= radius)
    n, pieces, stats, _ = cv2.connectedComponentsWithStats(fits.astype(np.uint8), connectivity=8)
    if n <= 1:
        return ["no navigable cell fits the robot"]
    order = 1 + np.argsort(-stats[1:, cv2.CC_STAT_AREA], kind="stable")
    keep = pieces == order[0]
    problems = []
    if n > 2:
        misfit = nav.navigable & ~fits
        to_main = cv2.distanceTransform((~keep).astype(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
        for i in order[1:]:
            piece = pieces == i
            through = _bottleneck(nav, hulls, piece, keep, radius)
            if through >= radius:
                keep |= piece
                continue
            rim = cv2.dilate(piece.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool) & misfit
            rows, cols = np.nonzero(rim)  # never empty: the grid's navigable region is one 8-connected piece
            k = int(np.argmin(to_main[rows, cols]))  # the misfit cell nearest the main piece: the gap
            x, y = nav.grid.to_world(rows[k], cols[k])
            where = [r["name"] for r in rooms if (rooms_mask(nav.grid, [r]) & piece).any()]
            problems.append(f"a gap at ({x:.2f}, {y:.2f}) that the grid calls passable is narrower than the robot "
                            f"(the widest way through is {2 * through:.3f} m wide, the robot {2 * radius:.2f} m): "
                            f"{int(stats[i, cv2.CC_STAT_AREA])} navigable cells behind it"
                            f"{' in ' + ', '.join(where) if where else ''} cannot be reached")
    return problems + validate(NavGrid(nav.grid, nav.obstacles, nav.inside, keep), rooms, objects, doors)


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
