"""What a learned goal source sees and how its action becomes a long-term goal.

The policy's view of a `MapSnapshot` (the paper's encoder input, section III-B) is two stacks of
the 20 map channels (obstacles, explored, current and past locations, the 16 classes found so
far), each ``size`` x ``size``, uint8 0/1:

- the local window of ``local_size`` cells (SemExp's 240: 12 m) around the robot, max-pooled by
  ``local_size // size``;
- the whole map, zero-padded to a multiple of ``size`` and max-pooled to the same size.

Max pooling keeps every thin wall and every class cell visible at the coarser scale.

The action is a point a in [-1, 1]^2 of the local window (x to the right = +x in the world,
y up = +y), taken every 25 steps (`GoalDecoder`):

- ``goal="point"``: the paper's parameterisation; the goal is that cell (the local policy dilates
  it by SemExp's 10 cells);
- ``goal="frontier"``: the point snapped to the nearest frontier cell of the map (explored, free,
  next to unexplored space; cells the robot stood within 1 m of at a decision are dropped, as in
  `FrontierSource`), the goal being the frontier cells within ``SNAP_RADIUS`` of it. Every action
  then explores, and learning only has to choose where. With no frontier left it is the point.
- ``goal="residual"``: the same snapping, but the window is centred on the live frontier cell
  nearest to the robot, so that the action 0 is the nearest-frontier explorer's choice and the
  policy learns departures from it.
- ``goal="blob"``: an action chooses a whole frontier blob. The window is centred on the nearest
  cell of `FrontierSource`'s blob (the nearest live blob of at least ``FrontierSource.MIN_CELLS``
  cells); the point is snapped to the nearest cell of such a blob and the goal is that blob. The
  action 0 is then exactly `FrontierSource`'s goal (with no blob left, both fall back: the
  explorer to a random free cell, this to the point).

``centre="action"`` centres the local window of the view on the action's window (for "residual"
and "blob" the explorer's choice) instead of on the robot (``"robot"``, the default), so that an
action and the view share one frame: without it the network must find the anchor itself to know
where an action leads. The robot stays visible in its current-location channel.

`truth_view` is a training label, never an input: where each class's success region lies (ground
truth), in the view's two frames, pooled to 12 x 12; the learner's auxiliary loss predicts it from
the critic's features (`SACConfig.aux_weight`).

``reach`` (0, 1] scales the action before it is placed in the window: 1 spans the whole window
(+-6 m), 1/3 only +-2 m around the window's centre. A small reach keeps a saturated actor near the
nearest frontier (the "capped residual" of the README's ablations).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from mjmultion.agents.base import GoalRequest, MapSnapshot
from mjmultion.catalog import NUM_CLASSES
from mjmultion.mapping.semantic_map import NUM_CHANNELS

GOAL_MODES = ("point", "frontier", "residual", "blob")
CENTRES = ("robot", "action")
SNAP_RADIUS = 10  # cells (0.5 m) of frontier around the snapped cell
DEAD_RADIUS = 1.0  # m, as FrontierSource
TRUTH_SIZE = 12  # cells a side of each stack of `truth_view` (1 m cells in the window, about 3 m on the whole map)
TRUTH_SHAPE = (2 * NUM_CLASSES, TRUTH_SIZE, TRUTH_SIZE)  # `truth_view`: the classes in the window, then the whole map


@dataclass(frozen=True)
class ViewConfig:
    size: int = 48  # cells per side of each stack (local: 25 cm cells; whole map: 75 cm)
    local_size: int = 240  # the local window (SemExp's), cells
    goal: str = "frontier"  # "point" (the paper), "frontier", "residual" or "blob"
    reach: float = 1.0  # the share of the half window an action of magnitude 1 reaches
    centre: str = "robot"  # the local window of the view: on the robot, or on the action's window

    def __post_init__(self):
        for name in ("size", "local_size"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
                raise ValueError(f"ViewConfig.{name} must be a positive integer, got {v!r}")
        if self.local_size % self.size:
            raise ValueError(f"ViewConfig.local_size ({self.local_size}) must be a multiple of size ({self.size})")
        if isinstance(self.reach, bool) or not isinstance(self.reach, (int, float)) or not 0 < self.reach <= 1:
            raise ValueError(f"ViewConfig.reach must be a number in (0, 1], got {self.reach!r}")
        if self.centre not in CENTRES:
            raise ValueError(f"unknown view centre {self.centre!r}; choose one of {', '.join(CENTRES)}")
        if self.goal not in GOAL_MODES:
            raise ValueError(f"unknown goal parameterisation {self.goal!r}; choose one of {', '.join(GOAL_MODES)}")

    @property
    def channels(self) -> int:
        return 2 * NUM_CHANNELS

    @property
    def cell(self) -> float:
        """One cell of the view's local window in action units (`GoalDecoder.decode`'s scale)."""
        return (self.local_size // self.size) * 2 / (self.local_size - 1) / self.reach

    def to_dict(self) -> dict:
        return asdict(self)


def _max_pool(a: np.ndarray, f: int) -> np.ndarray:
    """Max over f x f blocks: rows first, then columns (15x faster than one max over both axes)."""
    c, h, w = a.shape
    rows = a.reshape(c, h // f, f, w).max(axis=2)
    return rows.reshape(c, h // f, w // f, f).max(axis=3)


def _window_origin(grid, pose, local_size: int) -> tuple[int, int]:
    row, col = (int(v) for v in grid.to_cell(float(pose[0]), float(pose[1])))
    return row - local_size // 2, col - local_size // 2


def _stacks(channels: np.ndarray, grid, pose, config: ViewConfig, origin: tuple[int, int] | None) -> np.ndarray:
    """Any (C, M, M) stack on the map grid as the view sees it: the pooled local window, then the
    pooled whole map, (2C, size, size)."""
    c, m = channels.shape[0], grid.rows
    s, L = config.size, config.local_size
    r0, c0 = _window_origin(grid, pose, L) if origin is None else origin
    local = np.zeros((c, L, L), dtype=np.uint8)
    ra, rb, ca, cb = max(r0, 0), min(r0 + L, m), max(c0, 0), min(c0 + L, m)
    if ra < rb and ca < cb:
        local[:, ra - r0:rb - r0, ca - c0:cb - c0] = channels[:, ra:rb, ca:cb]
    f = math.ceil(m / s)
    padded = np.zeros((c, f * s, f * s), dtype=np.uint8)
    off = (f * s - m) // 2
    padded[:, off:off + m, off:off + m] = channels
    return np.concatenate([_max_pool(local, L // s), _max_pool(padded, f)])


def policy_view(snapshot: MapSnapshot, pose, config: ViewConfig, origin: tuple[int, int] | None = None) -> np.ndarray:
    """uint8 (2 * NUM_CHANNELS, size, size): the pooled local window (its top-left cell `origin`,
    by default centred on the robot), then the pooled whole map."""
    return _stacks(snapshot.channels, snapshot.grid, pose, config, origin)


def class_masks(geo, grid) -> np.ndarray:
    """uint8 (16, M, M): each catalogue class's ground-truth success region (`Geodesics.class_region`)
    on the map grid; 0 for the classes the scene lacks. Privileged: a training label only."""
    from mjmultion import catalog
    from mjmultion.agents.baselines import TruthOnMap

    on_map = TruthOnMap(geo, grid)
    masks = np.zeros((catalog.NUM_CLASSES, grid.rows, grid.cols), dtype=np.uint8)
    for name in geo.classes():
        masks[catalog.class_id(name) - 1] = on_map.on_map(geo.class_region(name))
    return masks


def check_truth_size(view_size: int) -> None:
    """Refuse a view size that `truth_view` cannot pool to TRUTH_SIZE cells."""
    if view_size % TRUTH_SIZE:
        raise ValueError(f"the auxiliary loss predicts {TRUTH_SIZE} x {TRUTH_SIZE} cells: view_size must be a "
                         f"multiple of {TRUTH_SIZE}, not {view_size}")


def truth_view(masks: np.ndarray, grid, pose, config: ViewConfig, origin: tuple[int, int] | None = None) -> np.ndarray:
    """uint8 TRUTH_SHAPE: `class_masks` in the view's two frames (the local window at `origin`, the
    whole map), max-pooled to TRUTH_SIZE cells a side: where each class is, the label of the
    auxiliary loss (`SACConfig.aux_weight`)."""
    check_truth_size(config.size)
    return _max_pool(_stacks(masks, grid, pose, config, origin), config.size // TRUTH_SIZE)


class GoalDecoder:
    """Turns actions into goal masks (and a teacher's goal masks into actions), per episode."""

    def __init__(self, config: ViewConfig):
        self.config = config
        self._dead = None

    def reset(self) -> None:
        self._dead = None

    def _frontier(self, request: GoalRequest) -> np.ndarray:
        """The live frontier: frontier cells, less those the robot stood within DEAD_RADIUS of at a decision."""
        from mjmultion.agents.baselines import frontier_cells

        frontier, _ = frontier_cells(request)
        grid = request.map.grid
        rr, cc = np.ogrid[:grid.rows, :grid.cols]
        here = grid.to_cell(request.pose[0], request.pose[1])
        near = (rr - int(here[0])) ** 2 + (cc - int(here[1])) ** 2 < (DEAD_RADIUS / grid.res) ** 2
        if self._dead is None:
            self._dead = np.zeros_like(frontier)
        self._dead |= frontier & near
        return frontier & ~self._dead

    def _candidates(self, request: GoalRequest) -> tuple:
        """(anchor cells, snap cells, live frontier, blob labels): the window is centred on the anchor
        cell nearest to the robot (None: on the robot) and a point snaps to the nearest snap cell
        (None: the point itself); the blob labels are those of "blob"."""
        goal = self.config.goal
        if goal == "point":
            return None, None, None, None
        frontier = self._frontier(request)
        if goal == "blob":
            from mjmultion.agents.baselines import FrontierSource, frontier_blobs, nearest_blob, robot_distance

            comp, big = frontier_blobs(frontier, FrontierSource.MIN_CELLS)
            best = nearest_blob(comp, big, robot_distance(request))
            if best is None:
                return None, None, frontier, None
            return np.argwhere(comp == best), np.argwhere(big[comp]), frontier, comp
        cells = np.argwhere(frontier) if frontier.any() else None
        return (cells if goal == "residual" else None), cells, frontier, None

    def _origin(self, request: GoalRequest, anchors: np.ndarray | None) -> tuple[int, int]:
        """The top-left cell of the action's window: centred on the anchor cell nearest to the robot
        ("residual", "blob"), else on the robot."""
        L = self.config.local_size
        if anchors is not None:
            here = request.map.grid.to_cell(request.pose[0], request.pose[1])
            r, c = anchors[int(np.argmin((anchors[:, 0] - int(here[0])) ** 2 + (anchors[:, 1] - int(here[1])) ** 2))]
            return int(r) - L // 2, int(c) - L // 2
        return _window_origin(request.map.grid, request.pose, L)

    def view_origin(self, request: GoalRequest) -> tuple[int, int] | None:
        """The top-left cell of the view's local window where ``centre`` says (None: on the robot)."""
        if self.config.centre == "action":
            return self._origin(request, self._candidates(request)[0])
        return None

    def view(self, request: GoalRequest) -> np.ndarray:
        """The policy's view of a request (`policy_view`), its local window where ``centre`` says."""
        return policy_view(request.map, request.pose, self.config, self.view_origin(request))

    def decode(self, action, request: GoalRequest) -> np.ndarray:
        """A bool goal mask on the map grid for an action of the policy."""
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (2,) or not np.isfinite(a).all() or (np.abs(a) > 1.0 + 1e-6).any():
            raise ValueError(f"an action is 2 finite numbers in [-1, 1], got {action!r}")
        a = np.clip(a, -1.0, 1.0) * self.config.reach  # clip: float32 rounding only, the rest was refused above
        anchors, snaps, frontier, blobs = self._candidates(request)
        L, m = self.config.local_size, request.map.grid.rows
        r0, c0 = self._origin(request, anchors)
        col = int(np.clip(c0 + round((a[0] + 1) / 2 * (L - 1)), 0, m - 1))
        row = int(np.clip(r0 + round((a[1] + 1) / 2 * (L - 1)), 0, m - 1))
        if snaps is not None:
            r, c = snaps[int(np.argmin((snaps[:, 0] - row) ** 2 + (snaps[:, 1] - col) ** 2))]
            if blobs is not None:  # the whole blob
                return blobs == blobs[r, c]
            rr, cc = np.ogrid[:m, :m]  # the frontier cells around the snapped one
            return frontier & ((rr - r) ** 2 + (cc - c) ** 2 <= SNAP_RADIUS ** 2)
        goal = np.zeros(request.map.grid.shape, dtype=bool)
        goal[row, col] = True
        return goal

    def encode(self, goal: np.ndarray, request: GoalRequest) -> np.ndarray:
        """The action whose point is the goal cell nearest to the robot (a teacher's goal as an action;
        points beyond the action's reach are brought to its edge)."""
        cells = np.argwhere(goal)
        if not len(cells):
            raise ValueError("an empty goal mask has no action")
        here = request.map.grid.to_cell(request.pose[0], request.pose[1])
        k = int(np.argmin((cells[:, 0] - int(here[0])) ** 2 + (cells[:, 1] - int(here[1])) ** 2))
        return self._actions(cells[k:k + 1], self._origin(request, self._candidates(request)[0]))[0]

    def _actions(self, cells: np.ndarray, origin: tuple[int, int]) -> np.ndarray:
        """float32 (N, 2): the actions whose points are these (row, col) map cells, brought to the
        action's reach."""
        L, (r0, c0) = self.config.local_size, origin
        a = np.stack([(cells[:, 1] - c0) / (L - 1) * 2 - 1, (cells[:, 0] - r0) / (L - 1) * 2 - 1], 1)
        a = a / self.config.reach
        return np.clip(a, -1.0, 1.0).astype(np.float32)

    def candidates(self, request: GoalRequest) -> np.ndarray:
        """float32 (K, 2): the actions of every live blob the decoder can choose ("blob" goals), each
        blob as `encode` gives it (its cell nearest to the robot), nearest blob first, so that the
        first is the frontier explorer's choice; (0, 2) with no blob left."""
        if self.config.goal != "blob":
            raise ValueError(f"candidates are the frontier blobs of goal='blob', not goal={self.config.goal!r}")
        anchors, snaps, _, comp = self._candidates(request)
        if snaps is None:
            return np.zeros((0, 2), np.float32)
        here = request.map.grid.to_cell(request.pose[0], request.pose[1])
        d = (snaps[:, 0] - int(here[0])) ** 2 + (snaps[:, 1] - int(here[1])) ** 2
        labels = comp[snaps[:, 0], snaps[:, 1]]
        order = np.lexsort((d, labels))  # by blob, then by distance: each blob's nearest cell first
        first = order[np.r_[True, labels[order][1:] != labels[order][:-1]]]
        first = first[np.argsort(d[first], kind="stable")]  # nearest blob first
        return self._actions(snaps[first], self._origin(request, anchors))
