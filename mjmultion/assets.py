"""Furniture assets: generation (MJCF + OBJ meshes + index) and loading.

`generate_assets` turns the part builders of `mjmultion.asset_shapes` into files
under ``assets/furniture/`` (see `tools/generate_assets.py`):

- ``<name>.xml`` per asset, name ``<class>_<variant>``: ``<body name="root">`` with
  up to three visual mesh geoms ``visual<i>`` (group 1, no contacts, one merged
  mesh per colour) and up to eight primitive collision geoms ``col<i>`` (group 3);
  meshes are referenced as ``meshes/<name>_visual<i>.obj`` with no ``meshdir``.
- ``meshes/<name>_visual<i>.obj`` written by a tiny deterministic OBJ writer.
- ``index.json``: name, class, variant, file, bounding-box size, placement and
  surface height of every asset.

Asset frame: origin at the centre of the footprint on the floor, front along +x,
bounding box x in [-sx/2, sx/2], y in [-sy/2, sy/2], z in [0, sz].
Generation is deterministic: one numpy Generator drives all style jitter.
"""

from __future__ import annotations

import json
import os
import pathlib
from dataclasses import dataclass

import mujoco
import numpy as np

from mjmultion import asset_shapes
from mjmultion.catalog import UnknownClassError, class_by_name

ASSET_DIR = pathlib.Path(__file__).resolve().parents[1] / "assets" / "furniture"
INDEX_NAME = "index.json"
MESH_SUBDIR = "meshes"
PLACEMENTS = ("wall", "free", "corner", "surface")
MAX_VISUAL, MAX_COLLISION, MAX_TRIANGLES = 3, 8, 800


class AssetError(RuntimeError):
    """A missing or corrupt asset or index file (the message names the path)."""


@dataclass(frozen=True)
class Asset:
    name: str  # "<class>_<variant>", e.g. "chair_0"
    cls: str  # catalogue class name
    variant: int
    path: pathlib.Path  # absolute path of the MJCF file
    size: tuple[float, float, float]  # bounding box (sx depth along +x front, sy width, sz height)
    placement: str  # "wall" | "free" | "corner" | "surface"
    surface_height: float | None  # height of a usable flat top, else None


# ---- loading ---------------------------------------------------------------------------
_INDEX_CACHE: dict[tuple, dict[str, Asset]] = {}


def _root(root) -> pathlib.Path:
    return ASSET_DIR if root is None else pathlib.Path(root).resolve()


def _parse_entry(entry, root: pathlib.Path, index_path: pathlib.Path) -> Asset:
    try:
        name, cls, variant, file = entry["name"], entry["class"], entry["variant"], entry["file"]
        size = tuple(float(v) for v in entry["size"])
        placement, surface = entry["placement"], entry["surface_height"]
        if len(size) != 3 or placement not in PLACEMENTS:
            raise ValueError(f"bad size {size} or placement {placement!r}")
        cls = class_by_name(cls).name
        asset = Asset(str(name), cls, int(variant), root / str(file), size, placement,
                      None if surface is None else float(surface))
    except (KeyError, TypeError, ValueError, UnknownClassError) as exc:
        raise AssetError(f"{index_path}: corrupt asset entry {entry!r}: {exc}") from exc
    return asset


def load_index(root: pathlib.Path | None = None) -> dict[str, Asset]:
    """All assets of `root` (default `ASSET_DIR`) by name.

    The parsed index is cached until index.json changes; that every listed MJCF file
    exists is checked on each call (a few stats).
    """
    root = _root(root)
    path = root / INDEX_NAME
    try:
        st = path.stat()
    except OSError as exc:
        raise AssetError(f"{path}: asset index not found ({exc.strerror}); "
                         "generate it with tools/generate_assets.py") from exc
    key = (str(root), st.st_mtime_ns, st.st_size)
    if key not in _INDEX_CACHE:
        try:
            data = json.loads(path.read_bytes().decode("utf-8"))
            entries = data["assets"]
            if not isinstance(entries, list):
                raise TypeError("'assets' is not a list")
        except (UnicodeDecodeError, ValueError, KeyError, TypeError) as exc:
            raise AssetError(f"{path}: corrupt asset index: {exc}") from exc
        assets = [_parse_entry(e, root, path) for e in entries]
        _INDEX_CACHE[key] = {a.name: a for a in sorted(assets, key=lambda a: a.name)}
    for asset in _INDEX_CACHE[key].values():
        if not asset.path.is_file():
            raise AssetError(f"{asset.path}: asset file listed in {path} is missing; "
                             "regenerate with tools/generate_assets.py")
    return dict(_INDEX_CACHE[key])


def assets_for_class(cls: str, root: pathlib.Path | None = None) -> list[Asset]:
    """The assets of one class (name or alias; UnknownClassError otherwise), by variant."""
    name = class_by_name(cls).name
    return sorted((a for a in load_index(root).values() if a.cls == name), key=lambda a: a.variant)


def load_spec(asset: Asset) -> mujoco.MjSpec:
    """The asset's MJCF as an MjSpec; AssetError naming the file if it or a mesh is unusable."""
    path = pathlib.Path(asset.path)
    if not path.is_file():
        raise AssetError(f"{path}: asset file of {asset.name!r} is missing")
    try:
        spec = mujoco.MjSpec.from_file(str(path))
    except Exception as exc:  # mujoco raises ValueError for parse errors, but be safe
        raise AssetError(f"{path}: cannot load asset MJCF of {asset.name!r}: {exc}") from exc
    if spec.body("root") is None:
        raise AssetError(f"{path}: asset MJCF has no body named 'root'")
    for mesh in spec.meshes:
        if not (path.parent / mesh.file).is_file():
            raise AssetError(f"{path}: mesh file {mesh.file!r} of {asset.name!r} is missing")
    return spec


# ---- writing ---------------------------------------------------------------------------
def _num(x: float) -> str:
    s = f"{float(x):.4f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def _vec(v) -> str:
    return " ".join(_num(x) for x in v)


def _obj_bytes(vertices: np.ndarray, faces: np.ndarray) -> bytes:
    lines = [f"v {x:.4f} {y:.4f} {z:.4f}" for x, y, z in vertices]
    lines += [f"f {a} {b} {c}" for a, b, c in faces + 1]
    return ("\n".join(lines) + "\n").encode("ascii")


@dataclass
class _Built:
    """A design moved into the asset frame: rounded mesh arrays, collisions, bbox size."""

    meshes: list[tuple[np.ndarray, np.ndarray]]
    rgba: list[tuple]
    cols: list[asset_shapes.Col]
    size: np.ndarray
    surface_height: float | None


def _build(name: str, design: asset_shapes.Design) -> _Built:
    """Merge each part into one mesh, recentre the bounding box, check the contract."""
    if not 1 <= len(design.parts) <= MAX_VISUAL or not 1 <= len(design.cols) <= MAX_COLLISION:
        raise ValueError(f"{name}: {len(design.parts)} visual parts / {len(design.cols)} collision geoms")
    merged = []
    for part in design.parts:
        verts, faces, offset = [], [], 0
        for m in part.meshes:
            verts.append(np.asarray(m.vertices, float))
            faces.append(np.asarray(m.faces, np.int64) + offset)
            offset += len(m.vertices)
        merged.append((np.vstack(verts), np.vstack(faces)))
    allv = np.vstack([v for v, _ in merged])
    lo, hi = allv.min(0), allv.max(0)
    shift = np.round([-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2]], 4)
    meshes = [(np.round(v + shift, 4) + 0.0, f) for v, f in merged]
    allv = np.vstack([v for v, _ in meshes])
    lo, hi = allv.min(0), allv.max(0)
    for _, f in meshes:
        if len(f) > MAX_TRIANGLES:
            raise ValueError(f"{name}: a visual mesh has {len(f)} triangles (max {MAX_TRIANGLES})")
    cols = []
    for c in design.cols:
        pos = np.round(np.asarray(c.pos, float) + shift, 4) + 0.0
        col = asset_shapes.Col(c.kind, tuple(pos), tuple(round(float(v), 4) for v in c.size))
        half = col.half_extents()
        if np.any(pos - half < lo - 3e-4) or np.any(pos + half > hi + 3e-4):
            raise ValueError(f"{name}: collision {col} leaves the bounding box {lo}..{hi}")
        cols.append(col)
    surface = None if design.surface_height is None else round(design.surface_height + shift[2], 4)
    return _Built(meshes, [p.rgba for p in design.parts], cols, np.round(hi - lo, 4), surface)


def _mjcf_text(name: str, built: _Built) -> str:
    out = [f'<mujoco model="{name}">', "  <asset>"]
    out += [f'    <mesh name="visual{i}" file="{MESH_SUBDIR}/{name}_visual{i}.obj"/>'
            for i in range(len(built.meshes))]
    out += ["  </asset>", "  <worldbody>", '    <body name="root">']
    out += [f'      <geom name="visual{i}" type="mesh" mesh="visual{i}" group="1" contype="0" '
            f'conaffinity="0" rgba="{_vec(rgba)}"/>' for i, rgba in enumerate(built.rgba)]
    out += [f'      <geom name="col{i}" type="{c.kind}" pos="{_vec(c.pos)}" size="{_vec(c.size)}" '
            f'group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>'
            for i, c in enumerate(built.cols)]
    out += ["    </body>", "  </worldbody>", "</mujoco>"]
    return "\n".join(out) + "\n"


def _write(path: pathlib.Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.is_file() or path.read_bytes() != data:  # keep mtimes of unchanged files
        path.write_bytes(data)


def generate_assets(out_dir: pathlib.Path, rng: np.random.Generator, *,
                    seed: int | None = None) -> list[Asset]:
    """Build every asset of `asset_shapes.BUILDERS` into `out_dir`; returns them sorted by name.

    `seed` is only recorded in index.json. Stale ``*.xml`` / ``meshes/*.obj`` files of
    assets no longer generated are removed, so the folder mirrors the builders exactly.
    """
    out_dir = pathlib.Path(out_dir).resolve()
    style = asset_shapes.Style(rng)
    assets, written = [], set()
    for cls, variant, builder in asset_shapes.BUILDERS:
        name = f"{class_by_name(cls).name}_{variant}"
        design = builder(style)
        built = _build(name, design)
        for i, (v, f) in enumerate(built.meshes):
            rel = f"{MESH_SUBDIR}/{name}_visual{i}.obj"
            _write(out_dir / rel, _obj_bytes(v, f))
            written.add(rel)
        _write(out_dir / f"{name}.xml", _mjcf_text(name, built).encode("ascii"))
        written.add(f"{name}.xml")
        assets.append(Asset(name, cls, variant, out_dir / f"{name}.xml",
                            tuple(float(x) for x in built.size), design.placement, built.surface_height))
    assets.sort(key=lambda a: a.name)
    for stale in [*out_dir.glob("*.xml"), *(out_dir / MESH_SUBDIR).glob("*.obj")]:
        if stale.relative_to(out_dir).as_posix() not in written:
            os.remove(stale)
    index = {"seed": seed, "assets": [
        {"name": a.name, "class": a.cls, "variant": a.variant, "file": a.path.name, "size": list(a.size),
         "placement": a.placement, "surface_height": a.surface_height} for a in assets]}
    _write(out_dir / INDEX_NAME, (json.dumps(index, indent=1, sort_keys=True) + "\n").encode("ascii"))
    return assets


def triangle_counts(asset: Asset) -> list[int]:
    """Triangles of each visual mesh of a generated asset (read back from its OBJ files)."""
    folder = asset.path.parent / MESH_SUBDIR
    return [sum(1 for line in p.read_text().splitlines() if line.startswith("f "))
            for p in sorted(folder.glob(f"{asset.name}_visual*.obj"))]
