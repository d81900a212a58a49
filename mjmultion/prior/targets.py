"""What the map prior learns to predict, from a home's ground truth on the navigator's map grid.

Targets are PONI's (Ramakrishnan et al. 2022), on the prior's coarse cells (`features.FACTOR`):

- object potential of goal class c: clip(1 - d / `POTENTIAL_RANGE`, 0, 1) with d the geodesic
  distance (m) from a navigable cell to the class's nearest success region
  (`task.geodesics.Geodesics.class_field`), the block's value the max over its navigable fine
  cells; a class absent from the home is 0 everywhere (a valid target: "nothing here");
- area potential of a frontier cell (`frontier`: explored, free of obstacles, 4-next to an
  unexplored cell, all on the coarse input): the area (m^2, counted in fine navigable cells) of the
  4-connected components of unexplored navigable space that touch it, components taken on the
  coarse grid (a block is unexplored navigable where it holds a navigable fine cell and no explored
  one), / `AREA_NORM`, clipped to 1; 0 at every other cell.

The loss masks (`loss_masks`): object potentials on coarse navigable cells not explored in the
input, and on navigable frontier cells; the area potential on frontier cells.

The navigator's map grid (`mapping.SemanticMap.reset`) lies on the same 5 cm lattice as the
navigable grid, so the truth is carried over by a whole-cell offset (`TruthOnGrid`).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from mjmultion import catalog
from mjmultion.geometry import GridSpec
from mjmultion.prior.features import AREA_NORM, INPUTS, POTENTIAL_RANGE, block_any, block_max

EXPLORED_IN, OBSTACLES_IN = INPUTS.index("explored"), INPUTS.index("obstacles")
_FOUR = ndimage.generate_binary_structure(2, 1)


class TruthOnGrid:
    """A home's geodesics (`task.geodesics.Geodesics`) read on another grid of the same lattice and cell
    size (the navigator's map grid): fine navigable cells and the object potentials on it."""

    def __init__(self, geo, grid: GridSpec):
        if abs(geo.grid.res - grid.res) > 1e-9:
            raise ValueError(f"the map's cells ({grid.res} m) are not the navigable grid's ({geo.grid.res} m)")
        x, _ = grid.to_world(0, np.arange(grid.cols))
        _, y = grid.to_world(np.arange(grid.rows), 0)
        rows, cols = geo.grid.to_cell(np.full(grid.rows, x[0]), y)[0], geo.grid.to_cell(x, np.full(grid.cols, y[0]))[1]
        self._rows, self._cols = np.clip(rows, 0, geo.grid.rows - 1), np.clip(cols, 0, geo.grid.cols - 1)
        self._valid = ((rows >= 0) & (rows < geo.grid.rows))[:, None] & ((cols >= 0) & (cols < geo.grid.cols))[None]
        self.geo, self.grid = geo, grid
        self.navigable = self.on_grid(geo.navigable) & self._valid  # bool (M, M)

    def on_grid(self, a: np.ndarray) -> np.ndarray:
        """An array of the navigable grid read on the map grid (cells off the navigable grid: its edge's)."""
        return a[np.ix_(self._rows, self._cols)]

    def object_potentials(self) -> np.ndarray:
        """(len(GOAL_CLASSES), S, S) float32 in [0, 1]: each goal class's potential (module docstring)."""
        present = set(self.geo.classes())
        out = []
        for cls in catalog.GOAL_CLASSES:
            if cls not in present:
                out.append(np.zeros(self.navigable.shape, np.float32))
                continue
            d = self.on_grid(self.geo.class_field(cls))
            pot = np.clip(1.0 - d / POTENTIAL_RANGE, 0.0, 1.0)  # inf (unreachable) -> 0
            out.append(np.where(self.navigable, pot, 0.0).astype(np.float32))
        return block_max(np.stack(out))


def frontier(inputs: np.ndarray) -> np.ndarray:
    """bool (S, S): explored coarse cells free of obstacles with an unexplored 4-neighbour (inside the map)."""
    explored = inputs[EXPLORED_IN] > 0
    free = explored & ~(inputs[OBSTACLES_IN] > 0)
    unknown = ~explored
    near = np.zeros_like(unknown)
    near[1:] |= unknown[:-1]
    near[:-1] |= unknown[1:]
    near[:, 1:] |= unknown[:, :-1]
    near[:, :-1] |= unknown[:, 1:]
    return free & near


def area_potential(inputs: np.ndarray, navigable: np.ndarray, res: float) -> np.ndarray:
    """(S, S) float32 in [0, 1]: each frontier cell's unexplored navigable area behind it / AREA_NORM
    (navigable: the fine (M, M) navigable cells; res: their size in m)."""
    fine_count = _block_sum(navigable)
    unexplored = (fine_count > 0) & ~(inputs[EXPLORED_IN] > 0)
    labels, n = ndimage.label(unexplored, structure=_FOUR)
    out = np.zeros(unexplored.shape, np.float32)
    if n == 0:
        return out
    area = np.bincount(labels.ravel(), weights=fine_count.ravel(), minlength=n + 1) * res * res
    area[0] = 0.0
    front = frontier(inputs)
    rows, cols = np.nonzero(front)
    s = labels.shape
    neighbours = []
    for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
        r, c = rows + dr, cols + dc
        ok = (r >= 0) & (r < s[0]) & (c >= 0) & (c < s[1])
        neighbours.append(np.where(ok, labels[np.clip(r, 0, s[0] - 1), np.clip(c, 0, s[1] - 1)], 0))
    nb = np.stack(neighbours, axis=1)  # (F, 4) component labels, 0 = none
    nb.sort(axis=1)
    distinct = np.concatenate([nb[:, :1], np.where(nb[:, 1:] != nb[:, :-1], nb[:, 1:], 0)], axis=1)
    out[rows, cols] = np.minimum(area[distinct].sum(axis=1) / AREA_NORM, 1.0)
    return out


def _block_sum(mask: np.ndarray) -> np.ndarray:
    from mjmultion.prior.features import FACTOR, coarse_size

    h, w = mask.shape
    return mask.reshape(coarse_size(h), FACTOR, coarse_size(w), FACTOR).sum(axis=(1, 3))


def loss_masks(inputs: np.ndarray, navigable: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(object mask, area mask), bool (S, S) each (module docstring); navigable: fine (M, M)."""
    nav = block_any(navigable)
    front = frontier(inputs)
    return nav & (~(inputs[EXPLORED_IN] > 0) | front), front
