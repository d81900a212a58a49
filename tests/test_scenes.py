"""Procedural apartments: shipped scenes load, match their JSON, are valid and reproducible."""

from __future__ import annotations

import json
import re

import mujoco
import numpy as np
import pytest

from mjmultion import catalog
from mjmultion.geometry import footprint_corners
from mjmultion.mapping.semantic_map import MapConfig
from mjmultion.scene import navgrid
from mjmultion.scene.floorplan import (
    DOOR_WIDTH,
    MAX_EXTENT,
    MAX_ROOMS,
    MIN_ROOMS,
    MIN_SIDE,
    ROOM_TYPES,
    WALL_HEIGHT,
    generate_floorplan,
)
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
    clutter_bodies = {b for b in bodies if b.startswith(catalog.CLUTTER_PREFIX + "/") and b.endswith("/root")}
    assert clutter_bodies == {o["body"] for o in scene.meta["clutter"]}
    for obj in scene.meta["clutter"]:
        assert obj["body"] == catalog.clutter_prefix(obj["kind"], obj["instance"]) + "root"
        np.testing.assert_allclose(data.body(obj["body"]).xpos, obj["position"], atol=1e-4)
    for obj in scene.objects:
        cid, inst = catalog.parse_object_name(obj["body"])
        assert (catalog.class_name(cid), inst) == (obj["class"], obj["instance"])
        np.testing.assert_allclose(data.body(obj["body"]).xpos, obj["position"], atol=1e-4)
    # every geom is named; object geoms parse to their body's class and instance
    for i in range(model.ngeom):
        gname = model.geom(i).name
        assert gname.startswith(("obj/", "struct/", "clutter/")), gname
        if gname.startswith("obj/"):
            assert catalog.parse_object_name(gname) == catalog.parse_object_name(model.body(model.geom_bodyid[i]).name)
    assert model.vis.quality.shadowsize == 0
    xmin, ymin, xmax, ymax = scene.bounds
    assert MIN_ROOMS <= len(scene.meta["rooms"]) <= MAX_ROOMS
    assert xmax - xmin <= MAX_EXTENT and ymax - ymin <= MAX_EXTENT
    # the semantic map holds the whole home from any start (the start is its centre cell)
    half = MapConfig().size * MapConfig().res / 2
    assert max(xmax - xmin, ymax - ymin) <= half


@pytest.mark.parametrize("name", list_scenes("test"))
def test_scene_is_navigable_from_its_files(name):
    """Recomputed from the written XML: all rooms connected, every object reachable, doors wide."""
    scene = load_scene(name, "test")
    model = scene.compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    nav = navgrid.compute_navgrid(model, data, scene.bounds, scene.meta["rooms"])
    assert navgrid.validate(nav, scene.meta["rooms"], scene.objects, scene.meta["doors"]) == []
    assert navgrid.validate_for_robot(nav, model, data, scene.meta["rooms"], scene.objects, scene.meta["doors"]) == []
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
    name = entry["names"][1]
    out = tmp_path / "test"
    write_scene(generate_scene(entry["seeds"][1], name=name), out)
    for ext in (".xml", ".json", ".png"):
        # the XML's meshdir is relative to the folder it lies in: both lie two levels below the repo
        ours = (out / f"{name}{ext}").read_bytes()
        shipped = (SCENES_DIR / "test" / f"{name}{ext}").read_bytes()
        if ext == ".xml":
            ours, shipped = (re.sub(rb'(mesh|texture)dir="[^"]*"', b"", x) for x in (ours, shipped))
        assert ours == shipped, ext


def _check_generated(scene) -> None:
    m = scene.meta
    data = mujoco.MjData(scene.model)
    mujoco.mj_kinematics(scene.model, data)
    assert navgrid.validate(scene.nav, m["rooms"], m["objects"], m["doors"]) == []
    # no gap the grid calls passable is narrower than the robot's disk in physics
    assert navgrid.validate_for_robot(scene.nav, scene.model, data, m["rooms"], m["objects"], m["doors"]) == []
    types = [r["type"] for r in m["rooms"]]
    assert {"living_room", "kitchen", "bedroom", "bathroom"} <= set(types)
    assert MIN_ROOMS <= len(types) <= MAX_ROOMS
    assert types.count("bedroom") <= 4 and types.count("bathroom") <= 3
    assert 40 <= m["area"] <= 175
    xmin, ymin, xmax, ymax = m["bounds"]
    assert xmax - xmin <= MAX_EXTENT and ymax - ymin <= MAX_EXTENT
    rooms = {i: r["type"] for i, r in enumerate(m["rooms"])}
    for obj in m["objects"]:  # the priors a learner can learn
        if obj["class"] == "bed":
            assert rooms[obj["room"]] == "bedroom"
        if obj["class"] == "toilet":
            assert rooms[obj["room"]] == "bathroom"


def _divided_room(gap: float):
    """A 3 x 2 m room split by a wall at 45 degrees (two boxes) with a gap `gap` m wide centred at (1.5, 1.0)."""
    walls = ((1.5, -0.05, 1.6, 0.05), (1.5, 2.05, 1.6, 0.05), (-0.05, 1, 0.05, 1), (3.05, 1, 0.05, 1))
    geoms = [f'<geom type="box" pos="{x} {y} 0.5" size="{hx} {hy} 0.5"/>' for x, y, hx, hy in walls]
    along = np.array([1.0, -1.0]) / np.sqrt(2)
    for side in (-1, 1):
        x, y = np.array([1.5, 1.0]) + side * along * (gap / 2 + 0.8)
        geoms.append(f'<geom type="box" pos="{x} {y} 0.5" size="0.8 0.05 0.5" euler="0 0 {-np.pi / 4}"/>')
    model = mujoco.MjModel.from_xml_string(f'<mujoco><compiler angle="radian"/><worldbody>{"".join(geoms)}'
                                           '</worldbody></mujoco>')
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    rooms = [{"name": "room0", "type": "living_room", "polygon": [[0, 0], [3, 0], [3, 2], [0, 2]]}]
    return model, data, rooms, navgrid.compute_navgrid(model, data, [0, 0, 3, 2], rooms)


def test_a_gap_narrower_than_the_robot_is_refused():
    model, data, rooms, nav = _divided_room(0.34)
    x, y = nav.grid.to_world(*np.nonzero(nav.navigable))
    assert (x + y < 2.5).any() and (x + y > 2.5).any()  # the 5 cm grid lets the 0.36 m robot through 0.34 m
    assert navgrid.validate(nav, rooms, []) == []
    problems = navgrid.validate_for_robot(nav, model, data, rooms, [])
    assert len(problems) == 1, problems
    found = re.match(r"a gap at \((-?[\d.]+), (-?[\d.]+)\) that the grid calls passable is narrower than the robot "
                     r"\(the widest way through is ([\d.]+) m wide", problems[0])
    assert found, problems[0]
    gx, gy, width = (float(v) for v in found.groups())
    assert np.hypot(gx - 1.5, gy - 1.0) < 0.15 and 0.33 <= width <= 0.345
    model, data, rooms, nav = _divided_room(0.5)
    x, y = nav.grid.to_world(*np.nonzero(nav.navigable))
    assert (x + y < 2.5).any() and (x + y > 2.5).any()
    assert navgrid.validate_for_robot(nav, model, data, rooms, []) == []


def test_generator_redraws_an_apartment_with_a_narrow_gap(monkeypatch):
    """The rule is one of the generator's: a try it refuses is drawn again, and its message is kept."""
    tries = []

    def refuse(*args, **kwargs):
        tries.append(args[0])
        return ["a gap at (1.00, 2.00) that the grid calls passable is narrower than the robot"]

    monkeypatch.setattr(navgrid, "validate_for_robot", refuse)
    with pytest.raises(SceneGenerationError, match=r"after 2 tries: a gap at \(1.00, 2.00\)"):
        generate_scene(100, max_tries=2)
    assert len(tries) == 2


# three seeds in the default run; seven more, and test_validity_over_300_seeds's sweep, under -m slow
@pytest.mark.parametrize("seed", [100, 101, 102] + [pytest.param(s, marks=pytest.mark.slow) for s in range(103, 110)])
def test_generated_batch_is_valid(seed):
    _check_generated(generate_scene(seed))


@pytest.mark.slow
def test_validity_over_300_seeds():
    """The generator's rules hold over 300 seeds (tools/test.sh runs it with -m slow in CI)."""
    shapes, areas = set(), []
    for seed in range(2000, 2300):
        scene = generate_scene(seed)
        _check_generated(scene)
        shapes.add(scene.meta["outline"])
        areas.append(scene.meta["area"])
    assert shapes == {"rect", "L", "U"}
    assert min(areas) < 50 and max(areas) > 150


def test_homes_span_real_sizes_and_shapes():
    plans = [generate_floorplan(np.random.default_rng(seed)) for seed in range(120)]
    areas = np.array([p.area for p in plans])
    assert areas.min() < 50 and areas.max() > 150 and 80 < np.median(areas) < 130
    assert {p.outline for p in plans} == {"rect", "L", "U"}
    corridors = [p for p in plans if any(r.type == "hallway" for r in p.rooms)]
    assert len(corridors) > len(plans) / 2
    for p in plans:
        types = [r.type for r in p.rooms]
        assert set(types) <= set(ROOM_TYPES)
        assert all(min(r.rect[2] - r.rect[0], r.rect[3] - r.rect[1]) >= MIN_SIDE[r.type] - 1e-6 for r in p.rooms)


def test_shipped_splits_have_the_sizes_of_real_homes():
    test = [load_scene(n, "test").meta for n in list_scenes("test")]
    train = [load_scene(n, "train").meta for n in list_scenes("train")]
    test_areas = [m["area"] for m in test]
    assert np.median(test_areas) >= 90 and sum(a >= 130 for a in test_areas) >= 2
    train_areas = [m["area"] for m in train]
    assert min(train_areas) < 50 and max(train_areas) > 150
    pieces = [len(m["objects"]) + len(m["clutter"]) for m in test + train]
    assert np.median(pieces) >= 45


def test_goal_classes_keep_their_rooms_over_shipped_scenes():
    where = {c: [] for c in catalog.GOAL_CLASSES}
    for s, n in ALL:
        m = load_scene(n, s).meta
        for obj in m["objects"]:
            if obj["class"] in where:
                where[obj["class"]].append(m["rooms"][obj["room"]]["type"])
    assert set(where["bed"]) == {"bedroom"} and set(where["toilet"]) == {"bathroom"}
    for cls in ("couch", "tv"):
        assert where[cls].count("living_room") > len(where[cls]) / 2, cls
    assert len(set(where["chair"])) >= 4 and len(set(where["potted_plant"])) >= 5


def test_room_count_request():
    assert len(generate_scene(3, n_rooms=12).meta["rooms"]) == 12
    assert len(generate_scene(3, n_rooms=4).meta["rooms"]) == 4


def test_bad_requests_raise_clear_errors(tmp_path):
    with pytest.raises(SceneGenerationError, match="4 to 12 rooms"):
        generate_scene(1, n_rooms=13)
    with pytest.raises(SceneGenerationError, match="no room for extra bed"):
        generate_scene(1, n_rooms=4, extra={"bed": 30}, max_tries=3)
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
    with pytest.raises(SceneError, match="cannot (parse|compile)"):
        load_scene(xml).compile()


def test_visual_variety_over_shipped_scenes():
    """Floors and walls with textures per room, light drawn per apartment, assets in several styles."""
    metas = [load_scene(n, s).meta for s, n in ALL]
    floors = {r["floor_texture"] for m in metas for r in m["rooms"]}
    assert {"wood", "tiles", "carpet"} <= {t.split("_")[0] for t in floors}
    assert len({tuple(r["floor_color"]) for m in metas for r in m["rooms"]}) > 20
    assert any(r["wall_texture"] and r["wall_texture"].startswith("tiles") for m in metas for r in m["rooms"])
    assert len({json.dumps(m["lighting"]) for m in metas}) == len(metas)
    model = load_scene(*reversed(ALL[0])).compile()
    assert model.ntex >= 2 and model.nmat >= len(metas[0]["rooms"])
    colours: dict[str, set] = {}
    for s, n in ALL[:10]:
        m = load_scene(n, s).compile()
        for i in range(m.ngeom):
            name = m.geom(i).name
            if name.endswith("/visual0") and name.startswith(("obj/chair/", "clutter/wardrobe/", "obj/couch/")):
                colours.setdefault(name.split("/")[1], set()).add(tuple(np.round(m.geom_rgba[i], 3)))
    assert all(len(c) >= 3 for c in colours.values()) and len(colours) >= 2, colours.keys()
