"""SemExp's deterministic local policy: fast marching from a long-term goal on a 5 cm obstacle map.

One `FMMPlanner.act` call turns (obstacle map, pose, long-term goal) into the next discrete action,
following SemExp's `_plan` / `_get_stg` / `FMMPlanner` (Chaplot et al. 2020, repository
Object-Goal-Navigation):

- traversible = not dilate(obstacles | collision marks, disk(3)); cells the robot has driven over
  and a 3x3 square around the robot are always traversible (it never plans from inside an
  obstacle); unexplored cells are free (optimistic planning).
- the goal (a mask or one cell) is dilated by disk(10) and a distance field is marched from it over
  the traversible cells with scikit-fmm (cell units, the goal cells are the zero level).
- the short-term goal is the cell of lowest distance on the ring of radius 5 cells (cells whose
  centres lie in (4, 5] cells of the robot, traversible, and not lower than the robot's own value
  by more than 1.5 per cell of ring radius: SemExp's guard against stepping "through" a wall).
- the action turns towards it when the heading error exceeds 15 deg (2 left for a CCW error,
  3 right), else moves forward; `reached` when the distance at the robot's cell is below 5 cells,
  and the action is 0 (stop) then only if `stop_at_goal` (SemExp: stop and the goal was found).
- after a forward that moved less than 0.20 m, a rectangle of cells in front of the pose before
  that forward is marked as an obstacle for the rest of the episode: 2 cells deep starting 4 cells
  ahead, 1 cell wide after a partial move; consecutive stalls (moved < 5 cm) widen it to 3, then
  5 cells, then 4 deep from 3 cells ahead.

Departures from SemExp, each for a reason:
- collision marks are dilated with the obstacles (SemExp sets them untraversible after dilation):
  a 1-cell strip rasterised at an angle leaves diagonal gaps the 4-connected march slips through.
- the field is marched on a crop (the bounding box of the robot and the dilated goal plus
  `crop_margin` cells), not on a fixed 240x240 window, and is reused between calls while no cell
  whose traversibility changed touches the part of the field the decision reads (see `_reusable`),
  and only up to a band a little beyond what the decision reads (`march`'s limit, widened until
  it holds the robot's value and the ring's), which gives the same numbers there as marching the
  whole crop: the full-map fields of far goals cost a quarter to a half of the whole map's march.
- reached without `stop_at_goal` (SemExp would stop): inside the dilated goal the field is flat,
  and the disk dilation can reach through a wall, so from then on (for that goal) the robot
  steers by a second field, the distance to the undilated goal cells over traversible cells,
  while that is finite (goal cells inside an obstacle are not). Remaining ties on the ring go to
  the cell nearest to the undilated goal, then to the one needing the least turning; SemExp takes
  the first in raster order, a drift in an arbitrary direction.
- a turn that would undo the previous turn while the heading error is under 30 deg moves forward
  instead: with 30 deg turns and SemExp's 15 deg threshold, a heading about midway between two
  reachable headings is more than 15 deg from both, and SemExp's rule swings between them forever.
- an unreachable goal: the crop is enlarged to the whole map once (kept for that goal); if the goal
  is still unreachable the robot heads to the reachable cell nearest (Euclidean) to the goal, with
  `distance = inf`; once there it turns to face the goal and pushes forward once (the map may be
  wrong). If that push stalls, the goal is planned once more on obstacles dilated by
  `THIN_DILATION` (1 cell) instead of 3: 3 cells of dilation on each side, with the 5 cm cells the
  obstacles are mapped in, can close an opening of about 0.4 m on the map, which the 0.36 m robot
  fits through. Only if it is out of reach
  there too does `PlanResult.gave_up` say so and the robot turn left; the navigator
  (`agents.modular`) then gives the goal up and asks its goal source for another. SemExp has no
  such case: its goal is always reachable on its own map, and a robot that cannot get there keeps
  pushing until the episode ends.
- a gap given up on stays closed: `block_ahead` closes a disk just ahead of the robot for the rest
  of the episode, even over cells it drove over (which are otherwise always traversible). The
  navigator calls it when the robot is wedged (8 stalled forwards in a row where the map shows a
  way: a gap between two pieces of furniture that the 0.15 m dilation calls wide enough for a
  0.18 m robot), and `forget` clears the marks only when they seal the robot in (no cell a metre
  away is reachable any more, or no heading lets it out), the collision marks first. SemExp keeps
  its collision marks for the episode and never closes a gap it drove into: a robot wedged in one
  pushes into it again and again.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
import skfmm
from scipy.spatial import cKDTree

from mjmultion.actions import Action
from mjmultion.geometry import GridSpec, wrap_angle

# SemExp constants (sem_exp.py / fmm_planner.py of Object-Goal-Navigation).
OBSTACLE_DILATION = 3  # cells: skimage.morphology.disk(3) on the obstacle map
GOAL_DILATION = 10  # cells: disk(10) on the goal map (0.5 m)
STEP_CELLS = 5  # cells: FMMPlanner(step_size=5), the short-term goal ring (0.25 m)
TURN_THRESHOLD_DEG = 15.0  # half of the 30 deg turn
STOP_CELLS = 5  # cells: stop when the distance is below 0.25 m (0.25 * 100 / 5)
COLLISION_THRESHOLD = 0.20  # m: args.collision_threshold
STALL_EPS = 0.05  # m: |dx| and |dy| below this count as "did not move" (widens the marks)
BAND_MARGIN = 25.0  # cells: added to the first band marched (`FMMPlanner._band`)
BAND_GROWTH = 1.5  # a band too narrow for the decision is widened this much and marched again
BAND_MAX = 800.0  # cells: a band this wide is widened to the whole field
CLEAR_RADIUS = 1  # cells: the (2r+1)^2 square around the robot kept traversible
THIN_DILATION = 1  # cells: the obstacle dilation a goal out of reach is tried with once before it is given up
RATIO_GUARD = -1.5  # SemExp: ring cells with (d - d0) / max(5, r) < -1.5 are ignored
BLOCK_RADIUS = 4  # cells: a gap given up on (`FMMPlanner.block_ahead`) is closed by a disk this wide (ours) ...
BLOCK_AHEAD = 6  # cells: ... centred this far ahead of the robot (its front is 3.6 cells ahead)

STOP, FORWARD, LEFT, RIGHT = Action.STOP, Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT


@dataclass(frozen=True)
class PlannerConfig:
    """The local policy's constants (SemExp's unless noted). Cells are map cells (5 cm)."""

    obstacle_dilation: int = OBSTACLE_DILATION  # disk radius; with a 0.18 m robot and 5 cm cells
    goal_dilation: int = GOAL_DILATION  # SemExp's disk(10): reaching within 0.5 m of a goal cell is enough
    step_cells: int = STEP_CELLS  # the short-term goal ring (0.25 m)
    turn_threshold_deg: float = TURN_THRESHOLD_DEG
    stop_cells: int = STOP_CELLS  # reached: distance to the dilated goal below this many cells
    collision_threshold: float = COLLISION_THRESHOLD  # m: a forward that moved less than this stalled
    crop_margin: int = 40  # cells (2 m) around the robot and goal bounding box planned on (ours)
    mark_visited: bool = True  # SemExp: cells driven over are traversible
    unexplored_traversible: bool = True  # SemExp: optimistic; False plans only over explored cells
    reuse_fields: bool = True  # keep a distance field while map changes cannot alter the decision (ours)

    def __post_init__(self):
        ints = {"obstacle_dilation": 0, "goal_dilation": 0, "step_cells": 2, "stop_cells": 0}
        for name, low in ints.items():
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < low:
                raise ValueError(f"PlannerConfig.{name} must be an integer >= {low}, not {v!r}")
        m = self.crop_margin
        if isinstance(m, bool) or not isinstance(m, (int, np.integer)) or m < self.step_cells + 2:
            raise ValueError(f"PlannerConfig.crop_margin must be an integer >= step_cells + 2 "
                             f"({self.step_cells + 2}), not {m!r}")
        for name in ("turn_threshold_deg", "collision_threshold"):
            v = getattr(self, name)
            if not isinstance(v, (int, float, np.integer, np.floating)) or not math.isfinite(v) or v < 0:
                raise ValueError(f"PlannerConfig.{name} must be a finite number >= 0, not {v!r}")


@dataclass
class PlanResult:
    action: int  # 1 forward, 2 left, 3 right; 0 only with stop_at_goal when reached
    reached: bool  # the distance to the dilated goal is below stop_cells
    distance: float  # m along the planned field to the dilated goal; inf if unreachable
    short_term_goal: tuple[int, int]  # (row, col) the robot steers to
    mode: str = "crop"  # "crop", "full" (whole map) or "nearest" (goal unreachable: nearest reachable cell)
    replanned: bool = False  # the distance field was (re)computed in this call
    gave_up: bool = False  # nowhere to go and the last push forward failed: the goal cannot be reached from here
    nearest: tuple[int, int] | None = None  # mode "nearest": the reachable cell nearest to the goal, headed for


@dataclass
class _Field:
    key: tuple  # what the sources are
    box: tuple[int, int, int, int]  # r0, r1, c0, c1 on the map
    domain: np.ndarray  # bool crop: traversible | sources, as marched
    dist: np.ndarray  # float64 crop, cells; inf where unreachable (or at least `limit`)
    limit: float = math.inf  # the march's band: values at or above it were not computed (`march`)
    level: float = math.inf  # the highest value the last decision on it read (`_ring`)


@dataclass
class _Goal:
    mask: np.ndarray | None  # the caller's mask (a copy), None for a cell goal
    cell: tuple[int, int] | None
    source: np.ndarray  # bool, map-sized: the undilated goal cells
    dilated: np.ndarray  # bool, map-sized
    bbox: tuple[int, int, int, int]  # of the dilated goal: r0, r1, c0, c1
    cells: np.ndarray  # (n, 2) undilated goal cells
    version: int
    tree: cKDTree | None = None
    mode: str = "crop"
    approach: bool = False  # reached once without stopping: steering by the undilated goal
    inner_mode: str = "crop"  # where the undilated goal is planned to: "crop", "full", "none" (unreachable)
    nearest_target: tuple[int, int] | None = None
    nearest_domain: np.ndarray | None = None  # full-map domain the target was chosen on
    thin: bool = False  # planned on obstacles dilated by THIN_DILATION (after a push out of reach failed)


def disk(radius: int) -> np.ndarray:
    """skimage.morphology.disk: a (2r+1)^2 uint8 kernel of the cells with i^2 + j^2 <= r^2."""
    i = np.arange(-radius, radius + 1)
    return (i[:, None] ** 2 + i[None, :] ** 2 <= radius ** 2).astype(np.uint8)


def _as_mask(a, name: str, shape: tuple[int, int]) -> np.ndarray:
    """A bool view (bool input) or a thresholded copy (> 0.5) of a map-shaped 2-D array."""
    a = np.asarray(a)
    if a.shape != shape:
        raise ValueError(f"{name} must have the grid's shape {shape}, got {a.shape}")
    if a.dtype == bool:
        return a
    if not (np.issubdtype(a.dtype, np.integer) or np.issubdtype(a.dtype, np.floating)):
        raise ValueError(f"{name} must be a bool or numeric array, got dtype {a.dtype}")
    return a > 0.5


def _bbox(mask: np.ndarray) -> tuple[int, int, int, int]:
    rows = np.flatnonzero(mask.any(axis=1))
    cols = np.flatnonzero(mask.any(axis=0))
    return int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1


def march(sources: np.ndarray, domain: np.ndarray, limit: float = math.inf) -> np.ndarray:
    """Distance (cells, first-order fast marching) from the source cells through `domain`; inf elsewhere.

    With a finite `limit` only the cells of distance below it get their value (the others inf), and
    the march runs on the crop that can hold them: fast marching fixes the values in increasing
    order, each from neighbours of smaller value, so those below the limit are the whole march's
    (the same numbers), and a value grows by at least 1/sqrt(2) per cell (the two-neighbour update
    at equal neighbours), so a cell below the limit lies within limit * sqrt(2) cells of a source."""
    if not sources.any():
        return np.full(sources.shape, np.inf)
    if math.isfinite(limit):
        r0, r1, c0, c1 = _bbox(sources)
        m = int(math.ceil(limit * math.sqrt(2.0))) + 2
        box = max(r0 - m, 0), min(r1 + m, sources.shape[0]), max(c0 - m, 0), min(c1 + m, sources.shape[1])
        dist = np.full(sources.shape, np.inf)
        dist[box[0]:box[1], box[2]:box[3]] = _march(_cut(sources, box), _cut(domain, box), limit)
        return dist
    return _march(sources, domain, limit)


def _march(sources: np.ndarray, domain: np.ndarray, limit: float) -> np.ndarray:
    phi = np.ma.MaskedArray(np.where(sources, 0.0, 1.0), mask=~(domain | sources))
    try:
        if math.isfinite(limit):
            dist = np.ma.filled(skfmm.distance(phi, dx=1.0, narrow=float(limit)), np.inf)
        else:
            dist = np.ma.filled(skfmm.distance(phi, dx=1.0), np.inf)
    except ValueError:  # no traversible cell touches the sources
        return np.where(sources, 0.0, np.inf)
    dist[sources] = 0.0
    return dist


class FMMPlanner:
    """SemExp's FMM local policy with per-episode collision marks (see the module docstring)."""

    def __init__(self, config: PlannerConfig = PlannerConfig()):
        if not isinstance(config, PlannerConfig):
            raise ValueError(f"config must be a PlannerConfig, not {type(config).__name__}")
        self.config = config
        self.grid: GridSpec | None = None
        self._obstacle_kernel = disk(config.obstacle_dilation)
        self._thin_kernel = disk(min(THIN_DILATION, config.obstacle_dilation))
        self._goal_kernel = disk(config.goal_dilation)
        self._cross = cv2.getStructuringElement(cv2.MORPH_CROSS, (3, 3))

    # ---- episode state -----------------------------------------------------------------------
    def reset(self, grid: GridSpec) -> None:
        """Start an episode on a map of this geometry: forget collision marks, visited cells and plans."""
        if not isinstance(grid, GridSpec):
            raise ValueError(f"reset() needs a GridSpec, not {type(grid).__name__}")
        self.grid = grid
        self.collisions = np.zeros(grid.shape, dtype=bool)  # marks from stalled forwards
        self.blocked = np.zeros(grid.shape, dtype=bool)  # gaps given up on (`block_ahead`), even where driven over
        self.visited = np.zeros(grid.shape, dtype=np.uint8)  # cells driven over (1)
        self._col_width = 1
        self._stalled = False  # the last action was a forward that moved less than collision_threshold
        self._last_cell: tuple[int, int] | None = None
        self._goal: _Goal | None = None
        self._goal_version = 0
        self._fields: dict[str, _Field] = {}

    # ---- the policy ----------------------------------------------------------------------------
    def act(self, obstacles: np.ndarray, pose, goal, explored: np.ndarray | None = None,
            last_action: int | None = None, last_displacement=None, stop_at_goal: bool = False) -> PlanResult:
        """The next action towards `goal` (a bool mask of goal cells or a (row, col) cell).

        obstacles / explored: map-shaped masks (bool, or numbers > 0.5); explored only matters with
        ``unexplored_traversible=False``. pose: [x, y, yaw] in the world frame. last_action /
        last_displacement: the previous action and the [dx, dy, dyaw] it achieved (the environment's
        ``displacement`` observation), for collision marking (skipped when either is None).
        `PlanResult.distance` is to the dilated goal, along the field marched on the crop.
        """
        if self.grid is None:
            raise ValueError("call reset(grid) before act()")
        grid, cfg = self.grid, self.config
        obstacles = _as_mask(obstacles, "obstacles", grid.shape)
        explored = None if explored is None else _as_mask(explored, "explored", grid.shape)
        x, y, yaw = self._check_pose(pose)
        fr, fc = (y - grid.y0) / grid.res, (x - grid.x0) / grid.res  # fractional cell coordinates
        cell = (int(math.floor(fr)), int(math.floor(fc)))
        if not bool(grid.contains(*cell)):
            raise ValueError(f"pose ({x:.3f}, {y:.3f}) lies outside the grid {grid}")
        g = self._set_goal(goal)
        self._update_collisions(x, y, yaw, last_action, last_displacement)
        if cfg.mark_visited:
            self._mark_visited(cell)
        result = self._decide(g, obstacles, explored, cell, fr, fc, yaw, last_action, stop_at_goal)
        if result.gave_up and not g.thin and cfg.obstacle_dilation > THIN_DILATION:
            # out of reach on the map dilated by obstacle_dilation, and the push from its nearest cell
            # stalled: before giving the goal up, plan once on obstacles dilated by THIN_DILATION (the
            # gap the dilation closed may be wide enough for the robot)
            g.thin, g.mode, g.inner_mode, g.nearest_target, g.nearest_domain = True, "crop", "crop", None, None
            self._fields = {}
            result = self._decide(g, obstacles, explored, cell, fr, fc, yaw, last_action, stop_at_goal)
        return result

    def _decide(self, g, obstacles, explored, cell, fr, fc, yaw, last_action, stop_at_goal) -> PlanResult:
        grid, cfg = self.grid, self.config
        fields_before = {k: id(v) for k, v in self._fields.items()}
        plan = None
        if g.mode == "crop":
            want = self._crop(cell, g.bbox)
            plan = self._plan("crop", ("goal", g.version), g.dilated, want, obstacles, explored, cell, fr, fc, yaw)
            if not math.isfinite(plan[0]):
                g.mode = "full"
        if g.mode == "full":
            plan = self._plan("full", ("goal", g.version), g.dilated, (0, grid.rows, 0, grid.cols),
                              obstacles, explored, cell, fr, fc, yaw)
            if not math.isfinite(plan[0]):
                g.mode = "nearest"
        if g.mode == "nearest":
            plan = self._plan_nearest(g, obstacles, explored, cell, fr, fc, yaw)
        d0, stg = plan
        if (g.approach or d0 < cfg.stop_cells) and not stop_at_goal and g.mode != "nearest":
            # Reached but told not to stop: within the dilated goal the field is flat (and may reach
            # through a wall), so from now on (for this goal) steer by the distance to the undilated
            # goal cells, as long as they can be reached over traversible cells.
            inner_d0, inner_stg = math.inf, None
            for mode, box in (("crop", self._crop(cell, g.bbox)), ("full", (0, grid.rows, 0, grid.cols))):
                if g.inner_mode == mode:
                    inner_d0, inner_stg = self._plan("inner_" + mode, ("inner", g.version), g.source, box,
                                                     obstacles, explored, cell, fr, fc, yaw)
                    if not math.isfinite(inner_d0):  # as for the goal: the whole map, then give up
                        g.inner_mode = "full" if mode == "crop" else "none"
            if math.isfinite(inner_d0) and inner_stg is not None:
                stg, g.approach = inner_stg, True
        replanned = any(fields_before.get(k) != id(v) for k, v in self._fields.items())
        reached = g.mode != "nearest" and d0 < cfg.stop_cells
        stuck = stg is None  # boxed in (no traversible cell around), or at the nearest reachable cell
        if stuck:
            stg = self._toward_goal(g, fr, fc)
        angle = math.atan2(stg[0] + 0.5 - fr, stg[1] + 0.5 - fc)
        err = math.degrees(wrap_angle(angle - yaw))
        gave_up = stuck and self._stalled  # pushing on failed: the goal cannot be reached from here
        if reached and stop_at_goal:
            action = STOP
        elif gave_up:  # turn away (the navigator asks for another goal)
            action = LEFT
        elif err > cfg.turn_threshold_deg:
            action = LEFT
        elif err < -cfg.turn_threshold_deg:
            action = RIGHT
        else:
            action = FORWARD
        if action in (LEFT, RIGHT) and last_action == (RIGHT if action == LEFT else LEFT) and not stuck \
                and abs(err) < 2 * cfg.turn_threshold_deg:
            # undoing the last turn: the heading lies between the two, both just over the threshold
            # (a 30 deg turn is twice it); turning again would swing between them forever
            action = FORWARD
        distance = d0 * grid.res if g.mode != "nearest" and math.isfinite(d0) else math.inf
        return PlanResult(action, bool(reached), float(distance), (int(stg[0]), int(stg[1])), g.mode, replanned,
                          bool(gave_up), g.nearest_target if g.mode == "nearest" else None)

    # ---- inputs ---------------------------------------------------------------------------------
    @staticmethod
    def _check_pose(pose) -> tuple[float, float, float]:
        try:
            p = np.asarray(pose, dtype=np.float64).reshape(-1)
        except (TypeError, ValueError) as err:
            raise ValueError(f"pose must be [x, y, yaw] numbers, got {pose!r}") from err
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise ValueError(f"pose must be 3 finite numbers [x, y, yaw], got {pose!r}")
        return float(p[0]), float(p[1]), float(p[2])

    def _set_goal(self, goal) -> _Goal:
        grid, g = self.grid, self._goal
        if isinstance(goal, np.ndarray) and goal.ndim == 2:
            mask = _as_mask(goal, "goal", grid.shape)
            if g is not None and g.mask is not None and np.array_equal(g.mask, mask):
                return g
            if not mask.any():
                raise ValueError("the goal mask is empty: give at least one goal cell")
            mask, cell = mask.copy(), None
        else:
            try:
                r, c = goal
                ok = all(isinstance(v, (int, np.integer)) and not isinstance(v, (bool, np.bool_)) for v in (r, c))
            except (TypeError, ValueError):
                ok = False
            if not ok:
                raise ValueError(f"goal must be a {grid.shape} mask or a (row, col) pair of ints, got {goal!r}")
            cell = (int(r), int(c))
            if not bool(grid.contains(*cell)):
                raise ValueError(f"goal cell {cell} lies outside the grid of shape {grid.shape}")
            if g is not None and g.cell == cell:
                return g
            mask = None
        src = mask if mask is not None else np.zeros(grid.shape, dtype=bool)
        if cell is not None:
            src[cell] = True
        r0, r1, c0, c1 = _bbox(src)
        k = self.config.goal_dilation
        r0, r1 = max(r0 - k, 0), min(r1 + k, grid.rows)
        c0, c1 = max(c0 - k, 0), min(c1 + k, grid.cols)
        dilated = np.zeros(grid.shape, dtype=bool)
        dilated[r0:r1, c0:c1] = cv2.dilate(src[r0:r1, c0:c1].astype(np.uint8), self._goal_kernel) > 0
        self._goal_version += 1
        self._goal = _Goal(mask, cell, src, dilated, (r0, r1, c0, c1), np.argwhere(src), self._goal_version)
        self._fields = {}
        return self._goal

    # ---- collision marks and visited cells --------------------------------------------------------
    def _update_collisions(self, x, y, yaw, last_action, last_displacement) -> None:
        self._stalled = False
        if last_action is None:
            return
        if isinstance(last_action, (bool, np.bool_)) or not isinstance(last_action, (int, np.integer)) \
                or not 0 <= int(last_action) <= 3:
            raise ValueError(f"last_action must be None or an action in 0..3, got {last_action!r}")
        if int(last_action) != FORWARD or last_displacement is None:
            return
        d = np.asarray(last_displacement, dtype=np.float64).reshape(-1)
        if d.shape not in ((2,), (3,)) or not np.all(np.isfinite(d)):
            raise ValueError(f"last_displacement must be [dx, dy, dyaw] finite numbers, got {last_displacement!r}")
        dx, dy = float(d[0]), float(d[1])
        x1, y1 = x - dx, y - dy  # the pose the forward started from
        t1 = yaw - (float(d[2]) if d.shape == (3,) else 0.0)
        buf, length = 4, 2
        if abs(dx) < STALL_EPS and abs(dy) < STALL_EPS:  # SemExp: repeated stalls widen the marks
            self._col_width += 2
            if self._col_width == 7:
                buf, length = 3, 4
            self._col_width = min(self._col_width, 5)
        else:
            self._col_width = 1
        if math.hypot(dx, dy) >= self.config.collision_threshold:
            return
        self._stalled = True
        w, res, grid = self._col_width, self.grid.res, self.grid
        i, j = np.meshgrid(np.arange(length) + buf, np.arange(w) - w // 2, indexing="ij")
        c, s = math.cos(t1), math.sin(t1)
        wx = x1 + res * (i * c + j * s)
        wy = y1 + res * (i * s - j * c)
        rows, cols = grid.to_cell(wx.ravel(), wy.ravel())
        rows, cols = np.clip(rows, 0, grid.rows - 1), np.clip(cols, 0, grid.cols - 1)
        self.collisions[rows, cols] = True

    def _mark_visited(self, cell: tuple[int, int]) -> None:
        last = self._last_cell
        if last is not None and max(abs(last[0] - cell[0]), abs(last[1] - cell[1])) <= 20:
            cv2.line(self.visited, (last[1], last[0]), (cell[1], cell[0]), 1)
        self.visited[cell] = 1
        self._last_cell = cell

    def block_ahead(self, pose) -> None:
        """Close the gap in front of the robot for the rest of the episode: a disk of BLOCK_RADIUS
        cells BLOCK_AHEAD cells ahead of the pose, untraversible even where the robot drove before."""
        x, y, yaw = self._check_pose(pose)
        r, res, grid = BLOCK_RADIUS, self.grid.res, self.grid
        row, col = (int(v) for v in grid.to_cell(x + BLOCK_AHEAD * res * math.cos(yaw),
                                                 y + BLOCK_AHEAD * res * math.sin(yaw)))
        rr, cc = np.ogrid[:grid.rows, :grid.cols]
        self.blocked |= (rr - row) ** 2 + (cc - col) ** 2 <= r * r
        self._fields = {}

    def forget(self, marks: str) -> None:
        """Forget the collision marks ("collisions") or the gaps given up on ("blocked", `block_ahead`)."""
        if marks not in ("collisions", "blocked"):
            raise ValueError(f"marks is 'collisions' or 'blocked', not {marks!r}")
        getattr(self, marks)[:] = False
        self._col_width = 1
        self._fields = {}

    def reachable(self, obstacles: np.ndarray, pose, explored: np.ndarray | None = None) -> np.ndarray:
        """The map cells the robot can reach from its pose over traversible cells (4-connected)."""
        grid = self.grid
        obstacles = _as_mask(obstacles, "obstacles", grid.shape)
        explored = None if explored is None else _as_mask(explored, "explored", grid.shape)
        x, y, _ = self._check_pose(pose)
        cell = tuple(int(v) for v in grid.to_cell(x, y))
        return _component(self._traversible((0, grid.rows, 0, grid.cols), obstacles, explored, cell), cell)

    # ---- fields ---------------------------------------------------------------------------------
    def _crop(self, cell, bbox) -> tuple[int, int, int, int]:
        m, (rows, cols) = self.config.crop_margin, self.grid.shape
        r0, r1 = min(cell[0], bbox[0]) - m, max(cell[0] + 1, bbox[1]) + m
        c0, c1 = min(cell[1], bbox[2]) - m, max(cell[1] + 1, bbox[3]) + m
        return max(r0, 0), min(r1, rows), max(c0, 0), min(c1, cols)

    def _traversible(self, box, obstacles, explored, cell, thin: bool = False) -> np.ndarray:
        """Traversible cells of a crop: SemExp's rules (module docstring)."""
        r0, r1, c0, c1 = box
        k, (rows, cols) = self.config.obstacle_dilation, self.grid.shape
        p0, p1, q0, q1 = max(r0 - k, 0), min(r1 + k, rows), max(c0 - k, 0), min(c1 + k, cols)
        given_up = self.blocked[p0:p1, q0:q1]
        blocked = (obstacles[p0:p1, q0:q1] | self.collisions[p0:p1, q0:q1] | given_up).view(np.uint8)
        if k > 0:
            blocked = cv2.dilate(blocked, self._thin_kernel if thin else self._obstacle_kernel)
        trav = blocked[r0 - p0:r1 - p0, c0 - q0:c1 - q0] == 0
        if explored is not None and not self.config.unexplored_traversible:
            trav &= explored[r0:r1, c0:c1]
        if self.config.mark_visited:
            trav |= self.visited[r0:r1, c0:c1].view(bool) & ~given_up[r0 - p0:r1 - p0, c0 - q0:c1 - q0]
        rr, cc = cell[0] - r0, cell[1] - c0
        trav[max(rr - CLEAR_RADIUS, 0):rr + CLEAR_RADIUS + 1, max(cc - CLEAR_RADIUS, 0):cc + CLEAR_RADIUS + 1] = True
        return trav

    def _plan(self, slot, key, sources_map, want, obstacles, explored, cell, fr, fc, yaw):
        """(distance at the robot in cells, short-term goal cell or None) from a cached or new field."""
        cached = self._fields.get(slot)
        if self.config.reuse_fields and cached is not None and cached.key == key and _contains(cached.box, want):
            box = cached.box
            trav = self._traversible(box, obstacles, explored, cell, self._goal.thin)
            domain = trav | _cut(sources_map, box)
            d0, stg, level = self._ring(cached, trav, fr, fc, yaw)
            if level + 1.0 < cached.limit and self._reusable(cached, domain, level):
                cached.level = level
                return d0, stg
        box = want
        sources = _cut(sources_map, box)
        trav = self._traversible(box, obstacles, explored, cell, self._goal.thin)
        domain = trav | sources
        robot = (cell[0] - box[0], cell[1] - box[2])
        if not _connected(domain, sources, robot):
            # the robot cannot reach the goal here: its field value would be inf, so skip the march
            field = _Field(key, box, domain, np.where(sources, 0.0, np.inf))
            d0, stg, _ = self._ring(field, trav, fr, fc, yaw)
        else:
            # March a band around the goal wide enough for what the decision reads (the robot's value
            # and the ring's minimum, and later `_reusable`: up to level + 1), widened until it is; the
            # decision is the whole field's (`march`).
            limit = self._band(sources, robot, cached if cached is not None and cached.key == key else None)
            while True:
                field = _Field(key, box, domain, march(sources, domain, limit), limit)
                d0, stg, level = self._ring(field, trav, fr, fc, yaw)
                if level + 1.0 < limit or not math.isfinite(limit):
                    break
                limit = BAND_GROWTH * limit if limit < BAND_MAX else math.inf
            field.level = level
        self._fields[slot] = field
        return d0, stg

    def _band(self, sources: np.ndarray, robot: tuple[int, int], last: _Field | None) -> float:
        """The first band to march: BAND_MARGIN cells more than the level the last field of the same
        goal read (the robot moves 5 cells a step), else than twice the straight distance from the
        robot to the nearest source cell (a detour that long fits; a longer one widens the band)."""
        if last is not None and math.isfinite(last.level):
            return last.level + BAND_MARGIN
        rows, cols = np.nonzero(sources)
        straight = float(np.sqrt(np.min((rows - robot[0]) ** 2 + (cols - robot[1]) ** 2)))
        return 2.0 * straight + BAND_MARGIN

    def _reusable(self, cached: _Field, domain: np.ndarray, level: float) -> bool:
        """Whether marching again on `domain` would give the same decision as the cached field.

        Fast marching fixes a cell's value from neighbours of smaller value only, so the field
        below `level` (all the decision reads: the robot's value and the ring's minimum) cannot
        change while every cell whose traversibility changed, and its 4 neighbours, lie above it.
        """
        changed = domain != cached.domain
        if not changed.any():
            return True
        if not math.isfinite(level):
            return False
        near = cv2.dilate(changed.view(np.uint8), self._cross).view(bool)
        return not bool((cached.dist[near] <= level + 1.0).any())

    def _ring(self, field: _Field, trav, fr, fc, yaw):
        """SemExp's get_short_term_goal on a field: (d0, stg map cell or None, level of the field read)."""
        dist, r0, c0 = field.dist, field.box[0], field.box[2]
        step, h, w = self.config.step_cells, dist.shape[0], dist.shape[1]
        fr, fc = fr - r0, fc - c0
        ri, ci = int(math.floor(fr)), int(math.floor(fc))
        d0 = float(dist[ri, ci])
        rs = np.arange(ri - step - 1, ri + step + 2)
        cs = np.arange(ci - step - 1, ci + step + 2)
        rr, cc = np.meshgrid(rs, cs, indexing="ij")
        dy, dx = rr + 0.5 - fr, cc + 0.5 - fc
        rad = np.hypot(dy, dx)
        ok = (rr >= 0) & (rr < h) & (cc >= 0) & (cc < w) & (rad > step - 1) & (rad <= step)
        rr, cc, dy, dx, rad = rr[ok], cc[ok], dy[ok], dx[ok], rad[ok]
        v = dist[rr, cc]
        # Step only onto traversible cells: goal cells are sources of the field even inside obstacles.
        ok = trav[rr, cc] & np.isfinite(v)
        if math.isfinite(d0):
            ok &= (v - d0) / np.maximum(rad, step) >= RATIO_GUARD
        if not ok.any() or not math.isfinite(d0):
            return d0, None, math.inf
        rr, cc, dy, dx, v = rr[ok], cc[ok], dy[ok], dx[ok], v[ok]
        best = np.flatnonzero(v == v.min())
        if len(best) > 1:  # ties (inside the dilated goal): nearest to the undilated goal, then least turning
            g = self._goal
            if g.tree is None:
                g.tree = cKDTree(g.cells)
            euclid, _ = g.tree.query(np.stack([rr[best] + r0, cc[best] + c0], axis=1))
            turn = np.abs(wrap_angle(np.arctan2(dy[best], dx[best]) - yaw))
            i = int(best[np.lexsort((turn, np.round(euclid, 6)))[0]])
        else:
            i = int(best[0])
        return d0, (int(rr[i]) + r0, int(cc[i]) + c0), max(d0, float(v[i]))

    def _plan_nearest(self, g: _Goal, obstacles, explored, cell, fr, fc, yaw):
        """Goal unreachable on the whole map: head for the reachable cell nearest to it (Euclidean)."""
        grid = self.grid
        full = (0, grid.rows, 0, grid.cols)
        domain = self._traversible(full, obstacles, explored, cell, g.thin) | g.dilated
        if g.nearest_domain is None or not np.array_equal(domain, g.nearest_domain):
            mine = _component(domain, cell)
            if (mine & g.dilated).any():  # the map changed and the goal is reachable again
                g.mode, g.nearest_target, g.nearest_domain = "full", None, None
                d0, stg = self._plan("full", ("goal", g.version), g.dilated, full, obstacles, explored,
                                     cell, fr, fc, yaw)
                if math.isfinite(d0):
                    return d0, stg
                g.mode = "nearest"
            edt = cv2.distanceTransform((~g.dilated).view(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
            edt[~mine] = np.inf
            target = np.unravel_index(int(np.argmin(edt)), edt.shape)
            g.nearest_target, g.nearest_domain = (int(target[0]), int(target[1])), domain
        target = g.nearest_target
        src = np.zeros(grid.shape, dtype=bool)
        src[target] = True
        for box in (self._crop(cell, (target[0], target[0] + 1, target[1], target[1] + 1)), full):
            d0, stg = self._plan("nearest", ("nearest", g.version, target), src, box,
                                 obstacles, explored, cell, fr, fc, yaw)
            if math.isfinite(d0):
                break
        if d0 < self.config.stop_cells:  # there: face the goal and push on
            stg = None
        return d0, stg

    def _toward_goal(self, g: _Goal, fr, fc) -> tuple[int, int]:
        """The undilated goal cell nearest to the robot (where to look when there is nowhere to go)."""
        if g.tree is None:
            g.tree = cKDTree(g.cells)
        _, i = g.tree.query([fr - 0.5, fc - 0.5])
        return int(g.cells[i][0]), int(g.cells[i][1])


def _component(domain: np.ndarray, cell: tuple[int, int]) -> np.ndarray:
    """The 4-connected region of `domain` (bool) that holds `cell` (`cell` lies in `domain`)."""
    _, labels = cv2.connectedComponents(domain.view(np.uint8), connectivity=4)
    return labels == labels[cell]


def _connected(domain: np.ndarray, sources: np.ndarray, cell: tuple[int, int]) -> bool:
    """Whether `cell` and a source cell lie in one 4-connected region of `domain` (where fast
    marching from the sources reaches it; a connected-components pass costs a few ms where the
    march of the whole map costs 0.1-0.2 s). Sources lie in `domain`, so a cell outside it
    (the background's label) reaches none."""
    return bool((_component(domain, cell) & sources).any())


def _contains(outer, inner) -> bool:
    return outer[0] <= inner[0] and outer[1] >= inner[1] and outer[2] <= inner[2] and outer[3] >= inner[3]


def _cut(a: np.ndarray, box) -> np.ndarray:
    return a[box[0]:box[1], box[2]:box[3]]
