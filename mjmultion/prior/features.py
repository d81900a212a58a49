"""What the map prior sees and predicts: the navigator's map pooled to 0.2 m cells, and the targets' names.

The prior works on coarse cells of ``FACTOR`` x ``FACTOR`` fine cells of the navigator's 5 cm map
(`mapping.semantic_map`): 0.2 m, so the default 680 x 680 map (34 m) becomes 170 x 170. Each input
channel (`INPUTS`) is the max over its block of one or more map channels: obstacles, explored, the
cells the robot stood on (past), each goal class, and "other" (any of the ten other classes). The
outputs (`OUTPUTS`) are PONI's potentials (Ramakrishnan et al. 2022): per goal class an object
potential, clip(1 - geodesic distance to its nearest instance / `POTENTIAL_RANGE`, 0, 1), and once
the area potential of a frontier cell, the unexplored navigable area behind it / `AREA_NORM`.
"""

from __future__ import annotations

import numpy as np

from mjmultion import catalog
from mjmultion.mapping.semantic_map import EXPLORED, NUM_CHANNELS, OBSTACLES, PAST, category_channel

FACTOR = 4  # fine (5 cm) cells per coarse (0.2 m) cell along each axis
INPUTS: tuple[str, ...] = ("obstacles", "explored", "past", *catalog.GOAL_CLASSES, "other")
OUTPUTS: tuple[str, ...] = (*catalog.GOAL_CLASSES, "area")
POTENTIAL_RANGE = 10.0  # m: PONI's object potential falls from 1 to 0 over 10 m of geodesic distance
AREA_NORM = 60.0  # m^2: PONI's area potential normaliser
CLASS_NAMES = tuple(c.name for c in catalog.CLASSES)  # the catalogue a prior file was made for

GOAL_CHANNELS = tuple(category_channel(catalog.class_id(c)) for c in catalog.GOAL_CLASSES)
OTHER_CHANNELS = tuple(category_channel(c.id) for c in catalog.CLASSES if c.name not in catalog.GOAL_CLASSES)


def coarse_size(m: int) -> int:
    """The coarse side S of an M x M map (M must be a multiple of FACTOR)."""
    if isinstance(m, bool) or not isinstance(m, (int, np.integer)) or m < FACTOR or m % FACTOR:
        raise ValueError(f"the map prior pools {FACTOR} x {FACTOR} blocks: the map's side must be a positive "
                         f"multiple of {FACTOR}, got {m!r}")
    return int(m) // FACTOR


def block_max(a: np.ndarray) -> np.ndarray:
    """Max over FACTOR x FACTOR blocks of the last two axes (..., M, M) -> (..., M/F, M/F)."""
    *lead, h, w = a.shape
    sh, sw = coarse_size(h), coarse_size(w)
    rows = a.reshape(*lead, sh, FACTOR, w)
    out = rows[..., 0, :]
    for i in range(1, FACTOR):  # elementwise maxima of strided views: 20x faster than max(axis=(-3, -1))
        out = np.maximum(out, rows[..., i, :])
    cols = out.reshape(*lead, sh, sw, FACTOR)
    out = cols[..., 0]
    for i in range(1, FACTOR):
        out = np.maximum(out, cols[..., i])
    return out


def block_any(a: np.ndarray) -> np.ndarray:
    """Whether any cell of each FACTOR x FACTOR block is true (bool)."""
    return block_max(np.asarray(a, dtype=bool))


def prior_input(channels: np.ndarray) -> np.ndarray:
    """The prior's input (len(INPUTS), M / FACTOR, M / FACTOR) float32 in {0, 1} from a navigator's map
    (NUM_CHANNELS, M, M), uint8 or float, `mapping.semantic_map` layout."""
    if not isinstance(channels, np.ndarray) or channels.ndim != 3 or channels.shape[0] != NUM_CHANNELS \
            or channels.shape[1] != channels.shape[2]:
        got = f"shape {channels.shape}" if isinstance(channels, np.ndarray) else type(channels).__name__
        raise ValueError(f"the map prior takes a navigator's map ({NUM_CHANNELS}, M, M), got {got}")
    coarse_size(channels.shape[1])
    pooled = block_max(channels) > 0
    pick = [OBSTACLES, EXPLORED, PAST, *GOAL_CHANNELS]
    out = np.empty((len(INPUTS), *pooled.shape[1:]), dtype=np.float32)
    out[:len(pick)] = pooled[pick]
    out[len(pick)] = pooled[list(OTHER_CHANNELS)].any(axis=0)
    return out
