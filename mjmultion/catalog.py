"""The object catalogue: the 16 classes of the paper's one-hot encoding.

Ids are stable integers 1..16 (0 means "no object": floor, walls, ceiling,
robot, background), so a label image holds catalogue ids directly. Multi-hot
vectors are float32 of length 16 in catalogue order: entry ``id - 1``.

The list follows SemExp's 15 categories (Chaplot et al. 2020, the
Object-Goal-Navigation repository) plus ``counter``, a kitchen must-have in
ProcTHOR's room rules, so that kitchens carry a surface for small objects.

Geom and body names carry the labels (dm_control style: everything by name):
``obj/<class>/<instance>/<part>`` for furniture, ``struct/...`` for walls,
floors and ceiling. Classes and instances always come from names.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

NUM_CLASSES = 16
NOTHING = 0  # label id of floor, walls, ceiling, robot and background


@dataclass(frozen=True)
class ObjectClass:
    id: int
    name: str  # the name used in files, CLI and geom names (snake_case)
    color: tuple[int, int, int]  # RGB for maps and pictures


# Order = SemExp's category order, then `counter`. Never reorder: ids are stable.
CLASSES: tuple[ObjectClass, ...] = (
    ObjectClass(1, "chair", (230, 25, 75)),
    ObjectClass(2, "couch", (60, 180, 75)),
    ObjectClass(3, "potted_plant", (34, 120, 34)),
    ObjectClass(4, "bed", (67, 99, 216)),
    ObjectClass(5, "toilet", (245, 130, 49)),
    ObjectClass(6, "tv", (145, 30, 180)),
    ObjectClass(7, "dining_table", (154, 99, 36)),
    ObjectClass(8, "oven", (128, 128, 0)),
    ObjectClass(9, "sink", (70, 240, 240)),
    ObjectClass(10, "refrigerator", (0, 128, 128)),
    ObjectClass(11, "book", (240, 50, 230)),
    ObjectClass(12, "clock", (255, 225, 25)),
    ObjectClass(13, "vase", (250, 190, 212)),
    ObjectClass(14, "cup", (220, 190, 255)),
    ObjectClass(15, "bottle", (170, 255, 195)),
    ObjectClass(16, "counter", (128, 0, 0)),
)

# The paper's (and SemExp's) six goal classes.
GOAL_CLASSES: tuple[str, ...] = ("chair", "couch", "potted_plant", "bed", "toilet", "tv")

# Colours for what is not an object, in pictures.
FLOOR_COLOR = (235, 235, 235)
WALL_COLOR = (60, 60, 60)
UNKNOWN_COLOR = (255, 255, 255)

_BY_NAME = {c.name: c for c in CLASSES}
# Spellings users type; resolved to the canonical names.
_ALIASES = {"potted plant": "potted_plant", "pottedplant": "potted_plant", "plant": "potted_plant",
            "sofa": "couch", "dining table": "dining_table", "table": "dining_table",
            "fridge": "refrigerator", "television": "tv", "tv_monitor": "tv"}


class UnknownClassError(ValueError):
    """A class name or id that is not in the catalogue."""


def class_by_name(name: str) -> ObjectClass:
    """Look up a class by name (case-insensitive; a few aliases such as 'sofa' accepted)."""
    key = str(name).strip().lower()
    key = _ALIASES.get(key, key)
    if key not in _BY_NAME:
        raise UnknownClassError(
            f"unknown object class {name!r}; known classes: {', '.join(c.name for c in CLASSES)}")
    return _BY_NAME[key]


def class_id(name: str) -> int:
    return class_by_name(name).id


def class_by_id(cid: int) -> ObjectClass:
    if isinstance(cid, bool) or not isinstance(cid, (int, np.integer)) or not 1 <= cid <= NUM_CLASSES:
        raise UnknownClassError(f"unknown class id {cid!r}; ids run from 1 to {NUM_CLASSES}")
    return CLASSES[int(cid) - 1]


def class_name(cid: int) -> str:
    return class_by_id(cid).name


def goal_class_ids() -> tuple[int, ...]:
    return tuple(class_id(n) for n in GOAL_CLASSES)


def multi_hot(names_or_ids) -> np.ndarray:
    """float32 vector of length 16, catalogue order, with 1 at each given class."""
    vec = np.zeros(NUM_CLASSES, dtype=np.float32)
    for item in names_or_ids:
        cid = class_id(item) if isinstance(item, str) else class_by_id(item).id
        vec[cid - 1] = 1.0
    return vec


def palette() -> np.ndarray:
    """uint8 (17, 3) colours indexed by label id; row 0 is the floor colour."""
    table = np.zeros((NUM_CLASSES + 1, 3), dtype=np.uint8)
    table[NOTHING] = FLOOR_COLOR
    for c in CLASSES:
        table[c.id] = c.color
    return table


# ---- names -----------------------------------------------------------------------------
OBJECT_PREFIX = "obj"
STRUCT_PREFIX = "struct"
CLUTTER_PREFIX = "clutter"  # furniture outside the catalogue: parse_object_name gives None, label 0


def object_prefix(cls: str, instance: int) -> str:
    """Name prefix of every body and geom of one object instance: 'obj/chair/2/'."""
    return f"{OBJECT_PREFIX}/{class_by_name(cls).name}/{int(instance)}/"


def clutter_prefix(kind: str, instance: int) -> str:
    """Name prefix of every body and geom of one clutter piece: 'clutter/wardrobe/0/'."""
    kind = str(kind).strip().lower()
    if not kind or "/" in kind:
        raise ValueError(f"bad clutter kind {kind!r}: expected a snake_case name such as 'wardrobe'")
    return f"{CLUTTER_PREFIX}/{kind}/{int(instance)}/"


def parse_object_name(name: str) -> tuple[int, int] | None:
    """(class id, instance) of a geom/body named 'obj/<class>/<instance>/...', else None."""
    parts = (name or "").split("/")
    if len(parts) < 3 or parts[0] != OBJECT_PREFIX:
        return None
    try:
        cid = class_id(parts[1])
    except UnknownClassError as err:
        raise UnknownClassError(f"object name {name!r} has class {parts[1]!r}, which is not in the catalogue "
                                f"({', '.join(c.name for c in CLASSES)})") from err
    try:
        return cid, int(parts[2])
    except ValueError as err:
        raise ValueError(f"malformed object name {name!r}: its instance {parts[2]!r} is not an integer "
                         "(expected 'obj/<class>/<instance>/<part>')") from err
