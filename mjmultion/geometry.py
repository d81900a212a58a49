"""Conventions every module shares: world frame, angles and 5 cm grids.

World frame: metres, x and y on the floor, z up; yaw in radians, counter-clockwise
from +x, wrapped to (-pi, pi]. A grid cell (row, col) covers
x = x0 + (col + 0.5) * res, y = y0 + (row + 0.5) * res, with (x0, y0) its origin.
Arrays never flip rows; pictures may (and say so).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

CELL = 0.05  # metres per grid cell (SemExp's map resolution)


def wrap_angle(a):
    """Wrap radians to (-pi, pi]."""
    w = np.mod(np.asarray(a, dtype=np.float64) + np.pi, 2.0 * np.pi) - np.pi
    w = np.where(w == -np.pi, np.pi, w)
    return float(w) if np.ndim(w) == 0 else w


@dataclass(frozen=True)
class GridSpec:
    """A rectangular grid of square cells: origin (x0, y0) and shape (rows, cols)."""

    x0: float
    y0: float
    rows: int
    cols: int
    res: float = CELL

    @classmethod
    def covering(cls, bounds, res: float = CELL, margin: float = 0.0) -> GridSpec:
        """The grid whose cells cover bounds [xmin, ymin, xmax, ymax] plus a margin."""
        xmin, ymin, xmax, ymax = (float(b) for b in bounds)
        x0, y0 = xmin - margin, ymin - margin
        cols = int(np.ceil((xmax + margin - x0) / res - 1e-9))
        rows = int(np.ceil((ymax + margin - y0) / res - 1e-9))
        return cls(round(x0, 6), round(y0, 6), rows, cols, res)

    @property
    def shape(self) -> tuple[int, int]:
        return (self.rows, self.cols)

    def to_cell(self, x, y):
        """(row, col) integer cell indices of world points (not bounds-checked)."""
        col = np.floor((np.asarray(x) - self.x0) / self.res).astype(np.int64)
        row = np.floor((np.asarray(y) - self.y0) / self.res).astype(np.int64)
        return row, col

    def to_world(self, row, col):
        """(x, y) of cell centres."""
        x = self.x0 + (np.asarray(col) + 0.5) * self.res
        y = self.y0 + (np.asarray(row) + 0.5) * self.res
        return x, y

    def contains(self, row, col) -> np.ndarray:
        row, col = np.asarray(row), np.asarray(col)
        return (row >= 0) & (row < self.rows) & (col >= 0) & (col < self.cols)

    def to_dict(self) -> dict:
        return {"x0": self.x0, "y0": self.y0, "rows": self.rows, "cols": self.cols, "res": self.res}


def footprint_extent(size, yaw: float) -> tuple[float, float]:
    """World-axis extents (dx, dy) of an object footprint of size (sx, sy) turned by yaw."""
    c, s = abs(np.cos(yaw)), abs(np.sin(yaw))
    sx, sy = float(size[0]), float(size[1])
    return sx * c + sy * s, sx * s + sy * c


def footprint_corners(position, size, yaw: float) -> np.ndarray:
    """(4, 2) corners of the rotated footprint rectangle of an object, CCW."""
    hx, hy = float(size[0]) / 2.0, float(size[1]) / 2.0
    local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    c, s = np.cos(yaw), np.sin(yaw)
    rot = np.array([[c, -s], [s, c]])
    return local @ rot.T + np.asarray(position[:2], dtype=np.float64)
