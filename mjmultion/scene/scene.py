"""Shipped scenes: find, load and compile them by name, with clear errors for bad input."""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import mujoco

from mjmultion import catalog

SCENES_DIR = Path(__file__).resolve().parents[2] / "scenes"
SPLITS = ("train", "test")
REQUIRED_KEYS = ("name", "seed", "bounds", "rooms", "objects")
OBJECT_KEYS = ("class", "instance", "body", "position", "yaw", "size")


class SceneError(ValueError):
    """A missing, unknown or corrupt scene."""


@dataclass
class Scene:
    name: str
    xml_path: Path
    meta: dict
    split: str | None = None

    @property
    def objects(self) -> list[dict]:
        return self.meta["objects"]

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        return tuple(self.meta["bounds"])

    def classes(self) -> list[str]:
        """Classes present, in catalogue order."""
        return sorted({o["class"] for o in self.objects}, key=catalog.class_id)

    def compile(self) -> mujoco.MjModel:
        try:
            return mujoco.MjModel.from_xml_path(str(self.xml_path))
        except Exception as err:
            raise SceneError(f"scene {self.name!r}: cannot compile {self.xml_path}: {err}") from err

    @cached_property
    def model(self) -> mujoco.MjModel:
        return self.compile()


def list_scenes(split: str) -> list[str]:
    if split not in SPLITS:
        raise SceneError(f"unknown split {split!r}; splits are {', '.join(SPLITS)}")
    return sorted(p.stem for p in (SCENES_DIR / split).glob("*.xml"))


def _read_meta(path: Path) -> dict:
    try:
        meta = json.loads(path.read_text())
    except FileNotFoundError as err:
        raise SceneError(f"scene description {path} is missing") from err
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise SceneError(f"scene description {path} is corrupt: {err}") from err
    missing = [k for k in REQUIRED_KEYS if not isinstance(meta, dict) or k not in meta]
    if missing:
        raise SceneError(f"scene description {path} lacks {', '.join(missing)}")
    for i, obj in enumerate(meta["objects"]):
        lacking = [k for k in OBJECT_KEYS if k not in obj]
        if lacking:
            raise SceneError(f"scene description {path}: object {i} lacks {', '.join(lacking)}")
    return meta


def load_scene(name: str | Path, split: str | None = None) -> Scene:
    """A scene by name (searched in the split, or in every split) or by the path of its XML."""
    path = Path(name)
    if path.suffix == ".xml":
        if not path.is_file():
            raise SceneError(f"scene file {path} does not exist")
        return Scene(path.stem, path, _read_meta(path.with_suffix(".json")))
    splits = SPLITS if split is None else (split,)
    for s in splits:
        if s not in SPLITS:
            raise SceneError(f"unknown split {s!r}; splits are {', '.join(SPLITS)}")
        xml = SCENES_DIR / s / f"{name}.xml"
        if xml.is_file():
            return Scene(str(name), xml, _read_meta(xml.with_suffix(".json")), s)
    known = {s: list_scenes(s) for s in splits}
    listing = "; ".join(f"{s}: {', '.join(v) or '(none)'}" for s, v in known.items())
    raise SceneError(f"unknown scene {name!r}; known scenes are {listing}")
