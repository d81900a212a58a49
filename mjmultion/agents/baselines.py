"""Non-learned agents and goal sources: random (the paper's baseline), frontier, oracle, and the
room oracle (a diagnostic: what a perfect room-level prior is worth)."""

from __future__ import annotations

import cv2
import numpy as np

from mjmultion.agents.base import EpisodeInfo, GoalRequest, GroundTruth, SourceBase
from mjmultion.geometry import GridSpec
from mjmultion.task.geodesics import Geodesics


class RandomAgent:
    """The paper's Random baseline: a uniformly random action every step, no map.

    It draws among move_forward, turn_left and turn_right: with the paper's found rule a
    stop ends the episode at once, which would leave the baseline nothing to measure.
    """

    name = "random"
    privileged = False

    def __init__(self, rng: np.random.Generator):
        self._rng = rng

    def reset(self, info: EpisodeInfo, timestep, truth: GroundTruth | None = None) -> None:
        pass

    def act(self, timestep) -> int:
        return int(self._rng.integers(1, 4))

    def finish(self, timestep) -> None:
        pass


def round_kernel(radius: int) -> np.ndarray:
    """A round (2r+1)^2 uint8 structuring element (OpenCV's ellipse), for dilating by a radius."""
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * radius + 1, 2 * radius + 1))


def frontier_cells(request: GoalRequest) -> tuple[np.ndarray, np.ndarray]:
    """(frontier, free): explored free cells (away from mapped obstacles) next to unexplored space."""
    m = request.map
    explored, obstacles = m.explored(), m.obstacles()
    free = explored & ~cv2.dilate(obstacles.astype(np.uint8), round_kernel(2)).astype(bool)
    unknown = cv2.dilate((~explored).astype(np.uint8), round_kernel(1)).astype(bool)
    return free & unknown, free


def robot_distance(request: GoalRequest) -> np.ndarray:
    """Each map cell's straight-line distance (m) to the robot's cell."""
    grid = request.map.grid
    row, col = (int(v) for v in grid.to_cell(request.pose[0], request.pose[1]))
    rr, cc = np.ogrid[:grid.rows, :grid.cols]
    return np.sqrt((rr - row) ** 2 + (cc - col) ** 2) * grid.res


def frontier_blobs(frontier: np.ndarray, min_cells: int) -> tuple[np.ndarray, np.ndarray]:
    """(labels, big): the frontier's 8-connected blobs, and per label whether it has at least
    min_cells cells (the background, label 0, never has)."""
    _, comp, stats, _ = cv2.connectedComponentsWithStats(frontier.astype(np.uint8), connectivity=8)
    big = stats[:, cv2.CC_STAT_AREA] >= min_cells
    big[0] = False
    return comp, big


def nearest_blob(comp: np.ndarray, big: np.ndarray, dist: np.ndarray) -> int | None:
    """The label of the big blob nearest to the robot (`dist`: each cell's distance to it; the first
    label on a tie), or None without one. `FrontierSource`'s choice."""
    best = None
    for k in np.flatnonzero(big):
        d = float(dist[comp == k].min())
        if best is None or d < best[0]:
            best = (d, int(k))
    return None if best is None else best[1]


class FrontierSource(SourceBase):
    """Classical nearest-frontier exploration (Yamauchi 1997): the goal is the nearest frontier.

    A frontier cell is explored, free (away from mapped obstacles) and next to unexplored space.
    Frontier cells still unexplored once the robot has stood within DEAD_RADIUS of them cannot be
    seen from the floor (behind or under furniture) and are dropped for the episode; blobs smaller
    than MIN_CELLS are noise. Without that, nearest-frontier exploration dithers between two tiny
    unobservable frontiers.
    """

    name = "frontier"
    MIN_CELLS = 10  # half a metre of frontier
    DEAD_RADIUS = 1.0  # m

    def reset(self, info: EpisodeInfo, rng: np.random.Generator, truth: GroundTruth | None = None) -> None:
        super().reset(info, rng)
        self._dead = None

    def _blobs(self, request: GoalRequest) -> tuple:
        """(labels, big, dist, free): the live frontier's blobs (`frontier_blobs`), each cell's
        distance to the robot and the explored free cells."""
        frontier, free = frontier_cells(request)
        dist = robot_distance(request)
        if self._dead is None:
            self._dead = np.zeros_like(frontier)
        self._dead |= frontier & (dist < self.DEAD_RADIUS)
        frontier &= ~self._dead
        comp, big = frontier_blobs(frontier, self.MIN_CELLS)
        return comp, big, dist, free

    def choose(self, request: GoalRequest) -> np.ndarray:
        comp, big, dist, free = self._blobs(request)
        best = nearest_blob(comp, big, dist)
        if best is not None:
            return comp == best
        return self._fallback(free, dist)

    def _fallback(self, free: np.ndarray, dist: np.ndarray) -> np.ndarray:
        # nothing left to explore: a random explored free cell away from the robot
        cells = np.argwhere(free & (dist >= self.DEAD_RADIUS))
        if not len(cells):
            cells = np.argwhere(free) if free.any() else np.argwhere(np.ones_like(free))
        goal = np.zeros_like(free)
        goal[tuple(cells[int(self.rng.integers(len(cells)))])] = True
        return goal


def _majority(ids: np.ndarray) -> int:
    """The most common room index among cells inside a room (-1: none is)."""
    ids = ids[ids >= 0]
    return int(np.bincount(ids).argmax()) if len(ids) else -1


class RoomOracleSource(FrontierSource):
    """A diagnostic, not a baseline to beat: the frontier explorer told which rooms hold each goal
    class (not where in the room). It measures what a perfect room-level prior is worth.

    It goes to the nearest blob of the live frontier that lies in or leads into a room holding a
    class still to find; with none, to the nearest blob, as `FrontierSource`. A blob lies in the
    room most of its cells are in and leads into the room most of the unexplored cells within
    LEADS_INTO of it are in (the majority, so that a blob ending at a wall does not lead through it).
    """

    name = "room_oracle"
    privileged = True
    LEADS_INTO = 0.25  # m

    def reset(self, info: EpisodeInfo, rng: np.random.Generator, truth: GroundTruth | None = None) -> None:
        if truth is None or not truth.rooms:
            raise ValueError("the room oracle needs the episode's ground truth with its rooms (task.ground_truth())")
        super().reset(info, rng)
        self.rooms, self._room_map = truth.rooms, None

    def room_map(self, grid: GridSpec) -> np.ndarray:
        """int16 (rows, cols) on the map grid: each cell's room index, -1 outside every room."""
        if self._room_map is None:
            ids = np.full((grid.rows, grid.cols), -1, dtype=np.int16)
            for i, (polygon, _) in enumerate(self.rooms):
                xy = np.asarray(polygon, dtype=float)
                r, c = grid.to_cell(xy[:, 0], xy[:, 1])
                cv2.fillPoly(ids, [np.stack([c, r], axis=1).astype(np.int32)], i)
            self._room_map = ids
        return self._room_map

    def choose(self, request: GoalRequest) -> np.ndarray:
        comp, big, dist, free = self._blobs(request)
        rooms = self.room_map(request.map.grid)
        wanted = [i for i, (_, held) in enumerate(self.rooms) if held & set(request.remaining)]
        unknown = ~request.map.explored()
        reach = round_kernel(max(1, round(self.LEADS_INTO / request.map.grid.res)))
        promising = np.zeros_like(big)
        for k in np.flatnonzero(big):
            blob = comp == k
            near = cv2.dilate(blob.astype(np.uint8), reach).astype(bool) & unknown
            promising[k] = bool(np.isin([_majority(rooms[blob]), _majority(rooms[near])], wanted).any())
        best = nearest_blob(comp, promising, dist) if promising.any() else nearest_blob(comp, big, dist)
        if best is not None:
            return comp == best
        return self._fallback(free, dist)


class TruthOnMap:
    """Ground truth of the scene resampled onto the navigator's map grid (for the oracle)."""

    def __init__(self, geo: Geodesics, grid: GridSpec):
        rows, cols = np.meshgrid(np.arange(grid.rows), np.arange(grid.cols), indexing="ij")
        x, y = grid.to_world(rows, cols)
        r, c = geo.grid.to_cell(x, y)
        self.valid = geo.grid.contains(r, c)
        self._r, self._c = np.clip(r, 0, geo.grid.rows - 1), np.clip(c, 0, geo.grid.cols - 1)

    def on_map(self, mask: np.ndarray) -> np.ndarray:
        return mask[self._r, self._c] & self.valid


class OracleSource(SourceBase):
    """An upper bound: the ground-truth map and the optimal chain of g.

    It follows the episode's optimal class order (`Episode.g_order`) and, at each stage, heads
    for the cell of the current class's success region that minimises the distance from the
    robot plus the exact cost-to-go through the remaining classes (backward fields of the same
    multi-source Dijkstra that computes g). It checks the whole chain (geodesics, episodes,
    planner, controller): its G-SPL should come out close to 1 minus what the local policy and
    the discrete actions lose.
    """

    name = "oracle"
    privileged = True
    GOAL_RADIUS = 5  # cells around the chosen cell: one forward step, so that a step cannot jump over the goal

    def reset(self, info: EpisodeInfo, rng: np.random.Generator, truth: GroundTruth | None = None) -> None:
        if truth is None:
            raise ValueError("the oracle needs the episode's ground truth (task.ground_truth())")
        super().reset(info, rng)
        self.geo = truth.geodesics
        self.graph = self.geo.graph()
        self.order = [c for c in (truth.g_order or info.targets)]
        regions = [self.geo.class_region(c) for c in self.order]
        # cost_to_go[j](x): shortest length from x through the classes after j, in order
        cost = [None] * len(self.order)
        cost[-1] = np.zeros(self.geo.grid.shape)
        for j in range(len(self.order) - 2, -1, -1):
            cost[j] = self.graph.distance_field(regions[j + 1], initial=cost[j + 1])
        self.regions, self.cost_to_go, self.truth, self._blocked = regions, cost, None, None

    def choose(self, request: GoalRequest) -> np.ndarray:
        grid = request.map.grid
        if self.truth is None:
            self.truth = TruthOnMap(self.geo, grid)
        j = next(i for i, c in enumerate(self.order) if c in request.remaining)
        here = self.graph.distance_field(self.geo.cell(request.pose[0], request.pose[1]))
        total = np.where(self.regions[j], here + self.cost_to_go[j], np.inf)
        row, col = np.unravel_index(int(np.argmin(total)), total.shape)
        goal = np.zeros(self.geo.grid.shape, dtype=np.uint8)
        cv2.circle(goal, (int(col), int(row)), self.GOAL_RADIUS, 1, -1)
        return self.truth.on_map(goal.astype(bool) & self.regions[j])

    def planning_obstacles(self) -> np.ndarray:
        """Where the robot's centre may not be: the complement of the exact navigable grid
        (plan with no further dilation)."""
        if self._blocked is None:  # the same every step of the episode
            self._blocked = self.truth.on_map(~self.geo.navigable)
        return self._blocked
