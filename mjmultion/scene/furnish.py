"""Furniture placement by room-type rules (ProcTHOR-style, see shared/reference/anchors.md).

Each room gets its must-haves (bed in a bedroom; toilet and sink in a bathroom;
couch and tv in the living room; a kitchen run of fridge, counters, oven and sink)
and optional pieces drawn with fixed probabilities. Pieces go against walls, in
corners, or in groups (a dining table with chairs around it), always with
clearance for the robot between groups, never overlapping and never in front of
a door. Small objects (book, vase, cup, bottle, clock) stand on table and
counter tops.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mjmultion import assets as assetlib
from mjmultion.geometry import footprint_extent
from mjmultion.scene.floorplan import FloorPlan, Room

CLEARANCE = 0.45  # between groups: the robot (0.36 m wide) must pass
WALL_GAP = 0.02  # between a piece's back and its wall
FREE_WALL_MARGIN = 0.6  # free-standing groups keep this far from walls
DOOR_DEPTH = 1.0  # keep-out in front of a door, each side
DOOR_SIDE = 0.15  # keep-out beyond each jamb
CHAIR_GAP = 0.03  # between a dining chair's front and its table
SURFACE_CLASSES = ("book", "vase", "cup", "bottle", "clock")


class FurnishError(RuntimeError):
    """Furniture that could not be placed (no room for it)."""


@dataclass
class Placement:
    cls: str
    asset: str
    position: tuple[float, float, float]
    yaw: float
    size: tuple[float, float, float]
    room: int
    group: int
    on: int | None = None  # index of the supporting placement for surface objects

    def rect(self) -> tuple[float, float, float, float]:
        dx, dy = footprint_extent(self.size, self.yaw)
        x, y = self.position[0], self.position[1]
        return (x - dx / 2, y - dy / 2, x + dx / 2, y + dy / 2)


def _overlap(a, b, margin: float = 0.0) -> bool:
    return (a[0] - margin < b[2] and b[0] - margin < a[2]
            and a[1] - margin < b[3] and b[1] - margin < a[3])


def _inside(r, box, tol: float = 1e-6) -> bool:
    return r[0] >= box[0] - tol and r[1] >= box[1] - tol and r[2] <= box[2] + tol and r[3] <= box[3] + tol


def _front(p: Placement, depth: float = CLEARANCE) -> tuple[float, float, float, float]:
    """The strip in front of a piece (its +x side turned by yaw) that must stay inside the room."""
    x0, y0, x1, y1 = p.rect()
    fx, fy = round(np.cos(p.yaw)), round(np.sin(p.yaw))
    return (x0 + min(fx, 0) * depth, y0 + min(fy, 0) * depth, x1 + max(fx, 0) * depth, y1 + max(fy, 0) * depth)


# The yaw that turns an asset's front (+x) into the room, for each wall side.
WALL_YAW = {"west": 0.0, "east": np.pi, "south": np.pi / 2, "north": -np.pi / 2}


class RoomFurnisher:
    """Placement state of one room: interior, door keep-out zones, placed groups."""

    def __init__(self, plan: FloorPlan, room: Room, placed: list[Placement], rng: np.random.Generator):
        self.room, self.rng, self.placed = room, rng, placed
        self.box = room.interior()
        self.keepout = []
        for door in plan.doors:
            if room.index not in door.rooms:
                continue
            a, b = door.start - DOOR_SIDE, door.end + DOOR_SIDE
            if door.axis == "x":
                self.keepout.append((a, door.line - DOOR_DEPTH, b, door.line + DOOR_DEPTH))
            else:
                self.keepout.append((door.line - DOOR_DEPTH, a, door.line + DOOR_DEPTH, b))
        self._next_group = 1 + max((p.group for p in placed), default=0)

    def _fits(self, rects, group: int) -> bool:
        for r in rects:
            if not _inside(r, self.box) or any(_overlap(r, k) for k in self.keepout):
                return False
            for p in self.placed:
                if p.on is None and p.group != group and _overlap(r, p.rect(), CLEARANCE):
                    return False
        return True

    def new_group(self) -> int:
        self._next_group += 1
        return self._next_group - 1

    def _commit(self, items: list[Placement]) -> list[Placement]:
        self.placed.extend(items)
        return items

    def _make(self, asset: assetlib.Asset, x: float, y: float, yaw: float, group: int) -> Placement:
        return Placement(asset.cls, asset.name, (round(x, 4), round(y, 4), 0.0), float(yaw),
                         asset.size, self.room.index, group)

    def against_wall(self, asset, side: str | None = None, centered: bool = False,
                     tries: int = 30) -> Placement | None:
        x0, y0, x1, y1 = self.box
        for _ in range(tries):
            s = side or str(self.rng.choice(list(WALL_YAW)))
            yaw = WALL_YAW[s]
            dx, dy = footprint_extent(asset.size, yaw)
            depth = dx if s in ("west", "east") else dy
            along = (y0 + dy / 2, y1 - dy / 2) if s in ("west", "east") else (x0 + dx / 2, x1 - dx / 2)
            if along[1] < along[0]:
                continue
            t = (along[0] + along[1]) / 2 if centered else float(self.rng.uniform(*along))
            off = {"west": x0 + WALL_GAP + depth / 2, "east": x1 - WALL_GAP - depth / 2,
                   "south": y0 + WALL_GAP + depth / 2, "north": y1 - WALL_GAP - depth / 2}[s]
            x, y = (off, t) if s in ("west", "east") else (t, off)
            group = self.new_group()
            p = self._make(asset, x, y, yaw, group)
            if self._fits([p.rect()], group) and _inside(_front(p), self.box):
                return self._commit([p])[0]
            centered = False  # a centred spot that failed: try random ones
        return None

    def corner(self, asset, tries: int = 12) -> Placement | None:
        x0, y0, x1, y1 = self.box
        for _ in range(tries):
            yaw = float(self.rng.choice(list(WALL_YAW.values())))
            dx, dy = footprint_extent(asset.size, yaw)
            cx = x0 + 0.05 + dx / 2 if self.rng.random() < 0.5 else x1 - 0.05 - dx / 2
            cy = y0 + 0.05 + dy / 2 if self.rng.random() < 0.5 else y1 - 0.05 - dy / 2
            group = self.new_group()
            p = self._make(asset, cx, cy, yaw, group)
            if self._fits([p.rect()], group):
                return self._commit([p])[0]
        return self.against_wall(asset)

    def wall_run(self, items: list, tries: int = 20) -> list[Placement]:
        """Pieces side by side along one wall (a kitchen run); as many as fit, in order."""
        for _ in range(tries):
            s = str(self.rng.choice(list(WALL_YAW)))
            yaw = WALL_YAW[s]
            x0, y0, x1, y1 = self.box
            vertical = s in ("west", "east")
            lo, hi = (y0, y1) if vertical else (x0, x1)
            widths = [footprint_extent(a.size, yaw)[1 if vertical else 0] for a in items]
            total = sum(widths) + 0.01 * (len(items) - 1)
            if total > hi - lo:
                items = items[:-1]
                if not items:
                    return []
                continue
            t = float(self.rng.uniform(lo, hi - total))
            group = self.new_group()
            run = []
            for a, w in zip(items, widths):
                dx, dy = footprint_extent(a.size, yaw)
                depth = dx if vertical else dy
                off = {"west": x0 + WALL_GAP + depth / 2, "east": x1 - WALL_GAP - depth / 2,
                       "south": y0 + WALL_GAP + depth / 2, "north": y1 - WALL_GAP - depth / 2}[s]
                c = t + w / 2
                run.append(self._make(a, off if vertical else c, c if vertical else off, yaw, group))
                t += w + 0.01
            if self._fits([p.rect() for p in run], group):
                return self._commit(run)
        return []

    def dining_set(self, table, chairs: list, tries: int = 30) -> list[Placement]:
        """A table in the open with chairs around it, facing it; fewer chairs if need be."""
        for attempt in range(tries):
            n = max(1, len(chairs) - attempt // 8)
            yaw_t = float(self.rng.choice([0.0, np.pi / 2]))
            x0, y0, x1, y1 = self.box
            reach = max(table.size[0], table.size[1]) / 2 + 0.55 + FREE_WALL_MARGIN
            if x1 - x0 < 2 * reach - 0.6 or y1 - y0 < 2 * reach - 0.6:
                lo_x, hi_x = x0 + reach - 0.3, x1 - reach + 0.3
                lo_y, hi_y = y0 + reach - 0.3, y1 - reach + 0.3
            else:
                lo_x, hi_x, lo_y, hi_y = x0 + reach, x1 - reach, y0 + reach, y1 - reach
            if hi_x < lo_x or hi_y < lo_y:
                return []
            cx, cy = float(self.rng.uniform(lo_x, hi_x)), float(self.rng.uniform(lo_y, hi_y))
            group = self.new_group()
            items = [self._make(table, cx, cy, yaw_t, group)]
            hx, hy = table.size[0] / 2, table.size[1] / 2
            # slots in the table frame: (x, y, chair yaw) with the chair facing the table
            slots = [(-1, -0.5), (1, 0.5), (-1, 0.5), (1, -0.5)] if hy > 0.6 else [(-1, 0), (1, 0)]
            slots = [(sx * hx, f * hy, np.pi if sx > 0 else 0.0) for sx, f in slots]
            if len(slots) < n:
                slots += [(0.0, -hy, np.pi / 2), (0.0, hy, -np.pi / 2)]
            c, s = np.cos(yaw_t), np.sin(yaw_t)
            for chair, (lx, ly, lyaw) in zip(chairs[:n], slots):
                # pulled out just clear of the table: footprints never overlap
                push = chair.size[0] / 2 + CHAIR_GAP
                if abs(lx) > 0:
                    lx += np.sign(lx) * push
                else:
                    ly += np.sign(ly) * push
                items.append(self._make(chair, cx + c * lx - s * ly, cy + s * lx + c * ly,
                                        float(np.mod(lyaw + yaw_t + np.pi, 2 * np.pi) - np.pi), group))
            if self._fits([p.rect() for p in items], group):
                return self._commit(items)
        return []


def _pick(cls: str, rng) -> assetlib.Asset:
    options = assetlib.assets_for_class(cls)
    return options[int(rng.integers(len(options)))]


def _must(place, cls: str, rng, **kwargs) -> Placement | None:
    """Place a must-have: a drawn style first, then the other styles (a single bed fits where a double does not)."""
    options = assetlib.assets_for_class(cls)
    first = int(rng.integers(len(options)))
    for asset in options[first:] + options[:first]:
        p = place(asset, **kwargs)
        if p is not None:
            return p
    return None


def _furnish_room(plan, room, placed, rng, has_kitchen: bool) -> list[str]:
    """Place one room's furniture; returns the must-have classes that did not fit."""
    f = RoomFurnisher(plan, room, placed, rng)
    missing = []

    def need(p, cls):
        if not p:
            missing.append(cls)

    def maybe_plants(p_one, p_two):
        u = rng.random()
        for _ in range(2 if u < p_two else 1 if u < p_one + p_two else 0):
            f.corner(_pick("potted_plant", rng))

    def dining(p, n_lo=2, n_hi=4):
        if rng.random() < p:
            n = int(rng.integers(n_lo, n_hi + 1))
            chair = _pick("chair", rng)
            f.dining_set(_pick("dining_table", rng), [chair] * n)

    t = room.type
    if t == "living_room":
        couch = _must(f.against_wall, "couch", rng)
        need(couch, "couch")
        opposite = None
        if couch is not None:
            opposite = {0.0: "east", np.pi: "west", np.pi / 2: "north", -np.pi / 2: "south"}[couch.yaw]
        tv = f.against_wall(_pick("tv", rng), side=opposite, centered=True) or _must(f.against_wall, "tv", rng)
        need(tv, "tv")
        if rng.random() < 0.45:
            f.against_wall(_pick("couch", rng))
        if rng.random() < 0.7:
            f.against_wall(_pick("chair", rng))
        dining(0.35 if has_kitchen else 0.8)
        maybe_plants(0.55, 0.35)
    elif t == "kitchen":
        names = ["refrigerator", "counter", "oven", "sink"]
        if rng.random() < 0.5:
            names.append("counter")
        run = f.wall_run([_pick(n, rng) for n in names])
        need(run, "counter")
        dining(0.75)
        maybe_plants(0.3, 0.0)
    elif t == "bedroom":
        need(_must(f.against_wall, "bed", rng, centered=True), "bed")
        if rng.random() < 0.35:
            f.against_wall(_pick("tv", rng))
        if rng.random() < 0.6:
            f.against_wall(_pick("chair", rng))
        maybe_plants(0.35, 0.05)
    elif t == "bathroom":
        need(_must(f.against_wall, "toilet", rng), "toilet")
        need(_must(f.against_wall, "sink", rng), "sink")
        maybe_plants(0.15, 0.0)
    elif t == "hallway":
        maybe_plants(0.45, 0.15)
        if rng.random() < 0.3:
            f.against_wall(_pick("chair", rng))
    return missing


# Which rooms take an extra instance of a class asked for by the user, and how it is placed.
EXTRA_ROOMS = {"bed": ("bedroom",), "toilet": ("bathroom",), "sink": ("bathroom", "kitchen"),
               "oven": ("kitchen",), "refrigerator": ("kitchen",), "counter": ("kitchen",)}


def _place_extra(plan, placed, cls, rng) -> bool:
    rooms = [r for r in plan.rooms if r.type in EXTRA_ROOMS.get(cls, (r.type,))]
    for i in rng.permutation(len(rooms)):
        f = RoomFurnisher(plan, rooms[int(i)], placed, rng)
        asset = _pick(cls, rng)
        if asset.placement == "surface":
            if _place_on_surfaces(placed, [asset], rng, force=True):
                return True
            continue
        if asset.placement == "corner" and f.corner(asset):
            return True
        if asset.placement in ("wall", "free") and f.against_wall(asset):
            return True
    return False


def _place_on_surfaces(placed: list[Placement], small: list, rng, force: bool = False) -> int:
    """Stand small objects on table and counter tops; returns how many were placed."""
    index = assetlib.load_index()
    supports = [i for i, p in enumerate(placed) if p.on is None and index[p.asset].surface_height]
    count = 0
    for asset in small:
        for _ in range(20):
            if not supports:
                return count
            i = supports[int(rng.integers(len(supports)))]
            base = placed[i]
            r = base.rect()
            margin = 0.08 + max(asset.size[0], asset.size[1]) / 2
            if r[2] - r[0] < 2 * margin or r[3] - r[1] < 2 * margin:
                continue
            x, y = float(rng.uniform(r[0] + margin, r[2] - margin)), float(rng.uniform(r[1] + margin, r[3] - margin))
            yaw = float(rng.uniform(-np.pi, np.pi))
            p = Placement(asset.cls, asset.name, (round(x, 4), round(y, 4), index[base.asset].surface_height),
                          round(yaw, 4), asset.size, base.room, base.group, on=i)
            if any(q.on == i and _overlap(p.rect(), q.rect(), 0.03) for q in placed):
                continue
            placed.append(p)
            count += 1
            break
    return count


def furnish(plan: FloorPlan, rng: np.random.Generator, extra: dict[str, int] | None = None) -> list[Placement]:
    """All placements for a floor plan; raises FurnishError when a must-have does not fit."""
    placed: list[Placement] = []
    has_kitchen = any(r.type == "kitchen" for r in plan.rooms)
    for room in plan.rooms:
        missing = _furnish_room(plan, room, placed, rng, has_kitchen)
        if missing:
            raise FurnishError(f"no room for {', '.join(missing)} in {room.type} {room.name}")
    for cls, n in sorted((extra or {}).items()):
        for k in range(n):
            if not _place_extra(plan, placed, cls, rng):
                raise FurnishError(f"no room for extra {cls} ({k} of {n} placed)")
    n_small = int(rng.integers(2, 7))
    _place_on_surfaces(placed, [_pick(str(rng.choice(SURFACE_CLASSES)), rng) for _ in range(n_small)], rng)
    return placed
