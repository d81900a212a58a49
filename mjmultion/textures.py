"""Floor and wall textures: small tileable PNGs, generated and shipped under ``assets/textures/``.

Every texture is neutral grey (equal RGB channels, brightness mostly 0.75-0.95) so that
a room tints it with a material's rgba: MuJoCo multiplies the texture colour by the
material colour. Each tiles seamlessly (it is built from periodic patterns and noise
blurred with wrap-around), and ``index.json`` lists per texture its family and a
suggested physical repeat size in metres (e.g. `texrepeat` = room size / repeat).
Generation is deterministic: one child seed per texture is drawn from the generator
passed in, so adding a texture at the end leaves the others' bytes alone.
"""

from __future__ import annotations

import json
import os
import pathlib
from collections.abc import Callable
from dataclasses import dataclass

import cv2
import numpy as np

from mjmultion import paths

TEXTURE_DIR = paths.TEXTURES_DIR  # assets/textures of the repository or of the installed package
INDEX_NAME = "index.json"
FAMILIES = ("wood", "tiles", "carpet", "plaster", "marble")


@dataclass(frozen=True)
class Texture:
    name: str  # e.g. "wood_0"; the file is <name>.png
    family: str  # one of FAMILIES
    size: int  # square, pixels
    repeat: float  # suggested physical size of one tile of the texture, metres
    path: pathlib.Path  # absolute path of the PNG


# ---- periodic building blocks -----------------------------------------------------------
def _blur(img: np.ndarray, sx: float, sy: float) -> np.ndarray:
    """Gaussian blur with wrap-around borders, so a periodic image stays periodic."""
    n = img.shape[0]
    px, py = min(int(np.ceil(3 * sx)) + 1, 4 * n), min(int(np.ceil(3 * sy)) + 1, 4 * n)
    big = np.pad(img, ((py, py), (px, px)), mode="wrap")
    big = cv2.GaussianBlur(big, (0, 0), sigmaX=sx, sigmaY=sy, borderType=cv2.BORDER_REFLECT)
    return big[py:py + n, px:px + img.shape[1]]


def _noise(rng: np.random.Generator, n: int, sx: float, sy: float | None = None) -> np.ndarray:
    """Periodic noise of zero mean and unit standard deviation, correlated over (sx, sy) pixels."""
    field = _blur(rng.standard_normal((n, n)).astype(np.float32), sx, sx if sy is None else sy)
    return (field - field.mean()) / max(float(field.std()), 1e-6)


# ---- patterns (each returns brightness in 0..1, rows = y, columns = x) ------------------------
def _planks(rng: np.random.Generator, n: int, planks: int, joints: int) -> np.ndarray:
    """Floor boards along x: grain streaks, per-board shade, dark gaps and staggered end joints."""
    grain = 0.05 * _noise(rng, n, 24, 1.0) + 0.025 * _noise(rng, n, 6, 0.5)
    out = np.empty((n, n), np.float32)
    half = n / (2 * planks)  # boards centred on the seam, so the seam is inside a board
    rows = np.arange(n)
    band = (np.floor((rows + half) * planks / n).astype(int)) % planks
    cols = np.arange(n)
    for k in range(planks):
        r = rows[band == k]
        start = int(rng.integers(n))
        seg = ((cols - start) % n) * joints // n  # which board of this row each column belongs to
        shades = 1.0 + rng.uniform(-0.06, 0.06, joints)
        rolled = np.roll(grain, (int(rng.integers(n)), int(rng.integers(n))), axis=(0, 1))
        out[r] = (0.86 + rolled[r]) * shades[seg][None, :]
        for j in range(joints):
            out[r, (start + j * n // joints) % n] = 0.66
    edge = np.round(np.arange(planks) * n / planks - half).astype(int) % n  # first row of each board
    out[edge] = 0.6
    out[(edge - 1) % n] *= 0.85
    return out


def _tiles(rng: np.random.Generator, n: int, nx: int, ny: int, bond: bool, grout: int) -> np.ndarray:
    """Tiles nx by ny per texture (rows shifted by half a tile when `bond`), grout lines between."""
    cw, ch = n / nx, n / ny
    y, x = np.mgrid[0:n, 0:n].astype(np.float32) + 0.5
    row = np.floor(y / ch).astype(int) % ny
    xs = (x + np.where(bond & (row % 2 == 1), cw / 2, 0.0)) % n
    col = np.floor(xs / cw).astype(int) % nx
    shade = 1.0 + rng.uniform(-0.035, 0.035, (ny, nx))
    out = (0.89 + 0.012 * _noise(rng, n, 1.0) + 0.01 * _noise(rng, n, 8.0)) * shade[row, col]
    dx = np.minimum(xs % cw, cw - xs % cw)
    dy = np.minimum(y % ch, ch - y % ch)
    out[(dx < grout / 2) | (dy < grout / 2)] = 0.66
    return out


def _carpet(rng: np.random.Generator, n: int) -> np.ndarray:
    return 0.82 + 0.05 * _noise(rng, n, 0.6) + 0.02 * _noise(rng, n, 4.0)


def _plaster(rng: np.random.Generator, n: int) -> np.ndarray:
    return 0.9 + 0.015 * _noise(rng, n, 14.0) + 0.007 * _noise(rng, n, 1.0)


def _marble(rng: np.random.Generator, n: int) -> np.ndarray:
    """Soft veins: a periodic wave (integer frequencies) bent by periodic turbulence."""
    y, x = np.mgrid[0:n, 0:n].astype(np.float32) / n
    wave = np.sin(2 * np.pi * (x + 2 * y) + 0.9 * _noise(rng, n, 28.0) + 0.12 * _noise(rng, n, 5.0))
    veins = np.exp(-(wave / 0.25) ** 2)
    return 0.92 - 0.12 * veins + 0.015 * _noise(rng, n, 20.0) + 0.006 * _noise(rng, n, 1.0)


# name -> (family, size px, repeat m, pattern)
TEXTURES: dict[str, tuple[str, int, float, Callable[[np.random.Generator, int], np.ndarray]]] = {
    "wood_0": ("wood", 256, 1.0, lambda r, n: _planks(r, n, 5, 1)),  # 20 cm boards, 1 m long
    "wood_1": ("wood", 256, 1.0, lambda r, n: _planks(r, n, 10, 2)),  # 10 cm strips, 0.5 m long
    "tiles_0": ("tiles", 256, 1.2, lambda r, n: _tiles(r, n, 4, 4, False, 3)),  # 30 cm square tiles
    "tiles_1": ("tiles", 256, 0.6, lambda r, n: _tiles(r, n, 4, 8, True, 3)),  # 15 x 7.5 cm brick bond
    "carpet_0": ("carpet", 128, 0.5, _carpet),
    "plaster_0": ("plaster", 256, 2.0, _plaster),
    "marble_0": ("marble", 256, 1.0, _marble),
}


def _png(value: np.ndarray) -> bytes:
    grey = np.round(np.clip(value, 0.0, 1.0) * 255).astype(np.uint8)
    ok, buf = cv2.imencode(".png", np.dstack([grey] * 3), [cv2.IMWRITE_PNG_COMPRESSION, 9])
    if not ok:
        raise RuntimeError("cv2 could not encode a PNG")
    return buf.tobytes()


def _write(path: pathlib.Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.is_file() or path.read_bytes() != data:  # keep mtimes of unchanged files
        path.write_bytes(data)


def generate_textures(out_dir: pathlib.Path, rng: np.random.Generator, *,
                      seed: int | None = None) -> list[pathlib.Path]:
    """Write every texture of `TEXTURES` as ``<name>.png`` plus ``index.json`` into `out_dir`.

    Returns the PNG paths in `TEXTURES` order; `seed` is only recorded in the index.
    Stale PNGs of textures no longer generated are removed.
    """
    out_dir = pathlib.Path(out_dir).resolve()
    seeds = rng.integers(0, 2**32, size=len(TEXTURES))
    paths, entries = [], []
    for (name, (family, size, repeat, pattern)), s in zip(TEXTURES.items(), seeds):
        path = out_dir / f"{name}.png"
        _write(path, _png(pattern(np.random.default_rng(int(s)), size)))
        paths.append(path)
        entries.append({"name": name, "family": family, "file": path.name, "size": size, "repeat": repeat})
    for stale in out_dir.glob("*.png"):
        if stale not in paths:
            os.remove(stale)
    index = {"seed": seed, "textures": entries}
    _write(out_dir / INDEX_NAME, (json.dumps(index, indent=1, sort_keys=True) + "\n").encode("ascii"))
    return paths


def load_textures(root: pathlib.Path | None = None) -> dict[str, Texture]:
    """The textures listed in `root`/index.json (default `TEXTURE_DIR`) by name.

    Raises FileNotFoundError / ValueError naming the file when the index or a PNG is missing or corrupt.
    """
    root = TEXTURE_DIR if root is None else pathlib.Path(root).resolve()
    path = root / INDEX_NAME
    if not path.is_file():
        raise FileNotFoundError(f"{path}: texture index not found; generate it with tools/generate_assets.py")
    try:
        entries = json.loads(path.read_text("utf-8"))["textures"]
        out = {e["name"]: Texture(str(e["name"]), str(e["family"]), int(e["size"]), float(e["repeat"]),
                                  root / str(e["file"])) for e in entries}
    except (UnicodeDecodeError, ValueError, KeyError, TypeError) as exc:
        raise ValueError(f"{path}: corrupt texture index: {exc}") from exc
    for t in out.values():
        if t.family not in FAMILIES or not t.path.is_file():
            raise ValueError(f"{path}: texture {t.name!r} has family {t.family!r} or its file {t.path} is missing")
    return out
