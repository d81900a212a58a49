"""What a learned goal source sees and how its action becomes a long-term goal.

The policy's view of a `MapSnapshot` (the paper's encoder input, section III-B) is two stacks of
the 20 map channels (obstacles, explored, current and past locations, the 16 classes found so
far), each ``size`` x ``size``, uint8 0/1:

- the local window of ``local_size`` cells (SemExp's 240: 12 m) centred on the robot, max-pooled
  by ``local_size // size``;
- the whole map, zero-padded to a multiple of ``size`` and max-pooled to the same size.

Max pooling keeps every thin wall and every class cell visible at the coarser scale.

With ``prior=True`` (SAM over the map prior, ``sam_prior``) each stack also holds the prior's
potentials (`mjmultion.prior`) for the classes still to find, thermometer-coded so that the view stays
uint8 0/1: for the best remaining class's object potential and for the area potential, one channel
per level of `PRIOR_LEVELS` (1 where the potential reaches it), at the map's cells.

The action is a point a in [-1, 1]^2 of the local window (x to the right = +x in the world,
y up = +y), taken every 25 steps (`GoalDecoder`): the paper's parameterisation; the goal is that
cell (the local policy dilates it by SemExp's 10 cells).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from mjmultion.agents.base import GoalRequest, MapSnapshot
from mjmultion.mapping.semantic_map import NUM_CHANNELS

PRIOR_LEVELS = (0.25, 0.5, 0.75)  # thermometer code of a potential in the view
PRIOR_CHANNELS = 2 * len(PRIOR_LEVELS)  # (best remaining class's object potential, area) x levels


@dataclass(frozen=True)
class ViewConfig:
    size: int = 48  # cells per side of each stack (local: 25 cm cells; whole map: 75 cm)
    local_size: int = 240  # the local window (SemExp's), cells
    prior: bool = False  # the map prior's potentials in the view (sam_prior)

    def __post_init__(self):
        for name in ("size", "local_size"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
                raise ValueError(f"ViewConfig.{name} must be a positive integer, got {v!r}")
        if self.local_size % self.size:
            raise ValueError(f"ViewConfig.local_size ({self.local_size}) must be a multiple of size ({self.size})")

    @property
    def channels(self) -> int:
        return 2 * (NUM_CHANNELS + (PRIOR_CHANNELS if self.prior else 0))

    def to_dict(self) -> dict:
        return asdict(self)


def _max_pool(a: np.ndarray, f: int) -> np.ndarray:
    """Max over f x f blocks: rows first, then columns (15x faster than one max over both axes)."""
    c, h, w = a.shape
    rows = a.reshape(c, h // f, f, w).max(axis=2)
    return rows.reshape(c, h // f, w // f, f).max(axis=3)


def _window_origin(grid, pose, local_size: int) -> tuple[int, int]:
    """The top-left cell of the local window centred on the robot."""
    row, col = (int(v) for v in grid.to_cell(float(pose[0]), float(pose[1])))
    return row - local_size // 2, col - local_size // 2


def prior_channels(potentials: np.ndarray, remaining, factor: int) -> np.ndarray:
    """uint8 (PRIOR_CHANNELS, M, M) from the prior's (len(OUTPUTS), M / factor, M / factor) potentials:
    the best remaining class's object potential and the area potential, thermometer-coded."""
    from mjmultion.prior.features import OUTPUTS

    wanted = [OUTPUTS.index(c) for c in remaining if c in OUTPUTS]
    obj = potentials[wanted].max(axis=0) if wanted else np.zeros(potentials.shape[1:], np.float32)
    area = potentials[OUTPUTS.index("area")]
    coarse = np.stack([(p >= level) for p in (obj, area) for level in PRIOR_LEVELS]).astype(np.uint8)
    return coarse.repeat(factor, axis=1).repeat(factor, axis=2)


def policy_view(snapshot: MapSnapshot, pose, config: ViewConfig, extra: np.ndarray | None = None) -> np.ndarray:
    """uint8 (config.channels, size, size): the pooled local window centred on the robot, then the
    pooled whole map; ``extra``: the prior's channels (`prior_channels`), needed with config.prior."""
    channels, grid = snapshot.channels, snapshot.grid
    if config.prior != (extra is not None):
        raise ValueError("a view with the map prior needs its channels (prior_channels), and only it does")
    if extra is not None:
        channels = np.concatenate([channels, extra])
    c, m = channels.shape[0], grid.rows
    s, L = config.size, config.local_size
    r0, c0 = _window_origin(grid, pose, L)
    local = np.zeros((c, L, L), dtype=np.uint8)
    ra, rb, ca, cb = max(r0, 0), min(r0 + L, m), max(c0, 0), min(c0 + L, m)
    if ra < rb and ca < cb:
        local[:, ra - r0:rb - r0, ca - c0:cb - c0] = channels[:, ra:rb, ca:cb]
    f = math.ceil(m / s)
    padded = np.zeros((c, f * s, f * s), dtype=np.uint8)
    off = (f * s - m) // 2
    padded[:, off:off + m, off:off + m] = channels
    return np.concatenate([_max_pool(local, L // s), _max_pool(padded, f)])


class GoalDecoder:
    """Turns actions into goal masks (and a teacher's goal masks into actions); ``prior``: the map
    prior (`mjmultion.prior.net.Prior`) a view with config.prior is made with."""

    def __init__(self, config: ViewConfig, prior=None):
        if config.prior and prior is None:
            raise ValueError("a view with the map prior (sam_prior) needs the prior: load_prior(path)")
        self.config, self.prior = config, prior

    def view(self, request: GoalRequest) -> np.ndarray:
        """The policy's view of a request (`policy_view`)."""
        extra = None
        if self.config.prior:
            extra = prior_channels(self.prior(request.map.channels), request.remaining, self.prior.factor)
        return policy_view(request.map, request.pose, self.config, extra)

    def decode(self, action, request: GoalRequest) -> np.ndarray:
        """A bool goal mask on the map grid for an action of the policy: the one cell it points at."""
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (2,) or not np.isfinite(a).all() or (np.abs(a) > 1.0 + 1e-6).any():
            raise ValueError(f"an action is 2 finite numbers in [-1, 1], got {action!r}")
        a = np.clip(a, -1.0, 1.0)  # float32 rounding only, the rest was refused above
        L, m = self.config.local_size, request.map.grid.rows
        r0, c0 = _window_origin(request.map.grid, request.pose, L)
        col = int(np.clip(c0 + round((a[0] + 1) / 2 * (L - 1)), 0, m - 1))
        row = int(np.clip(r0 + round((a[1] + 1) / 2 * (L - 1)), 0, m - 1))
        goal = np.zeros(request.map.grid.shape, dtype=bool)
        goal[row, col] = True
        return goal

    def encode(self, goal: np.ndarray, request: GoalRequest) -> np.ndarray:
        """The action whose point is the goal cell nearest to the robot (a teacher's goal as an action;
        points beyond the window are brought to its edge)."""
        cells = np.argwhere(goal)
        if not len(cells):
            raise ValueError("an empty goal mask has no action")
        here = request.map.grid.to_cell(request.pose[0], request.pose[1])
        r, c = cells[int(np.argmin((cells[:, 0] - int(here[0])) ** 2 + (cells[:, 1] - int(here[1])) ** 2))]
        L = self.config.local_size
        r0, c0 = _window_origin(request.map.grid, request.pose, L)
        a = np.array([(c - c0) / (L - 1) * 2 - 1, (r - r0) / (L - 1) * 2 - 1])
        return np.clip(a, -1.0, 1.0).astype(np.float32)
