"""Bad files: a scene description that does not match its XML, broken numbers, bad episode files (issue 9).

Every case starts from a copy of the smallest shipped home (it loads from anywhere) and changes one
thing; each must be refused at load with an error naming the files and the first mismatch, before
anything downstream (the navigable grid, the task) sees it.
"""

from __future__ import annotations

import copy
import gzip
import json
import math
import re
from pathlib import Path

import pytest

import mjmultion
from mjmultion import catalog
from mjmultion.scene.scene import SCENES_DIR, SceneError, load_scene
from mjmultion.sim.render import Renderer
from mjmultion.task import episodes as eplib
from mjmultion.task.episodes import EpisodeError, split_episodes

SRC = SCENES_DIR / "test" / "Alderbrook"


def _write(tmp_path: Path, meta: dict | None = None, xml: str | None = None, name: str = "Apt") -> Path:
    out = tmp_path / "apt"
    out.mkdir(exist_ok=True)
    (out / f"{name}.xml").write_text(SRC.with_suffix(".xml").read_text() if xml is None else xml)
    (out / f"{name}.json").write_text(json.dumps(_meta() if meta is None else meta))
    return out / f"{name}.xml"


def _meta() -> dict:
    return json.loads(SRC.with_suffix(".json").read_text())


def _first(meta, cls):
    return next(o for o in meta["objects"] if o["class"] == cls)


def _bed_grown(m):
    _first(m, "bed")["size"] = [2 * v for v in _first(m, "bed")["size"]]


def _bed_turned(m):
    _first(m, "bed")["yaw"] = round(_first(m, "bed")["yaw"] + math.pi / 2, 4)


def _bed_moved(m):
    _first(m, "bed")["position"][0] += 6.4


def _json_only(m):
    extra = copy.deepcopy(_first(m, "bed"))
    extra.update(instance=7, body="obj/bed/7/root")
    m["objects"].append(extra)


def _bounds_small(m):
    m["bounds"] = [m["bounds"][0], m["bounds"][1], m["bounds"][0] + 1.0, m["bounds"][1] + 1.0]


def _spaceship(m):
    _first(m, "bed")["class"] = "spaceship"


def _nan_position(m):
    m["objects"][0]["position"][0] = float("nan")


def _nan_bounds(m):
    m["bounds"][2] = float("nan")


def _bad_polygon(m):
    m["rooms"][0]["polygon"] = [[0, 0], [1, "x"]]


@pytest.mark.parametrize("edit, message", [
    (_bed_grown, "size .* does not match the XML geoms' extent"),
    (_bed_turned, "size .* at yaw .* does not match the XML geoms' extent"),
    (_bed_moved, "obj/bed/0/root\\): position .* is 6.400 m from the XML body's"),
    (_json_only, "objects\\[\\d+\\] \\(obj/bed/7/root\\): body 'obj/bed/7/root' is not in the XML"),
    (_bounds_small, "outside the bounds"),
    (_spaceship, "unknown class 'spaceship'"),
])
def test_a_description_that_disagrees_with_its_xml_is_refused(tmp_path, edit, message):
    meta = _meta()
    edit(meta)
    xml = _write(tmp_path, meta)
    for load in (lambda: load_scene(xml), lambda: mjmultion.load(str(xml), k=2)):
        with pytest.raises(SceneError, match=message) as err:
            load()
        assert str(xml) in str(err.value) and str(xml.with_suffix(".json")) in str(err.value)


@pytest.mark.parametrize("edit, message", [
    (_nan_position, "position \\[nan, .*\\] is not 3 finite numbers"),
    (_nan_bounds, "bounds .* are not \\[xmin, ymin, xmax, ymax\\]"),
    (_bad_polygon, "rooms\\[0\\]: polygon .* is not a list of at least 3 finite"),
])
def test_broken_numbers_are_refused_before_the_navigable_grid_sees_them(tmp_path, edit, message):
    meta = _meta()
    edit(meta)
    xml = _write(tmp_path, meta)
    with pytest.raises(SceneError, match=message) as err:
        load_scene(xml, check=False)  # even unchecked loads read the description through the same gate
    assert str(xml.with_suffix(".json")) in str(err.value)


def test_another_apartments_description_is_refused(tmp_path):
    xml = _write(tmp_path, json.loads((SCENES_DIR / "test" / "Dunmore.json").read_text()))
    with pytest.raises(SceneError, match="does not match its description.*and \\d+ more"):
        load_scene(xml)


def test_an_xml_without_the_bed_or_with_a_renamed_class_is_refused(tmp_path):
    text = SRC.with_suffix(".xml").read_text()
    no_bed = re.sub(r'<body name="obj/bed/0/root">.*?</body>\n', "", text, count=1, flags=re.S)
    assert 'name="obj/bed/0/root"' not in no_bed
    with pytest.raises(SceneError, match="\\(obj/bed/0/root\\): body 'obj/bed/0/root' is not in the XML"):
        load_scene(_write(tmp_path, xml=no_bed, name="NoBed"))
    renamed = text.replace("obj/bed/0/", "obj/spaceship/0/")
    with pytest.raises(SceneError, match="XML body 'obj/spaceship/0/root' has class 'spaceship', which is not a "
                                         "catalogue class"):
        load_scene(_write(tmp_path, xml=renamed, name="Renamed"))
    model = load_scene(tmp_path / "apt" / "Renamed.xml", check=False).compile()  # the renderer, unchecked
    with pytest.raises(catalog.UnknownClassError, match="has class 'spaceship', which is not in the catalogue"):
        Renderer(model, 8, 8)


# ---- episode files --------------------------------------------------------------------------------------------
def _episode_file(root: Path, edit, k: int = 2) -> Path:
    path = eplib.episodes_path("test", k)
    with gzip.open(path, "rt") as f:
        doc = json.load(f)
    edit(doc["episodes"])
    out = eplib.episodes_path("test", k, root)
    out.parent.mkdir(parents=True, exist_ok=True)
    with gzip.open(out, "wt") as f:
        json.dump(doc, f)
    return out


def _inside_bed(eps):
    bed = _first(_meta(), "bed")
    eps[3]["start"] = [bed["position"][0], bed["position"][1], 0.0]


def _outside(eps):
    eps[3]["start"] = [-20.0, 3.0, 0.0]


@pytest.mark.parametrize("edit, message", [
    (lambda eps: eps[3].update(targets=[eps[3]["targets"][0]] * 2), "episode 3 .*targets .* repeat a class"),
    (lambda eps: eps[3].update(targets=eps[3]["targets"] + ["bed"]), "episode 3 .*targets .* 3 classes, not 2"),
    (lambda eps: eps[3].update(targets=[eps[3]["targets"][0], "unicorn"]), "episode 3 .*targets .*unicorn"),
    (lambda eps: eps[3].update(g=-1.0), "episode 3 .*g -1.0 is not a finite number >= 0"),
    (lambda eps: eps[3].pop("g"), "episode 3 .*lacks g"),
    (lambda eps: eps[3].update(scene="Atlantis"), "episode 3 .*scene 'Atlantis' is not a test scene"),
    (lambda eps: eps[3].update(start=[1.0, float("nan"), 0.0]), "episode 3 .*start .* is not 3 finite numbers"),
])
def test_a_bad_episode_entry_names_the_file_the_episode_and_the_field(tmp_path, edit, message):
    path = _episode_file(tmp_path, edit)
    with pytest.raises(EpisodeError, match=message) as err:
        split_episodes("test", 2, root=tmp_path)
    assert str(path) in str(err.value)


@pytest.mark.parametrize("edit, message", [
    (_inside_bed, "Alderbrook episode id 3: start .* is not on a navigable cell of Alderbrook"),
    (_outside, "Alderbrook episode id 3: start .* lies outside Alderbrook"),
])
def test_an_episode_start_in_furniture_or_outside_is_refused_when_its_scene_loads(tmp_path, monkeypatch, edit,
                                                                                  message):
    path = _episode_file(tmp_path, edit)
    monkeypatch.setattr(eplib, "EPISODES_DIR", path.parent)
    assert split_episodes("test", 2)[3].scene == "Alderbrook"
    with pytest.raises(EpisodeError, match=message) as err:
        mjmultion.load("Alderbrook", k=2)
    assert str(path) in str(err.value)
    ep = split_episodes("test", 2)[3]
    with pytest.raises(EpisodeError, match="start .* (is not on a navigable cell|lies outside)"):
        mjmultion.load("Alderbrook", k=2, episode=ep)  # the same episode handed over directly
