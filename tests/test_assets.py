"""Furniture assets and textures: contract of the generated files, realism, styles, determinism, errors."""

from __future__ import annotations

import json
import shutil

import cv2
import mujoco
import numpy as np
import pytest

from mjmultion import assets as A
from mjmultion import textures as T
from mjmultion.catalog import (
    CLASSES,
    GOAL_CLASSES,
    UnknownClassError,
    class_by_name,
    clutter_prefix,
    object_prefix,
    parse_object_name,
)

INDEX = A.load_index()
NAMES = sorted(INDEX)

# (sx depth, sy width, sz height) ranges in metres, per class.
SIZE_RANGES = {
    "chair": ((0.4, 0.9), (0.4, 0.9), (0.75, 1.1)),
    "couch": ((0.75, 1.0), (1.3, 2.4), (0.7, 1.0)),
    "potted_plant": ((0.25, 0.6), (0.25, 0.6), (0.7, 1.5)),
    "bed": ((1.8, 2.2), (0.85, 2.0), (0.5, 1.2)),
    "toilet": ((0.5, 0.8), (0.33, 0.5), (0.65, 0.9)),
    "tv": ((0.3, 0.6), (0.9, 1.5), (0.9, 1.4)),
    "dining_table": ((0.7, 1.1), (0.9, 1.8), (0.7, 0.8)),
    "oven": ((0.55, 0.7), (0.55, 0.65), (0.85, 0.95)),
    "sink": ((0.55, 0.7), (0.6, 1.0), (0.85, 1.25)),
    "refrigerator": ((0.6, 0.8), (0.6, 0.9), (1.6, 2.0)),
    "counter": ((0.55, 0.7), (0.8, 2.0), (0.85, 0.95)),
    "book": ((0.1, 0.25), (0.15, 0.3), (0.015, 0.08)),
    "clock": ((0.04, 0.15), (0.1, 0.35), (0.1, 0.35)),
    "vase": ((0.08, 0.25), (0.08, 0.25), (0.15, 0.45)),
    "cup": ((0.06, 0.1), (0.06, 0.13), (0.07, 0.13)),
    "bottle": ((0.05, 0.1), (0.05, 0.1), (0.2, 0.4)),
    # clutter kinds (label 0)
    "wardrobe": ((0.55, 0.65), (0.95, 1.85), (1.95, 2.25)),
    "dresser": ((0.4, 0.5), (0.85, 1.25), (0.78, 1.0)),
    "bookshelf": ((0.28, 0.4), (0.75, 1.05), (1.75, 2.05)),
    "desk": ((0.55, 0.7), (1.15, 1.45), (0.72, 0.78)),
    "side_table": ((0.35, 0.55), (0.35, 0.55), (0.48, 0.62)),
    "coffee_table": ((0.55, 0.65), (1.0, 1.2), (0.38, 0.46)),
    "floor_lamp": ((0.3, 0.4), (0.3, 0.4), (1.5, 1.7)),
    "table_lamp": ((0.2, 0.3), (0.2, 0.3), (0.4, 0.5)),
    "rug": ((1.4, 2.4), (1.4, 2.4), (0.008, 0.012)),
    "bathtub": ((0.7, 0.8), (1.55, 1.75), (0.5, 0.65)),
    "shower": ((0.85, 0.95), (0.85, 0.95), (1.95, 2.1)),
    "washing_machine": ((0.55, 0.65), (0.55, 0.65), (0.8, 0.9)),
    "shelf": ((0.28, 0.35), (0.8, 1.2), (1.2, 1.5)),
}
# per-asset ranges where variants of one class differ in kind
SIZE_BY_NAME = {
    "potted_plant_2": ((0.15, 0.25), (0.15, 0.25), (0.28, 0.42)),  # a small plant for shelves and tables
    "book_1": ((0.12, 0.25), (0.08, 0.25), (0.18, 0.3)),  # a standing row of books
    "cabinet_0": ((0.4, 0.5), (1.35, 1.85), (0.55, 0.8)),  # sideboard / tv stand
    "cabinet_1": ((0.3, 0.4), (0.55, 0.65), (1.7, 1.9)),  # tall bathroom / utility cabinet
}
PLACEMENT = {"dining_table": "free", "chair": "free", "potted_plant": "corner",
             **{c: "surface" for c in ("book", "clock", "vase", "cup", "bottle", "table_lamp")},
             **{c: "free" for c in ("side_table", "coffee_table")},
             "floor_lamp": "corner", "shower": "corner", "rug": "floor", "potted_plant_2": "surface"}
# assets with a usable flat top (surface_height), by class or by name
SURFACES = {"dining_table", "counter", "dresser", "bookshelf", "desk", "side_table", "coffee_table",
            "cabinet_0", "washing_machine", "shelf"}
SHELVED = {"bookshelf_0", "bookshelf_1", "shelf_0", "side_table_0"}
PRIMITIVES = {int(mujoco.mjtGeom.mjGEOM_BOX), int(mujoco.mjtGeom.mjGEOM_CYLINDER),
              int(mujoco.mjtGeom.mjGEOM_CAPSULE)}
TOL = 2e-3


def _geom_aabb(m: mujoco.MjModel, d: mujoco.MjData, g: int) -> tuple[np.ndarray, np.ndarray]:
    """World AABB of one compiled geom (mesh vertices, or the primitive's extents)."""
    rot, pos = d.geom_xmat[g].reshape(3, 3), d.geom_xpos[g]
    if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH:
        mid = m.geom_dataid[g]
        v = m.mesh_vert[m.mesh_vertadr[mid]:m.mesh_vertadr[mid] + m.mesh_vertnum[mid]] @ rot.T + pos
        return v.min(0), v.max(0)
    size = m.geom_size[g]
    half = {int(mujoco.mjtGeom.mjGEOM_BOX): size,
            int(mujoco.mjtGeom.mjGEOM_CYLINDER): np.array([size[0], size[0], size[1]]),
            int(mujoco.mjtGeom.mjGEOM_CAPSULE): np.array([size[0], size[0],
                                                          size[1] + size[0]])}[int(m.geom_type[g])]
    ext = np.abs(rot) @ half
    return pos - ext, pos + ext


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    out = tmp_path_factory.mktemp("furniture")
    A.generate_assets(out, np.random.default_rng(0), seed=0)
    return out


# ---- index and contract -----------------------------------------------------------------
def test_index_covers_catalogue():
    assert INDEX, "empty asset index"
    for c in CLASSES:
        variants = A.assets_for_class(c.name)
        assert variants, f"no asset for class {c.name}"
        assert [a.variant for a in variants] == list(range(len(variants)))
        if c.name in GOAL_CLASSES:
            assert len(variants) >= 2, f"goal class {c.name} needs >= 2 style variants"
        for a in variants:
            assert a.name == f"{c.name}_{a.variant}" and a.path == A.ASSET_DIR / f"{a.name}.xml"
            assert a.labelled
            assert a.placement == PLACEMENT.get(a.name, PLACEMENT.get(c.name, "wall"))
    raw = json.loads((A.ASSET_DIR / "index.json").read_text())
    assert raw["seed"] == 0 and [e["name"] for e in raw["assets"]] == NAMES


def test_clutter_kinds():
    assert {a.cls for a in INDEX.values() if not a.labelled} == set(A.CLUTTER_KINDS)
    assert {cls for cls, _, _ in A.BUILDERS} >= set(A.CLUTTER_KINDS)
    for kind in A.CLUTTER_KINDS:
        with pytest.raises(UnknownClassError):  # no kind shadows a catalogue class or alias
            class_by_name(kind)
        variants = A.assets_for_class(kind)
        assert [a.variant for a in variants] == list(range(len(variants)))
        for a in variants:
            assert a.name == f"{kind}_{a.variant}" and not a.labelled
            assert a.placement == PLACEMENT.get(a.name, PLACEMENT.get(kind, "wall"))
    for kind in ("wardrobe", "bookshelf", "side_table", "cabinet", "rug"):
        assert len(A.assets_for_class(kind)) >= 2, f"{kind} needs 2 variants"
    assert A.assets_for_class(" Wardrobe ") == A.assets_for_class("wardrobe")
    assert clutter_prefix("wardrobe", 2) == "clutter/wardrobe/2/"
    assert parse_object_name(clutter_prefix("wardrobe", 2) + "visual0") is None  # the renderer labels it 0
    with pytest.raises(ValueError):
        clutter_prefix("a/b", 0)


@pytest.mark.parametrize("name", NAMES)
def test_asset_compiles_and_follows_contract(name):
    asset = INDEX[name]
    m = mujoco.MjModel.from_xml_path(str(asset.path))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    assert m.nbody == 2 and m.body(1).name == "root"
    assert m.njnt == 0 and m.nlight == 0 and m.ncam == 0
    names = [m.geom(g).name for g in range(m.ngeom)]
    vis = [g for g, n in enumerate(names) if n.startswith("visual")]
    col = [g for g, n in enumerate(names) if n.startswith("col")]
    assert len(vis) + len(col) == m.ngeom
    assert 1 <= len(vis) <= 3 and (0 if asset.placement == "floor" else 1) <= len(col) <= 8
    assert [names[g] for g in vis] == [f"visual{i}" for i in range(len(vis))]
    assert [names[g] for g in col] == [f"col{i}" for i in range(len(col))]
    for g in vis:
        assert m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH and m.geom_group[g] == 1
        assert m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0 and m.geom_rgba[g][3] == 1.0
        assert m.mesh_facenum[m.geom_dataid[g]] <= 800
    for g in col:
        assert int(m.geom_type[g]) in PRIMITIVES and m.geom_group[g] == 3
        assert m.geom_contype[g] == 1 and m.geom_conaffinity[g] == 1

    # compiled geometry lies in the declared box, which the visual meshes fill tightly
    half = np.array(asset.size) / 2
    box_lo, box_hi = np.array([-half[0], -half[1], 0]), np.array([half[0], half[1], asset.size[2]])
    vis_lo, vis_hi = np.full(3, np.inf), np.full(3, -np.inf)
    for g in vis + col:
        lo, hi = _geom_aabb(m, d, g)
        assert np.all(lo >= box_lo - TOL) and np.all(hi <= box_hi + TOL), (names[g], lo, hi, asset.size)
        if g in vis:
            vis_lo, vis_hi = np.minimum(vis_lo, lo), np.maximum(vis_hi, hi)
    np.testing.assert_allclose(vis_lo, box_lo, atol=TOL)
    np.testing.assert_allclose(vis_hi, box_hi, atol=TOL)


def test_mjcf_has_no_meshdir_and_relative_mesh_files():
    for asset in INDEX.values():
        text = asset.path.read_text()
        assert "meshdir" not in text
        spec = A.load_spec(asset)
        assert [mesh.name for mesh in spec.meshes] == [f"visual{i}" for i in range(len(spec.meshes))]
        assert [mesh.file for mesh in spec.meshes] == [f"meshes/{asset.name}_visual{i}.obj"
                                                        for i in range(len(spec.meshes))]


def test_all_assets_attached_together_compile():
    spec = mujoco.MjSpec()
    spec.meshdir = str(A.ASSET_DIR)
    count, instances = 0, {}
    for k, asset in enumerate(INDEX.values()):
        child = A.load_spec(asset)
        for row in range(2):  # every asset twice, instances numbered per class like the scene builder
            inst = instances[asset.cls] = instances.get(asset.cls, -1) + 1
            frame = spec.worldbody.add_frame(pos=[3.0 * k, 3.0 * row, 0])
            prefix = object_prefix(asset.cls, inst) if asset.labelled else clutter_prefix(asset.cls, inst)
            frame.attach_body(child.copy().body("root"), prefix, "")
            count += len(child.geoms)
    m = spec.compile()  # its speed is tools/bench.py's compile_s, not asserted here
    assert m.ngeom == count and m.nbody == 1 + 2 * len(INDEX)
    assert m.geom("obj/chair/0/visual0").id >= 0 and m.body("obj/chair/1/root").id >= 0
    assert m.geom("clutter/wardrobe/1/col0").id >= 0


# ---- realism ------------------------------------------------------------------------------
@pytest.mark.parametrize("name", NAMES)
def test_size_realistic(name):
    asset = INDEX[name]
    ranges = SIZE_BY_NAME[name] if name in SIZE_BY_NAME else SIZE_RANGES[asset.cls]
    for axis, value, (lo, hi) in zip("xyz", asset.size, ranges, strict=True):
        assert lo <= value <= hi, f"{name}: s{axis} = {value} outside [{lo}, {hi}]"
    if asset.cls == "dining_table":
        assert 0.7 <= asset.surface_height <= 0.8
    elif asset.cls == "counter":
        assert 0.85 <= asset.surface_height <= 0.95
    elif asset.cls == "desk":
        assert 0.72 <= asset.surface_height <= 0.78
    has_surface = asset.cls in SURFACES or name in SURFACES
    assert (asset.surface_height is not None) == has_surface, name
    if asset.surface_height is not None:
        assert abs(asset.surface_height - asset.size[2]) < 0.01  # the top is the highest part


def _compiled(asset):
    m = mujoco.MjModel.from_xml_path(str(asset.path))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    vis = [g for g in range(m.ngeom) if m.geom(g).name.startswith("visual")]
    col = [g for g in range(m.ngeom) if m.geom(g).name.startswith("col")]
    return m, d, vis, col


def test_rugs_lie_flat_without_collision():
    rugs = A.assets_for_class("rug")
    assert {a.name for a in INDEX.values() if a.placement == "floor"} == {a.name for a in rugs}
    for rug in rugs:
        m, d, vis, col = _compiled(rug)
        assert not col, f"{rug.name}: the robot must drive over a rug"
        top = max(_geom_aabb(m, d, g)[1][2] for g in vis)
        assert 0.006 <= top < 0.012 and rug.size[2] < 0.012


@pytest.mark.parametrize("name", sorted(SHELVED))
def test_shelf_levels_are_open_and_free(name):
    asset = INDEX[name]
    assert asset.shelves, f"{name}: no shelf levels"
    m, d, vis, col = _compiled(asset)
    sx, sy, sz = asset.size
    for z, clearance in asset.shelves:
        assert 0 < z < sz and 0.15 <= clearance and z + clearance <= sz + 1e-4
        # the bay: in front of a thin back panel, between the side panels, up to the open front
        lo = np.array([-sx / 2 + 0.04, -sy / 2 + 0.04, z + 1e-3])
        hi = np.array([sx / 2, sy / 2 - 0.04, z + clearance - 1e-3])
        assert hi[0] - lo[0] >= 0.25, f"{name}: shelf at {z} is not 0.25 m deep"
        for g in col:
            glo, ghi = _geom_aabb(m, d, g)
            assert np.any(ghi <= lo) or np.any(glo >= hi), f"{name}: col geom {m.geom(g).name} in the bay at {z}"
        for g in vis:
            mid = m.geom_dataid[g]
            v = m.mesh_vert[m.mesh_vertadr[mid]:m.mesh_vertadr[mid] + m.mesh_vertnum[mid]] @ \
                d.geom_xmat[g].reshape(3, 3).T + d.geom_xpos[g]
            assert not np.any(np.all((v > lo) & (v < hi), axis=1)), f"{name}: visual mesh in the bay at {z}"
        # a board under the level (a collision box whose top is the level), so things stand on something
        tops = [_geom_aabb(m, d, g)[1][2] for g in col]
        assert any(abs(t - z) < 2e-3 for t in tops), f"{name}: no board at {z}"
    for other in INDEX.values():
        if other.name not in SHELVED:
            assert other.shelves == ()


# ---- material styles ----------------------------------------------------------------------
def test_palettes_valid():
    for family, options in A.MATERIAL_PALETTES.items():
        assert options, family
        for rgb in options:
            assert len(rgb) == 3 and all(0.0 <= v <= 1.0 for v in rgb), (family, rgb)


@pytest.mark.parametrize("name", NAMES)
def test_materials_listed_for_every_visual_geom(name):
    asset = INDEX[name]
    m, _, vis, _ = _compiled(asset)
    assert len(asset.materials) == len(vis) == len(asset.rgba)
    assert all(f in A.MATERIAL_PALETTES for f in asset.materials)
    np.testing.assert_allclose([m.geom_rgba[g] for g in vis], asset.rgba, atol=1e-6)


def test_style_colors_valid_deterministic_and_varied():
    draws = {}
    for seed in (0, 1):
        rng = np.random.default_rng(seed)
        draws[seed] = {name: A.style_colors(INDEX[name], rng) for name in NAMES}
    rng = np.random.default_rng(0)
    assert {name: A.style_colors(INDEX[name], rng) for name in NAMES} == draws[0]
    for name in NAMES:
        colours = draws[0][name]
        assert len(colours) == len(INDEX[name].materials)
        for c in colours:
            assert len(c) == 4 and c[3] == 1.0 and all(0.0 <= v <= 1.0 for v in c[:3])
    assert sum(draws[0][n] != draws[1][n] for n in NAMES) > len(NAMES) // 2
    # a sofa's cushions are shaded from its frame: they share one draw (same hue)
    for c in (np.asarray(A.style_colors(INDEX["couch_0"], np.random.default_rng(s))[:2])[:, :3] for s in range(5)):
        chroma = c / c.sum(1, keepdims=True)
        assert np.abs(chroma[0] - chroma[1]).max() < 0.03


# ---- determinism ----------------------------------------------------------------------------
def _files(root):
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_generation_is_deterministic_and_committed(generated, tmp_path):
    A.generate_assets(tmp_path, np.random.default_rng(0), seed=0)
    first, second = _files(generated), _files(tmp_path)
    assert first == second
    committed = _files(A.ASSET_DIR)
    assert set(committed) == set(first), "assets/furniture is stale: run tools/generate_assets.py"
    stale = [k for k in first if first[k] != committed[k]]
    assert not stale, f"assets/furniture is stale ({stale[:3]}...): run tools/generate_assets.py"


def test_textures_deterministic_committed_and_tileable(tmp_path):
    paths = T.generate_textures(tmp_path / "a", np.random.default_rng(0), seed=0)
    T.generate_textures(tmp_path / "b", np.random.default_rng(0), seed=0)
    first, second, committed = _files(tmp_path / "a"), _files(tmp_path / "b"), _files(T.TEXTURE_DIR)
    assert first == second
    assert committed == first, "assets/textures is stale: run tools/generate_assets.py"
    textures = T.load_textures()
    assert {"wood_0", "wood_1", "tiles_0", "tiles_1", "carpet_0", "plaster_0"} <= set(textures)
    assert [p.stem for p in paths] == list(textures)
    for t in textures.values():
        img = cv2.imread(str(t.path), cv2.IMREAD_UNCHANGED)
        assert img.shape == (t.size, t.size, 3) and t.size in (128, 256) and img.dtype == np.uint8
        assert np.array_equal(img[..., 0], img[..., 1]) and np.array_equal(img[..., 0], img[..., 2])  # neutral
        g = img[..., 0] / 255.0
        assert 0.75 <= g.mean() <= 0.95 and g.min() >= 0.5, (t.name, g.mean(), g.min())
        assert t.family in T.FAMILIES and 0.3 <= t.repeat <= 3.0
        for axis in (0, 1):  # the wrap-around step is no larger than a typical step inside
            inner = np.abs(np.diff(g, axis=axis)).mean()
            seam = np.abs(np.take(g, 0, axis=axis) - np.take(g, -1, axis=axis)).mean()
            assert seam <= 1.5 * inner + 1 / 255, (t.name, axis, seam, inner)


def test_other_seed_changes_style(tmp_path):
    a = {x.name: x.size for x in A.generate_assets(tmp_path, np.random.default_rng(1), seed=1)}
    assert set(a) == set(INDEX) and any(a[n] != INDEX[n].size for n in a)


# ---- bad input --------------------------------------------------------------------------------
def test_unknown_class():
    with pytest.raises(UnknownClassError, match="chair.*clutter kinds.*wardrobe"):
        A.assets_for_class("unicorn")
    with pytest.raises(UnknownClassError):
        A.assets_for_class("wardrobes")
    assert A.assets_for_class("sofa") == A.assets_for_class("couch")


def test_missing_and_corrupt_index(tmp_path):
    with pytest.raises(A.AssetError, match="index.json"):
        A.load_index(tmp_path)
    (tmp_path / "index.json").write_bytes(b"\x00\xff garbage \x93")
    with pytest.raises(A.AssetError, match="corrupt"):
        A.load_index(tmp_path)
    (tmp_path / "index.json").write_text('{"seed": 0, "assets": [{"name": "chair_0"}]}')
    with pytest.raises(A.AssetError, match="corrupt"):
        A.load_index(tmp_path)


def test_missing_and_corrupt_asset_files(generated, tmp_path):
    root = tmp_path / "furniture"
    shutil.copytree(generated, root)
    assets = A.load_index(root)
    assert set(assets) == set(INDEX) and assets["chair_0"].path == root / "chair_0.xml"
    assert isinstance(A.load_spec(assets["chair_0"]), mujoco.MjSpec)

    (root / "chair_0.xml").write_bytes(b"\x89PNG\x00\x13garbage")
    with pytest.raises(A.AssetError, match="chair_0.xml"):
        A.load_spec(assets["chair_0"])
    (root / "meshes" / "couch_0_visual0.obj").unlink()
    with pytest.raises(A.AssetError, match="couch_0_visual0.obj"):
        A.load_spec(assets["couch_0"])
    (root / "bed_1.xml").unlink()
    with pytest.raises(A.AssetError, match="missing"):
        A.load_spec(assets["bed_1"])
    with pytest.raises(A.AssetError, match="bed_1.xml"):
        A.load_index(root)
