"""What goes in which room: ProcTHOR-style must-haves and optional pieces per room type.

Goal classes keep the priors of real homes, so that a learner has something to learn: beds only
in bedrooms, toilets only in bathrooms, couches and tvs mostly in the living room (a tv in some
bedrooms, a small couch in some studies), chairs in many rooms (dining sets, armchairs, desk
chairs), potted plants anywhere (in corners, on shelves and tables). Around them stands the
furniture a home has that the catalogue does not name (wardrobes, dressers, bookshelves, desks,
side tables, cabinets, lamps, rugs, bathtubs, showers, washing machines: labelled 0, as SemExp
labels what it does not know), and small objects (book, clock, vase, cup, bottle, small plants,
table lamps) on tops and shelves, so that views are cluttered and goals partly hidden.
"""

from __future__ import annotations

import numpy as np

from mjmultion import assets as assetlib
from mjmultion.scene.floorplan import FloorPlan
from mjmultion.scene.furnish import (
    FurnishError,
    Placement,
    RoomFurnisher,
    must,
    pick,
    place_on_surfaces,
)

# Small objects stood on tops and shelves, with weights, by room type.
SMALL = {
    "default": {"book": 3, "vase": 2, "cup": 1.5, "bottle": 1, "clock": 1, "potted_plant": 1.5},
    "kitchen": {"cup": 3, "bottle": 3, "vase": 1, "potted_plant": 1, "book": 0.5},
    "bathroom": {"bottle": 3, "cup": 1, "potted_plant": 1, "vase": 0.5},
    "study": {"book": 5, "clock": 1, "cup": 1, "potted_plant": 1, "vase": 0.5},
}
SMALL_PLANT = (2,)  # the potted_plant variant that stands on surfaces
LAMP_SUPPORTS = ("side_table", "desk", "dresser")
# How many small objects a support carries: (mean on its top, mean per open shelf).
LOAD = {"dining_table": (1.5, 0), "counter": (1.8, 0), "sink": (0.6, 0), "desk": (1.5, 0),
        "dresser": (1.5, 0), "side_table": (0.8, 0), "coffee_table": (1.5, 0), "cabinet": (1.2, 1.0),
        "bookshelf": (0.8, 1.6), "shelf": (0.6, 1.4), "washing_machine": (0.5, 0)}


def _maybe(rng, p: float) -> bool:
    return bool(rng.random() < p)


def _plants(f: RoomFurnisher, rng, p_one: float, p_two: float) -> None:
    u = rng.random()
    for _ in range(2 if u < p_two else 1 if u < p_one + p_two else 0):
        f.corner(pick("potted_plant", rng, variants=(0, 1)))


def _dining(f: RoomFurnisher, rng, n_lo: int, n_hi: int) -> list[Placement]:
    n = int(rng.integers(n_lo, n_hi + 1))
    chair = pick("chair", rng, variants=(0,)) if _maybe(rng, 0.7) else pick("chair", rng)
    return f.dining_set(pick("dining_table", rng), [chair] * n)


def _living_room(f, rng, ctx) -> list[str]:
    couch = must(f.against_wall, "couch", rng)
    if couch is None:
        return ["couch"]
    opposite = {0.0: "east", np.pi: "west", np.pi / 2: "north", -np.pi / 2: "south"}[couch.yaw]
    if _maybe(rng, 0.8):
        f.in_front(couch, pick("coffee_table", rng), 0.5)
    if _maybe(rng, 0.5):
        f.rug(pick("rug", rng), under=couch)
    for side in (-1, 1):
        if _maybe(rng, 0.45):
            f.beside(couch, pick("side_table", rng), side)
    tv = f.against_wall(pick("tv", rng), side=opposite, centered=True) or must(f.against_wall, "tv", rng)
    if tv is None:
        return ["tv"]
    if _maybe(rng, 0.35):
        f.against_wall(pick("couch", rng))
    for _ in range(int(rng.integers(0, 3))):
        f.against_wall(pick("chair", rng, variants=(1,)))  # armchairs
    if _maybe(rng, 0.5):
        f.against_wall(pick("bookshelf", rng))
    if _maybe(rng, 0.45):
        f.against_wall(pick("cabinet", rng, variants=(0,)))
    if _maybe(rng, 0.3):
        f.against_wall(pick("shelf", rng))
    if _maybe(rng, 0.5):
        f.corner(pick("floor_lamp", rng))
    if not ctx["dining_room"] and _maybe(rng, 0.35 if ctx["kitchen"] else 0.8):
        _dining(f, rng, 2, 4)
    _plants(f, rng, 0.5, 0.4)
    return []


def _kitchen(f, rng, ctx) -> list[str]:
    names = ["refrigerator", "counter", "oven", "sink"]
    if _maybe(rng, 0.6):
        names.append("counter")
    if not ctx["utility"] and _maybe(rng, 0.35):
        names.append("washing_machine")
    if not f.wall_run([pick(n, rng) for n in names]):
        return ["counter"]
    if _maybe(rng, 0.4):
        f.wall_run([pick("counter", rng), pick("cabinet", rng, variants=(1,))])
    if not ctx["dining_room"] and _maybe(rng, 0.6):
        _dining(f, rng, 2, 4)
    _plants(f, rng, 0.3, 0.0)
    return []


def _dining_room(f, rng, ctx) -> list[str]:
    table = _dining(f, rng, 4, 6) or _dining(f, rng, 2, 3)
    if not table:
        return ["dining_table"]
    if _maybe(rng, 0.35):
        f.rug(pick("rug", rng), under=table[0])
    if _maybe(rng, 0.7):
        f.against_wall(pick("cabinet", rng, variants=(0,)))
    if _maybe(rng, 0.35):
        f.against_wall(pick("bookshelf", rng) if _maybe(rng, 0.5) else pick("shelf", rng))
    if _maybe(rng, 0.3):
        f.corner(pick("floor_lamp", rng))
    _plants(f, rng, 0.5, 0.3)
    return []


def _bedroom(f, rng, ctx) -> list[str]:
    bed = must(f.against_wall, "bed", rng, centered=True)
    if bed is None:
        return ["bed"]
    for side in (-1, 1):
        if _maybe(rng, 0.75):
            f.beside(bed, pick("side_table", rng, variants=(0,)), side)
    if _maybe(rng, 0.4):
        f.rug(pick("rug", rng), under=bed)
    if _maybe(rng, 0.8):
        f.against_wall(pick("wardrobe", rng))
    if _maybe(rng, 0.5):
        f.against_wall(pick("dresser", rng))
    if _maybe(rng, 0.3):
        desk = f.against_wall(pick("desk", rng))
        if desk is not None:
            f.in_front(desk, pick("chair", rng, variants=(0, 2)), -0.12, facing=True)
    if _maybe(rng, 0.25):
        f.against_wall(pick("tv", rng))
    if _maybe(rng, 0.3):
        f.against_wall(pick("chair", rng, variants=(1,)))
    if _maybe(rng, 0.2):
        f.against_wall(pick("bookshelf", rng))
    if _maybe(rng, 0.25):
        f.corner(pick("floor_lamp", rng))
    _plants(f, rng, 0.3, 0.05)
    return []


def _bathroom(f, rng, ctx) -> list[str]:
    missing = []
    if must(f.against_wall, "toilet", rng) is None:
        missing.append("toilet")
    if must(f.against_wall, "sink", rng) is None:
        missing.append("sink")
    if _maybe(rng, 0.85):  # a bath where it fits, else a shower
        if f.against_wall(pick("bathtub", rng)) is None:
            f.corner(pick("shower", rng), oriented=True)
    if _maybe(rng, 0.4):
        f.against_wall(pick("cabinet", rng, variants=(1,)))
    if not ctx["utility"] and _maybe(rng, 0.25):
        f.against_wall(pick("washing_machine", rng))
    _plants(f, rng, 0.15, 0.0)
    return missing


def _study(f, rng, ctx) -> list[str]:
    desk = must(f.against_wall, "desk", rng)
    if desk is None:
        return ["desk"]
    f.in_front(desk, pick("chair", rng, variants=(2,)), -0.12, facing=True)
    if _maybe(rng, 0.9):
        f.against_wall(pick("bookshelf", rng))
    if _maybe(rng, 0.4):
        f.against_wall(pick("bookshelf", rng) if _maybe(rng, 0.5) else pick("shelf", rng))
    if _maybe(rng, 0.15):
        f.against_wall(pick("couch", rng, variants=(1,)))
    elif _maybe(rng, 0.35):
        f.against_wall(pick("chair", rng, variants=(1,)))
    if _maybe(rng, 0.3):
        f.against_wall(pick("cabinet", rng, variants=(0,)))
    if _maybe(rng, 0.5):
        f.corner(pick("floor_lamp", rng))
    _plants(f, rng, 0.5, 0.1)
    return []


def _utility(f, rng, ctx) -> list[str]:
    if f.against_wall(pick("washing_machine", rng)) is None:
        return ["washing_machine"]
    if _maybe(rng, 0.6):
        f.against_wall(pick("cabinet", rng, variants=(1,)))
    if _maybe(rng, 0.5):
        f.against_wall(pick("shelf", rng))
    if _maybe(rng, 0.3):
        f.against_wall(pick("sink", rng))
    _plants(f, rng, 0.2, 0.0)
    return []


def _hallway(f, rng, ctx) -> list[str]:
    narrow = min(f.size) < 1.4
    if _maybe(rng, 0.4):
        f.rug(pick("rug", rng, variants=(0,)))
    if not narrow and _maybe(rng, 0.35):
        f.against_wall(pick("cabinet", rng, variants=(0,)))
    if _maybe(rng, 0.3):
        f.against_wall(pick("shelf", rng))
    if _maybe(rng, 0.25):
        f.against_wall(pick("chair", rng, variants=(0,)))
    _plants(f, rng, 0.45, 0.2)
    return []


RULES = {"living_room": _living_room, "kitchen": _kitchen, "dining_room": _dining_room, "bedroom": _bedroom,
         "bathroom": _bathroom, "study": _study, "utility": _utility, "hallway": _hallway}
# Which rooms take an extra instance of a class asked for by the user.
EXTRA_ROOMS = {"bed": ("bedroom",), "toilet": ("bathroom",), "sink": ("bathroom", "kitchen", "utility"),
               "oven": ("kitchen",), "refrigerator": ("kitchen",), "counter": ("kitchen",)}


def _small_objects(placed: list[Placement], room_types: dict[int, str], rng) -> None:
    """Small objects on every support, a table lamp on some side tables, desks and dressers."""
    for i in range(len(placed)):
        base = placed[i]
        kind = base.cls
        if base.on is not None or kind not in LOAD:
            continue
        weights = SMALL.get(room_types[base.room], SMALL["default"])
        names, w = list(weights), np.array(list(weights.values()), dtype=float)
        top, per_shelf = LOAD[kind]
        shelves = len(assetlib.load_index()[base.asset].shelves)
        n = int(rng.poisson(top) + rng.poisson(per_shelf * shelves))
        small = []
        if kind in LAMP_SUPPORTS and _maybe(rng, 0.6):
            small.append(pick("table_lamp", rng))
        for _ in range(n):
            cls = names[int(rng.choice(len(names), p=w / w.sum()))]
            small.append(pick(cls, rng, variants=SMALL_PLANT) if cls == "potted_plant" else pick(cls, rng))
        place_on_surfaces(placed, i, small, rng)


def _place_extra(plan, placed, cls, rng) -> bool:
    rooms = [r for r in plan.rooms if r.type in EXTRA_ROOMS.get(cls, (r.type,))]
    for i in rng.permutation(len(rooms)):
        f = RoomFurnisher(plan, rooms[int(i)], placed, rng)
        asset = pick(cls, rng)
        if asset.placement == "surface":
            supports = [j for j, p in enumerate(placed) if p.on is None and p.cls in LOAD]
            for j in rng.permutation(len(supports)):
                if place_on_surfaces(placed, supports[int(j)], [asset], rng):
                    return True
            continue
        if asset.placement == "corner" and f.corner(asset):
            return True
        if asset.placement in ("wall", "free") and f.against_wall(asset):
            return True
    return False


def furnish_plan(plan: FloorPlan, rng: np.random.Generator, extra: dict[str, int] | None = None) -> list[Placement]:
    """All placements for a floor plan; raises FurnishError when a must-have does not fit."""
    placed: list[Placement] = []
    types = {r.type for r in plan.rooms}
    ctx = {"kitchen": "kitchen" in types, "dining_room": "dining_room" in types, "utility": "utility" in types}
    for room in plan.rooms:
        missing = RULES[room.type](RoomFurnisher(plan, room, placed, rng), rng, ctx)
        if missing:
            raise FurnishError(f"no room for {', '.join(missing)} in {room.type} {room.name}")
    for cls, n in sorted((extra or {}).items()):
        for k in range(n):
            if not _place_extra(plan, placed, cls, rng):
                raise FurnishError(f"no room for extra {cls} ({k} of {n} placed)")
    _small_objects(placed, {r.index: r.type for r in plan.rooms}, rng)
    return placed
