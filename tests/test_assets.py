"""Furniture assets: contract of the generated files, realism, determinism, errors."""

from __future__ import annotations

import json
import shutil

import mujoco
import numpy as np
import pytest

from mjmultion import assets as A
from mjmultion.catalog import CLASSES, GOAL_CLASSES, UnknownClassError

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
}
PLACEMENT = {"dining_table": "free", "chair": "free", "potted_plant": "corner",
             **{c: "surface" for c in ("book", "clock", "vase", "cup", "bottle")}}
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
            assert a.placement == PLACEMENT.get(c.name, "wall")
    raw = json.loads((A.ASSET_DIR / "index.json").read_text())
    assert raw["seed"] == 0 and [e["name"] for e in raw["assets"]] == NAMES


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
    assert 1 <= len(vis) <= 3 and 1 <= len(col) <= 8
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
            frame.attach_body(child.copy().body("root"), f"obj/{asset.cls}/{inst}/", "")
            count += len(child.geoms)
    m = spec.compile()  # its speed is tools/bench.py's compile_s, not asserted here
    assert m.ngeom == count and m.nbody == 1 + 2 * len(INDEX)
    assert m.geom("obj/chair/0/visual0").id >= 0 and m.body("obj/chair/1/root").id >= 0


# ---- realism ------------------------------------------------------------------------------
@pytest.mark.parametrize("name", NAMES)
def test_size_realistic(name):
    asset = INDEX[name]
    for axis, value, (lo, hi) in zip("xyz", asset.size, SIZE_RANGES[asset.cls], strict=True):
        assert lo <= value <= hi, f"{name}: s{axis} = {value} outside [{lo}, {hi}]"
    if asset.cls == "dining_table":
        assert 0.7 <= asset.surface_height <= 0.8
    elif asset.cls == "counter":
        assert 0.85 <= asset.surface_height <= 0.95
    else:
        assert asset.surface_height is None
    if asset.surface_height is not None:
        assert abs(asset.surface_height - asset.size[2]) < 0.01  # the top is the highest part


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


def test_other_seed_changes_style(tmp_path):
    a = {x.name: x.size for x in A.generate_assets(tmp_path, np.random.default_rng(1), seed=1)}
    assert set(a) == set(INDEX) and any(a[n] != INDEX[n].size for n in a)


# ---- bad input --------------------------------------------------------------------------------
def test_unknown_class():
    with pytest.raises(UnknownClassError):
        A.assets_for_class("unicorn")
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
