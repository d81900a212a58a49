"""Procedural apartments: shipped scenes load, match their JSON, are valid and reproducible."""

from __future__ import annotations

import json
import re

import mujoco
import numpy as np
import pytest

from mjmultion import catalog
from mjmultion.geometry import footprint_corners
from mjmultion.scene import navgrid
from mjmultion.scene.floorplan import DOOR_WIDTH, WALL_HEIGHT
from mjmultion.scene.generate import SceneGenerationError, generate_scene, write_scene
from mjmultion.scene.scene import SCENES_DIR, SceneError, list_scenes, load_scene

MANIFEST = json.loads((SCENES_DIR / "manifest.json").read_text())
ALL = [(s, n) for s in ("train", "test") for n in list_scenes(s)]


def test_shipped_splits_are_complete():
    assert len(list_scenes("train")) == 25
    assert len(list_scenes("test")) == 5
    for split in ("train", "test"):
        assert list_scenes(split) == sorted(MANIFEST[split]["names"])
        for name in list_scenes(split):
            for ext in (".json", ".png"):
                assert (SCENES_DIR / split / f"{name}{ext}").is_file()


@pytest.mark.parametrize("split,name", ALL)
def test_scene_compiles_and_matches_json(split, name):
    scene = load_scene(name, split)
    model = scene.compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    bodies = {model.body(i).name for i in range(model.nbody)}
    object_bodies = {b for b in bodies if catalog.parse_object_name(b)}
    assert object_bodies == {o["body"] for o in scene.objects}
    for obj in scene.objects:
        cid, inst = catalog.parse_object_name(obj["body"])
        assert (catalog.class_name(cid), inst) == (obj["class"], obj["instance"])
        np.testing.assert_allclose(data.body(obj["body"]).xpos, obj["position"], atol=1e-4)
    # every geom is named; object geoms parse to their body's class and instance
    for i in range(model.ngeom):
        gname = model.geom(i).name
        assert gname.startswith(("obj/", "struct/")), gname
        if gname.startswith("obj/"):
            assert catalog.parse_object_name(gname) == catalog.parse_object_name(model.body(model.geom_bodyid[i]).name)
    assert model.vis.quality.shadowsize == 0
    xmin, ymin, xmax, ymax = scene.bounds
    assert 3 <= len(scene.meta["rooms"]) <= 8
    assert xmax - xmin <= 12 and ymax - ymin <= 12


@pytest.mark.parametrize("name", list_scenes("test"))
def test_scene_is_navigable_from_its_files(name):
    """Recomputed from the written XML: all rooms connected, every object reachable, doors wide."""
    scene = load_scene(name, "test")
    model = scene.compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    nav = navgrid.compute_navgrid(model, data, scene.bounds, scene.meta["rooms"])
    assert navgrid.validate(nav, scene.meta["rooms"], scene.objects) == []
    assert all(d["width"] >= 0.9 for d in scene.meta["doors"])
    assert any(d["width"] >= DOOR_WIDTH for d in scene.meta["doors"])
    walls = [model.geom(i) for i in range(model.ngeom) if model.geom(i).name.startswith("struct/wall/col")]
    assert walls and all(abs(2 * g.size[2] - WALL_HEIGHT) < 1e-6 for g in walls)
    # objects never overlap: footprints of floor-standing objects (all turned by multiples of 90 deg)
    # are disjoint rectangles
    boxes = [(o["body"], footprint_corners(o["position"], o["size"], o["yaw"])) for o in scene.objects
             if o["on"] is None]
    for i, (a, pa) in enumerate(boxes):
        for b, pb in boxes[i + 1:]:
            lo, hi = np.maximum(pa.min(0), pb.min(0)), np.minimum(pa.max(0), pb.max(0))
            assert np.any(hi - lo <= 1e-6), (a, b)


def test_goal_class_statistics_over_shipped_scenes():
    counts = [load_scene(n, s).meta["counts"] for s, n in ALL]
    n = len(counts)
    for cls in catalog.GOAL_CLASSES:
        assert sum(c.get(cls, 0) > 0 for c in counts) >= 0.8 * n, cls
    assert sum(sum(c.get(g, 0) > 0 for g in catalog.GOAL_CLASSES) >= 4 for c in counts) >= n / 3
    several = sum(sum(c.get(g, 0) >= 2 for g in catalog.GOAL_CLASSES) >= 2 for c in counts)
    assert several > n / 2


def _written(scene, tmp_path):
    write_scene(scene, tmp_path)
    return {p.name: p.read_bytes() for p in sorted(tmp_path.iterdir())}


def test_generation_is_deterministic(tmp_path):
    a = _written(generate_scene(7), tmp_path / "a")
    b = _written(generate_scene(7), tmp_path / "b")
    assert a == b
    c = _written(generate_scene(8), tmp_path / "c")
    assert a[next(iter(a))] != c[next(iter(c))]


def test_shipped_scene_regenerates_byte_identical(tmp_path):
    entry = MANIFEST["test"]
    name = entry["names"][0]
    out = tmp_path / "test"
    write_scene(generate_scene(entry["seed"], name=name), out)
    for ext in (".xml", ".json", ".png"):
        # the XML's meshdir is relative to the folder it lies in: both lie two levels below the repo
        ours = (out / f"{name}{ext}").read_bytes()
        shipped = (SCENES_DIR / "test" / f"{name}{ext}").read_bytes()
        if ext == ".xml":
            ours, shipped = (re.sub(rb'meshdir="[^"]*"', b"", x) for x in (ours, shipped))
        assert ours == shipped, ext


@pytest.mark.parametrize("seed", range(100, 110))
def test_generated_batch_is_valid(seed):
    scene = generate_scene(seed)
    assert navgrid.validate(scene.nav, scene.meta["rooms"], scene.meta["objects"]) == []
    types = [r["type"] for r in scene.meta["rooms"]]
    assert {"living_room", "bedroom", "bathroom"} <= set(types)


def test_room_count_request():
    assert len(generate_scene(3, n_rooms=8).meta["rooms"]) == 8
    assert len(generate_scene(3, n_rooms=3).meta["rooms"]) == 3


def test_bad_requests_raise_clear_errors(tmp_path):
    with pytest.raises(SceneGenerationError, match="3 to 8 rooms"):
        generate_scene(1, n_rooms=12)
    with pytest.raises(SceneGenerationError, match="no room for extra bed"):
        generate_scene(1, n_rooms=3, extra={"bed": 30}, max_tries=3)
    with pytest.raises(catalog.UnknownClassError, match="unicorn"):
        generate_scene(1, extra={"unicorn": 1})
    with pytest.raises(ValueError, match="seed"):
        generate_scene(-1)


def test_bad_scene_files_raise_clear_errors(tmp_path):
    with pytest.raises(SceneError, match="unknown scene 'Nowhere'.*known scenes"):
        load_scene("Nowhere")
    with pytest.raises(SceneError, match="unknown split"):
        load_scene("x", split="val")
    with pytest.raises(SceneError, match="does not exist"):
        load_scene(tmp_path / "missing.xml")
    name = MANIFEST["test"]["names"][0]
    xml = tmp_path / f"{name}.xml"
    xml.write_bytes((SCENES_DIR / "test" / f"{name}.xml").read_bytes())
    (tmp_path / f"{name}.json").write_text("{not json")
    with pytest.raises(SceneError, match="corrupt"):
        load_scene(xml)
    (tmp_path / f"{name}.json").write_text(json.dumps({"name": name}))
    with pytest.raises(SceneError, match="lacks"):
        load_scene(xml)
    (tmp_path / f"{name}.json").write_bytes((SCENES_DIR / "test" / f"{name}.json").read_bytes())
    xml.write_text("<mujoco><worldbody><geom type='box'/></worldbody")
    with pytest.raises(SceneError, match="cannot compile"):
        load_scene(xml).compile()
