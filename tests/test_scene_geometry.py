"""A scene whose XML keeps a catalogue object's body but lost its geoms is refused at load, naming the object."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from mjmultion.scene.scene import SCENES_DIR, SceneError, load_scene

SRC = SCENES_DIR / "test" / "Alderbrook"
BED = re.compile(r'(<body name="obj/bed/0/root">\n)(.*?)(\s*</body>)', flags=re.S)


def _write(tmp_path: Path, xml: str, name: str) -> Path:
    (tmp_path / f"{name}.xml").write_text(xml)
    (tmp_path / f"{name}.json").write_text(SRC.with_suffix(".json").read_text())
    return tmp_path / f"{name}.xml"


def _edit_bed(keep) -> str:
    """Alderbrook's XML with the bed body's geom lines filtered by keep(line)."""
    text = SRC.with_suffix(".xml").read_text()
    m = BED.search(text)
    assert m and "<geom" in m.group(2) and "<body" not in m.group(2), "the bed body is a flat list of geoms"
    lines = [ln for ln in m.group(2).split("\n") if keep(ln)]
    return text[:m.start(2)] + "\n".join(lines) + text[m.end(2):]


def test_the_shipped_scene_loads(tmp_path):
    load_scene(_write(tmp_path, SRC.with_suffix(".xml").read_text(), "Same"))


@pytest.mark.parametrize("keep, message", [
    (lambda ln: "<geom" not in ln, "no geoms at all"),
    (lambda ln: "<geom" not in ln or 'group="3"' in ln, "no visible geom"),
    (lambda ln: "<geom" not in ln or 'group="1"' in ln, "no colliding geom"),
])
def test_a_bed_without_its_geometry_is_refused_naming_it(tmp_path, keep, message):
    xml = _write(tmp_path, _edit_bed(keep), "NoBedGeoms")
    assert json.loads(xml.with_suffix(".json").read_text())["objects"], "the JSON still lists the bed"
    with pytest.raises(SceneError, match=rf"\(obj/bed/0/root\): the XML body has {message}"):
        load_scene(xml)
