"""Episodes on any apartment (a NAME.xml on disk) and fresh apartments (procedural:SEED)."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import gymnasium
import numpy as np
import pytest

import mjmultion
from mjmultion import catalog
from mjmultion.evaluation.evaluate import evaluate
from mjmultion.evaluation.store import EvaluationError, read_rows
from mjmultion.scene import scene as scenelib
from mjmultion.scene.scene import (
    PROCEDURAL_SEED_OFFSET,
    SCENES_DIR,
    SceneError,
    apartment_files,
    load_scene,
    procedural_dir,
)
from mjmultion.task import episodes as eplib
from mjmultion.task.episodes import MIN_START_DTG, EpisodeError, generate_scene_episodes, split_episodes
from mjmultion.task.geodesics import scene_geodesics


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    """A private cache (procedural apartments, geodesics) for this module, also seen by subprocesses."""
    mp = pytest.MonkeyPatch()
    root = tmp_path_factory.mktemp("cache")
    mp.setenv("MJMULTION_CACHE", str(root))
    yield root
    mp.undo()


@pytest.fixture(scope="module")
def apartments(cache, tmp_path_factory):
    """Two apartments written as tools/generate_scenes.py writes them."""
    from mjmultion.scene.generate import generate_scene, write_scene

    out = tmp_path_factory.mktemp("apts")
    for seed in (11, 12):
        write_scene(generate_scene(seed, name=f"apt_{seed:05d}"), out)
    return out


def _copy(src_xml: Path, dest: Path, name: str | None = None) -> Path:
    dest.mkdir(parents=True, exist_ok=True)
    name = name or src_xml.stem
    shutil.copy(src_xml, dest / f"{name}.xml")
    shutil.copy(src_xml.with_suffix(".json"), dest / f"{name}.json")
    return dest / f"{name}.xml"


# ---- the seed range ---------------------------------------------------------------------------------
def _manifest_seeds(manifest: dict) -> list[int]:
    seeds = []
    for entry in manifest.values():
        if not isinstance(entry, dict) or ("seed" not in entry and "seeds" not in entry):
            continue
        if "seeds" in entry:  # explicit per-scene seeds
            seeds += [int(s) for s in entry["seeds"]]
        else:  # scene i of the split uses seed + i
            seeds += [int(entry["seed"]) + i for i in range(len(entry["names"]))]
    return seeds


def test_procedural_seeds_never_meet_the_shipped_ones():
    manifest = json.loads((SCENES_DIR / "manifest.json").read_text())
    seeds = _manifest_seeds(manifest)
    assert seeds and max(seeds) < PROCEDURAL_SEED_OFFSET
    assert _manifest_seeds({"train": {"seeds": [3, 9], "names": ["a", "b"]}}) == [3, 9]


# ---- procedural scenes -----------------------------------------------------------------------------------
def test_procedural_is_deterministic_and_cached(cache, monkeypatch):
    a = load_scene("procedural:5")
    assert a.name == "proc_000005" and a.ref == "procedural:5" and not a.shipped
    assert a.xml_path == procedural_dir() / "proc_000005" / "proc_000005.xml"
    assert a.meta["seed"] == PROCEDURAL_SEED_OFFSET + 5 and a.meta["name"] == "proc_000005"
    first = a.xml_path.read_bytes(), a.json_path.read_bytes()
    stamp = a.xml_path.stat().st_mtime_ns

    import mjmultion.scene.generate as gen

    def refuse(*args, **kw):
        raise AssertionError("the cached apartment should have been reused")

    with monkeypatch.context() as m:  # a second load reuses the cache: no generation
        m.setattr(gen, "generate_scene", refuse)
        again = load_scene("procedural:5")
    assert again.xml_path.stat().st_mtime_ns == stamp
    shutil.rmtree(a.xml_path.parent)  # built again from scratch: the same bytes
    rebuilt = load_scene("procedural:5")
    assert (rebuilt.xml_path.read_bytes(), rebuilt.json_path.read_bytes()) == first
    assert not [p for p in procedural_dir().iterdir() if p.name.startswith(".")]  # no temporary left behind
    other = load_scene("procedural:6")
    assert other.xml_path.read_bytes() != first[0]


@pytest.mark.parametrize("ref", ["procedural:-1", "procedural:abc", "procedural:1.5", "procedural:",
                                 "procedural:0-3"])
def test_bad_procedural_seeds(cache, ref):
    seed = ref.split(":", 1)[1]
    with pytest.raises(SceneError, match="non-negative integer") as err:
        mjmultion.load(ref, k=2)
    assert repr(seed) in str(err.value)


def test_procedural_episodes_are_deterministic_and_valid(cache):
    def episode(seed, i):
        env = mjmultion.load("procedural:5", k=2, seed=seed, episode=i, max_steps=5)
        env.reset()
        ep = env.task.state.episode
        env.close()
        return ep

    e = episode(1, 3)
    eplib._STREAMS.clear()  # drawn again from nothing: the same
    assert episode(1, 3) == e and e.episode_id == 3 and e.scene == "proc_000005"
    assert episode(2, 3) != e
    scene = load_scene("procedural:5")
    geo = scene_geodesics(scene)
    fresh = generate_scene_episodes(scene, geo, 2, 6, np.random.default_rng([1, 2, scene.meta["seed"]]))
    assert fresh[3] == e
    _assert_valid(fresh, geo, 2)


def _assert_valid(episodes, geo, k):
    for e in episodes:
        x, y, yaw = e.start
        row, col = geo.grid.to_cell(x, y)
        assert geo.navigable[row, col] and -np.pi <= yaw <= np.pi
        assert len(set(e.targets)) == k and set(e.targets) <= set(geo.classes()) & set(catalog.GOAL_CLASSES)
        dtg = [geo.dtg(c, x, y) for c in e.targets]
        assert np.isfinite(dtg).all() and min(dtg) >= MIN_START_DTG and np.isfinite(e.g)


def test_fresh_episode_at_every_reset_from_the_seed(cache):
    def starts(seed):
        env = mjmultion.load("procedural:6", k=2, seed=seed, max_steps=5)
        out = []
        for _ in range(3):
            env.reset()
            out.append((env.task.state.episode.start, env.task.state.episode.targets))
        env.close()
        return out

    a = starts(4)
    assert a == starts(4) and len(set(a)) == 3 and a != starts(5)


def test_gymnasium_make_with_a_procedural_scene_steps(cache):
    env = gymnasium.make("MjMultiON-v0", scene="procedural:5", k=2, max_steps=5)
    obs, info = env.reset(seed=0)
    assert info["scene"] == "proc_000005" and obs["targets"].sum() == 2
    again, _ = env.reset(seed=0)
    assert np.array_equal(obs["rgb"], again["rgb"])
    for _ in range(5):
        obs, reward, terminated, truncated, info = env.step(1)
    assert truncated and info["timesteps"] == 5
    env.close()


# ---- apartments on disk ------------------------------------------------------------------------------------
def test_path_scene_episodes_are_deterministic_and_valid(apartments):
    xml = apartments / "apt_00011.xml"
    scene = load_scene(xml)
    assert scene.ref == str(xml.resolve()) and not scene.shipped and scene.name == "apt_00011"
    geo = scene_geodesics(scene)
    eps = eplib.stream_episodes(scene, geo, 2, 5, seed=7)
    eplib._STREAMS.clear()
    assert eplib.stream_episodes(load_scene(str(xml)), geo, 2, 5, seed=7) == eps
    assert eplib.stream_episodes(scene, geo, 2, 3, seed=7) == eps[:3]  # a prefix of the same stream
    _assert_valid(eps, geo, 2)
    env = mjmultion.load(str(xml), k=2, episode=4, seed=7, max_steps=3)
    env.reset()
    assert env.task.state.episode == eps[4]
    env.close()


def test_a_copy_of_a_shipped_scene_loads_and_is_not_the_shipped_one(cache, tmp_path):
    xml = _copy(SCENES_DIR / "test" / "Alderbrook.xml", tmp_path / "elsewhere")
    scene = load_scene(xml)  # its meshdir is relative to scenes/test: the furniture library stands in
    assert not scene.shipped and scene.ref == str(xml.resolve())
    shipped = split_episodes("test", 2, ["Alderbrook"])[0]
    env = mjmultion.load(str(xml), k=2, episode=0, seed=0, max_steps=3)
    env.reset()
    assert env.task.state.episode != shipped  # drawn, not the shipped file's
    env.close()
    assert load_scene(SCENES_DIR / "test" / "Alderbrook.xml").shipped  # the shipped file itself is shipped
    # a mesh that cannot be found: the error names the scene file
    text = re.sub(r'file="meshes/[^"]+\.obj"', 'file="meshes/no_such_mesh.obj"', xml.read_text(), count=1)
    assert "no_such_mesh" in text
    xml.write_text(text)
    with pytest.raises(SceneError, match="cannot compile") as err:
        mjmultion.load(str(xml), k=2)
    assert str(xml) in str(err.value) and "meshdir" in str(err.value)


def test_bad_paths_are_clear(tmp_path, apartments):
    with pytest.raises(SceneError, match="does not exist"):
        mjmultion.load(str(tmp_path / "nope" / "apt.xml"))
    with pytest.raises(SceneError, match="is a directory"):
        mjmultion.load(str(apartments))
    empty = tmp_path / "empty"
    empty.mkdir()
    (empty / "lonely.xml").write_text((apartments / "apt_00011.xml").read_text())
    with pytest.raises(SceneError, match="holds no apartments") as err:
        apartment_files(empty)
    assert "1 XML file(s) without their JSON" in str(err.value)
    with pytest.raises(SceneError, match="has no description") as err:
        mjmultion.load(str(empty / "lonely.xml"))
    assert "lonely.json" in str(err.value)
    with pytest.raises(EvaluationError, match="not in the test split"):
        evaluate(tmp_path / "o", ["random"], [2], scenes=["Atlantis"], progress=False)
    with pytest.raises(SceneError, match="holds no apartments"):
        evaluate(tmp_path / "o", ["random"], [2], scenes=[str(empty)], progress=False)


def _mismatch(apartments, tmp_path, edit) -> tuple[Path, str]:
    xml = _copy(apartments / "apt_00011.xml", tmp_path / "bad", "apt_bad")
    meta = json.loads(xml.with_suffix(".json").read_text())
    edit(meta)
    xml.with_suffix(".json").write_text(json.dumps(meta))
    with pytest.raises(SceneError) as err:
        load_scene(xml)
    with pytest.raises(SceneError):
        mjmultion.load(str(xml), k=2)
    message = str(err.value)
    assert str(xml) in message and str(xml.with_suffix(".json")) in message and "does not match" in message
    return xml, message


def _move(meta):
    meta["objects"][1]["position"][0] += 0.2


def _drop(meta):
    meta["objects"].pop()


def _unknown(meta):
    meta["objects"][0]["class"] = "unicorn"


def _swap(meta):
    meta["objects"][0]["instance"] = 7


def _clutter(meta):
    meta["clutter"] = [{"kind": "crate", "instance": 0, "body": "clutter/crate/0/root", "position": [0, 0, 0]}]


@pytest.mark.parametrize("edit, expected", [
    (_move, "0.200 m from the XML body"),
    (_drop, "is not in the JSON's objects"),
    (_unknown, "unknown class 'unicorn'"),
    (_swap, "instance 7 does not match the body's name"),
    (_clutter, "'clutter/crate/0/root' is not in the XML"),
])
def test_a_description_that_does_not_match_its_xml_is_refused(apartments, tmp_path, edit, expected):
    _, message = _mismatch(apartments, tmp_path, edit)
    assert expected in message


def test_matching_description_passes_and_clutter_positions_are_checked(apartments):
    scene = load_scene(apartments / "apt_00012.xml")
    model = scene.compile()
    scene.check(model)
    assert scene.meta["clutter"], "the generator places furniture outside the catalogue"
    # a description that leaves out the clutter, or moves a piece of it, does not match the XML
    meta = dict(scene.meta, clutter=[])
    with pytest.raises(SceneError, match="is not in the JSON's clutter"):
        scenelib.Scene(scene.name, scene.xml_path, meta).check(model)
    moved = [dict(c) for c in scene.meta["clutter"]]
    moved[0]["position"] = [moved[0]["position"][0] + 0.5, *moved[0]["position"][1:]]
    with pytest.raises(SceneError, match="from the XML body"):
        scenelib.Scene(scene.name, scene.xml_path, dict(scene.meta, clutter=moved)).check(model)


# ---- the tools (run_command: tests/conftest.py) -------------------------------------------------------------
@pytest.mark.slow  # every tool on generated scenes (10-30 s beside other work); CI runs -m slow
def test_tools_on_a_generated_directory_and_procedural_scenes(cache, tmp_path, run_command):
    apts = tmp_path / "apts"
    p = run_command("generate_scenes", "--seed", "21", "--count", "2", "--out", apts)
    assert p.returncode == 0, p.stderr
    p = run_command("rollout", "--agent", "random", "--scene", apts / "apt_00021.xml", "--k", "2",
                    "--max-steps", "5", "--size", "80x60", "--no-video", "--out", tmp_path / "ro1")
    assert p.returncode == 0, p.stderr
    p = run_command("rollout", "--agent", "oracle", "--scene", "procedural:7", "--k", "2", "--episode", "1",
                    "--max-steps", "5", "--size", "80x60", "--out", tmp_path / "ro2")
    assert p.returncode == 0, p.stderr
    doc = json.loads((tmp_path / "ro2" / "metrics.json").read_text())
    assert doc["result"]["scene"] == "procedural:7" and (tmp_path / "ro2" / "rollout.mp4").is_file()
    out = tmp_path / "ev"
    p = run_command("evaluate", "--agents", "random", "--k", "2", "--scenes", f"{apts},procedural:7-8",
                    "--episodes-per-scene", "1", "--max-steps", "5", "--size", "80x60", "--no-progress",
                    "--out", out)
    assert p.returncode == 0, p.stderr
    rows = read_rows(out)
    assert sorted(r["scene"] for r in rows) == sorted(
        [str((apts / f"apt_0002{i}.xml").resolve()) for i in (1, 2)] + ["procedural:7", "procedural:8"])
    config = json.loads((out / "config.json").read_text())
    assert set(config["scenes"]) == {r["scene"] for r in rows}
    p = run_command("rollout", "--agent", "random", "--scene", "procedural:-1", "--k", "2", "--out", tmp_path / "x")
    assert p.returncode == 2 and "non-negative integer" in p.stderr and "Traceback" not in p.stderr
    p = run_command("evaluate", "--agents", "random", "--scenes", tmp_path / "nothing", "--out", tmp_path / "y")
    assert p.returncode == 2 and "does not exist" in p.stderr and "Traceback" not in p.stderr


@pytest.mark.slow  # evaluations on two workers (10-30 s beside other work); CI runs -m slow
def test_evaluation_of_drawn_episodes_resumes_and_ignores_workers(apartments, tmp_path):
    scenes = [str(apartments), "procedural:5"]
    # rows only, no tables and report (the gallery over such scenes: the tools' test above)
    kw = dict(ks=[2], scenes=scenes, episodes_per_scene=2, max_steps=4, seed=3, size=(80, 60), progress=False,
              write_tables=False)
    one = evaluate(tmp_path / "one", ["random"], **kw)
    rows = read_rows(tmp_path / "one")
    assert len(rows) == 6 and one["random"]
    evaluate(tmp_path / "one", ["random"], **kw)  # a rerun runs nothing
    assert read_rows(tmp_path / "one") == rows
    evaluate(tmp_path / "two", ["random"], workers=2, **kw)
    assert {tuple(r.items()) for r in read_rows(tmp_path / "two")} == {tuple(r.items()) for r in rows}
    # an apartment changed under the same path: refused, not mixed
    json_path = apartments / "apt_00012.json"
    original = json_path.read_text()
    try:
        meta = json.loads(original)
        meta["rooms"][0]["floor_color"] = [0.1, 0.2, 0.3]
        json_path.write_text(json.dumps(meta))
        with pytest.raises(EvaluationError, match="changed"):
            evaluate(tmp_path / "one", ["random"], **kw)
    finally:
        json_path.write_text(original)


def test_a_rollout_runs_one_scene(apartments, tmp_path):
    from mjmultion.evaluation.rollout import rollout

    with pytest.raises(EvaluationError, match="one scene"):
        rollout("random", str(apartments), 2, out=tmp_path, max_steps=2, video=False)
    with pytest.raises(EpisodeError, match="does not exist"):
        rollout("random", "procedural:5", 2, episode=10**6, out=tmp_path, max_steps=2, video=False)
