"""Furniture assets: generation (MJCF + OBJ meshes + index) and loading.

`generate_assets` turns the part builders of `mjmultion.asset_shapes` into files
under ``assets/furniture/`` (see `tools/generate_assets.py`):

- ``<name>.xml`` per asset, name ``<class>_<variant>``: ``<body name="root">`` with
  up to three visual mesh geoms ``visual<i>`` (group 1, no contacts, one merged
  mesh per material) and up to eight primitive collision geoms ``col<i>`` (group 3;
  none for rugs, placement "floor"); meshes are referenced as
  ``meshes/<name>_visual<i>.obj`` with no ``meshdir``.
- ``meshes/<name>_visual<i>.obj`` written by a tiny deterministic OBJ writer.
- ``index.json``: name, class, variant, file, bounding-box size, placement, surface
  height, open shelf levels, and the material family and default rgba of each
  visual geom, of every asset.

Classes are the catalogue's 16 (labelled with their ids) and the `CLUTTER_KINDS`,
furniture outside the catalogue that the renderer labels 0, as SemExp does; their
geoms are named ``clutter/<kind>/<i>/<part>`` (`catalog.clutter_prefix`).
`style_colors` redraws an asset's colours from `MATERIAL_PALETTES`, so one asset
appears in several styles across and within apartments.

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

from mjmultion import asset_clutter, asset_shapes, paths
from mjmultion.catalog import CLASSES, UnknownClassError, class_by_name

ASSET_DIR = paths.FURNITURE_DIR  # assets/furniture of the repository or of the installed package
INDEX_NAME = "index.json"
MESH_SUBDIR = "meshes"
# "floor": lies flat on the floor and has no collision geoms (rugs: the robot drives over them)
PLACEMENTS = ("wall", "free", "corner", "surface", "floor")
MAX_VISUAL, MAX_COLLISION, MAX_TRIANGLES = 3, 8, 800
# Generation order: the catalogue's builders first, so that new kinds leave their bytes alone.
BUILDERS = asset_shapes.BUILDERS + asset_clutter.BUILDERS

# Furniture outside the catalogue (label 0, as SemExp labels what it does not know).
CLUTTER_KINDS: tuple[str, ...] = ("wardrobe", "dresser", "bookshelf", "desk", "side_table", "coffee_table",
                                  "cabinet", "floor_lamp", "table_lamp", "rug", "bathtub", "shower",
                                  "washing_machine", "shelf")

RGB = tuple[float, float, float]
# Linear RGB options per material family (the builders' defaults are among them).
MATERIAL_PALETTES: dict[str, tuple[RGB, ...]] = {
    "wood": ((0.55, 0.37, 0.22), (0.33, 0.22, 0.14), (0.76, 0.60, 0.42), (0.64, 0.47, 0.30),
             (0.45, 0.28, 0.17), (0.82, 0.70, 0.55)),
    "paint": ((0.90, 0.90, 0.88), (0.93, 0.91, 0.85), (0.62, 0.64, 0.65), (0.30, 0.33, 0.36),
              (0.55, 0.62, 0.52), (0.20, 0.27, 0.40), (0.78, 0.72, 0.62)),
    "fabric": ((0.45, 0.47, 0.50), (0.25, 0.33, 0.48), (0.70, 0.64, 0.55), (0.30, 0.42, 0.32),
               (0.55, 0.24, 0.20), (0.62, 0.55, 0.45), (0.35, 0.35, 0.37), (0.60, 0.50, 0.25)),
    "leather": ((0.55, 0.33, 0.18), (0.30, 0.17, 0.10), (0.08, 0.07, 0.07), (0.40, 0.12, 0.10),
                (0.72, 0.58, 0.42), (0.15, 0.20, 0.32), (0.6, 0.1, 0.1), (0.15, 0.35, 0.2)),
    "linen": ((0.93, 0.92, 0.89), (0.95, 0.94, 0.92), (0.86, 0.84, 0.80), (0.80, 0.82, 0.85),
              (0.88, 0.84, 0.76)),
    "metal": ((0.82, 0.83, 0.85), (0.72, 0.73, 0.75), (0.70, 0.55, 0.30), (0.08, 0.08, 0.09),
              (0.30, 0.30, 0.32)),
    "plastic": ((0.06, 0.06, 0.07), (0.22, 0.22, 0.24), (0.88, 0.88, 0.87), (0.55, 0.56, 0.58)),
    "ceramic": ((0.20, 0.35, 0.60), (0.85, 0.82, 0.75), (0.60, 0.25, 0.20), (0.70, 0.38, 0.24),
                (0.30, 0.45, 0.38), (0.92, 0.92, 0.90), (0.18, 0.18, 0.20)),
    "porcelain": ((0.95, 0.95, 0.94), (0.93, 0.92, 0.88), (0.90, 0.91, 0.92)),
    "appliance": ((0.72, 0.73, 0.75), (0.90, 0.90, 0.88), (0.12, 0.12, 0.13), (0.85, 0.83, 0.78)),
    "glass": ((0.72, 0.80, 0.85), (0.75, 0.82, 0.80), (0.80, 0.82, 0.85)),
    "tinted_glass": ((0.15, 0.40, 0.20), (0.40, 0.22, 0.08), (0.75, 0.80, 0.82), (0.15, 0.25, 0.45)),
    "stone": ((0.58, 0.57, 0.55), (0.20, 0.20, 0.21), (0.85, 0.84, 0.80), (0.70, 0.66, 0.60),
              (0.40, 0.38, 0.36)),
    "paper": ((0.94, 0.91, 0.82), (0.96, 0.95, 0.92), (0.90, 0.86, 0.76)),
    "foliage": ((0.22, 0.45, 0.18), (0.17, 0.36, 0.16), (0.30, 0.50, 0.22), (0.20, 0.40, 0.28)),
    "screen": ((0.10, 0.11, 0.15), (0.07, 0.08, 0.10)),
    "liquid": ((0.25, 0.14, 0.07), (0.35, 0.20, 0.10), (0.18, 0.10, 0.05)),
}


class AssetError(RuntimeError):
    """A missing or corrupt asset or index file (the message names the path)."""


@dataclass(frozen=True)
class Asset:
    name: str  # "<class>_<variant>", e.g. "chair_0", "wardrobe_1"
    cls: str  # catalogue class name, or a clutter kind of `CLUTTER_KINDS`
    variant: int
    path: pathlib.Path  # absolute path of the MJCF file
    size: tuple[float, float, float]  # bounding box (sx depth along +x front, sy width, sz height)
    placement: str  # "wall" | "free" | "corner" | "surface" | "floor"
    surface_height: float | None  # height of a usable flat top, else None
    materials: tuple[str, ...] = ()  # material family of visual0, visual1, ... (MATERIAL_PALETTES keys)
    rgba: tuple[tuple[float, float, float, float], ...] = ()  # default rgba of each visual geom
    shelves: tuple[tuple[float, float], ...] = ()  # open shelf levels: (z of the board top, free height above)

    @property
    def labelled(self) -> bool:
        """True for catalogue classes (labelled with their id), False for clutter (label 0)."""
        return self.cls not in CLUTTER_KINDS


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
        cls = kind_name(cls)
        materials = tuple(str(m) for m in entry["materials"])
        rgba = tuple(tuple(float(v) for v in c) for c in entry["rgba"])
        shelves = tuple((float(z), float(c)) for z, c in entry["shelves"])
        if len(materials) != len(rgba) or any(m not in MATERIAL_PALETTES for m in materials) \
                or any(len(c) != 4 for c in rgba):
            raise ValueError(f"bad materials {materials} or rgba {rgba}")
        asset = Asset(str(name), cls, int(variant), root / str(file), size, placement,
                      None if surface is None else float(surface), materials, rgba, shelves)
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


def kind_name(name: str) -> str:
    """Canonical name of a catalogue class (aliases such as 'sofa' accepted) or a clutter kind.

    UnknownClassError naming the known classes and clutter kinds otherwise.
    """
    key = str(name).strip().lower()
    if key in CLUTTER_KINDS:
        return key
    try:
        return class_by_name(key).name
    except UnknownClassError:
        raise UnknownClassError(
            f"unknown object class or clutter kind {name!r}; known classes: "
            f"{', '.join(c.name for c in CLASSES)}; clutter kinds: {', '.join(CLUTTER_KINDS)}") from None


def assets_for_class(cls: str, root: pathlib.Path | None = None) -> list[Asset]:
    """The assets of one class or clutter kind (UnknownClassError otherwise), by variant."""
    name = kind_name(cls)
    return sorted((a for a in load_index(root).values() if a.cls == name), key=lambda a: a.variant)


# ---- styles ----------------------------------------------------------------------------
def _chroma(rgb: np.ndarray) -> np.ndarray:
    return rgb / max(float(rgb.sum()), 1e-6)


def style_colors(asset: Asset, rng: np.random.Generator) -> list[tuple[float, float, float, float]]:
    """One rgba per visual geom of `asset`, drawn from its families' palettes with a small jitter.

    Parts of one family whose default colours differ only in brightness (sofa cushions
    shaded from the frame) share one draw and keep their brightness ratio; parts of one
    family in different colours (a rug's border, a row of books) draw independently.
    Deterministic for the generator's state; the asset's files keep their default rgba.
    """
    out, drawn = [], {}  # family -> (drawn rgb, default rgb of the part that drew it)
    for family, default in zip(asset.materials, asset.rgba):
        base = np.asarray(default[:3], float)
        shared = drawn.get(family)
        if shared is not None and np.abs(_chroma(base) - _chroma(shared[1])).max() < 0.03:
            ratio = np.clip(base.sum() / max(float(shared[1].sum()), 1e-6), 0.7, 1.4)
            rgb = shared[0] * ratio
        else:
            options = MATERIAL_PALETTES[family]
            rgb = np.asarray(options[int(rng.integers(len(options)))], float)
            drawn.setdefault(family, (rgb, base))
        rgb = rgb * (1.0 + rng.uniform(-0.06, 0.06) + rng.uniform(-0.015, 0.015, 3))
        out.append((*(round(float(v), 3) for v in np.clip(rgb, 0.0, 1.0)), 1.0))
    return out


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
    shelves: list[tuple[float, float]]


def _build(name: str, design: asset_shapes.Design) -> _Built:
    """Merge each part into one mesh, recentre the bounding box, check the contract."""
    min_cols = 0 if design.placement == "floor" else 1
    if not 1 <= len(design.parts) <= MAX_VISUAL or not min_cols <= len(design.cols) <= MAX_COLLISION:
        raise ValueError(f"{name}: {len(design.parts)} visual parts / {len(design.cols)} collision geoms")
    if design.placement not in PLACEMENTS:
        raise ValueError(f"{name}: placement {design.placement!r} is not one of {PLACEMENTS}")
    for part in design.parts:
        if part.material not in MATERIAL_PALETTES:
            raise ValueError(f"{name}: material {part.material!r} is not one of {sorted(MATERIAL_PALETTES)}")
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
    shelves = [(round(float(z + shift[2]), 4), round(float(c), 4)) for z, c in design.shelves]
    for z, c in shelves:
        if not (lo[2] < z and c > 0 and z + c <= hi[2] + 1e-4):
            raise ValueError(f"{name}: shelf level {z} with clearance {c} leaves the bounding box")
    return _Built(meshes, [p.rgba for p in design.parts], cols, np.round(hi - lo, 4), surface, shelves)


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
    """Build every asset of `BUILDERS` into `out_dir`; returns them sorted by name.

    `seed` is only recorded in index.json. Stale ``*.xml`` / ``meshes/*.obj`` files of
    assets no longer generated are removed, so the folder mirrors the builders exactly.
    """
    out_dir = pathlib.Path(out_dir).resolve()
    style = asset_shapes.Style(rng)
    assets, written = [], set()
    for cls, variant, builder in BUILDERS:
        cls = kind_name(cls)
        name = f"{cls}_{variant}"
        design = builder(style)
        built = _build(name, design)
        for i, (v, f) in enumerate(built.meshes):
            rel = f"{MESH_SUBDIR}/{name}_visual{i}.obj"
            _write(out_dir / rel, _obj_bytes(v, f))
            written.add(rel)
        _write(out_dir / f"{name}.xml", _mjcf_text(name, built).encode("ascii"))
        written.add(f"{name}.xml")
        assets.append(Asset(name, cls, variant, out_dir / f"{name}.xml",
                            tuple(float(x) for x in built.size), design.placement, built.surface_height,
                            tuple(p.material for p in design.parts), tuple(tuple(c) for c in built.rgba),
                            tuple(built.shelves)))
    assets.sort(key=lambda a: a.name)
    for stale in [*out_dir.glob("*.xml"), *(out_dir / MESH_SUBDIR).glob("*.obj")]:
        if stale.relative_to(out_dir).as_posix() not in written:
            os.remove(stale)
    index = {"seed": seed, "assets": [
        {"name": a.name, "class": a.cls, "variant": a.variant, "file": a.path.name, "size": list(a.size),
         "placement": a.placement, "surface_height": a.surface_height, "materials": list(a.materials),
         "rgba": [list(c) for c in a.rgba], "shelves": [list(z) for z in a.shelves]} for a in assets]}
    _write(out_dir / INDEX_NAME, (json.dumps(index, indent=1, sort_keys=True) + "\n").encode("ascii"))
    return assets


def triangle_counts(asset: Asset) -> list[int]:
    """Triangles of each visual mesh of a generated asset (read back from its OBJ files)."""
    folder = asset.path.parent / MESH_SUBDIR
    return [sum(1 for line in p.read_text().splitlines() if line.startswith("f "))
            for p in sorted(folder.glob(f"{asset.name}_visual*.obj"))]
