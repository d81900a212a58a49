"""Furniture placement: where a piece may go in a room (ProcTHOR-style, shared/reference/anchors.md).

`RoomFurnisher` holds one room's placement state and the ways a piece is placed: against a wall,
in a corner, beside or in front of another piece of its group (nightstands by a bed, a coffee
table before a couch, a chair at a desk), a kitchen run along one wall, a dining set in the open,
a rug on the floor. Groups keep `CLEARANCE` between them so the robot can pass, pieces against a
wall keep their front free, and nothing stands in front of a door. Small objects stand on table,
counter and cabinet tops and on open shelves (`place_on_surfaces`). What goes in which room is
`mjmultion.scene.room_rules`.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from mjmultion import assets as assetlib
from mjmultion.geometry import footprint_extent
from mjmultion.scene.floorplan import FloorPlan, Room

CLEARANCE = 0.45  # between groups: the robot (0.36 m wide) must pass
WALL_GAP = 0.02  # between a piece's back and its wall
FREE_WALL_MARGIN = 0.6  # free-standing groups keep this far from walls
MIN_WALL_GAP = 0.5  # ... and never less, in a narrow room (the robot is 0.36 m wide)
DOOR_DEPTH = 0.7  # keep-out in front of a door, each side (ProcTHOR pads 0.35 m)
OPEN_DEPTH = 0.45  # keep-out along a wide opening (an open kitchen): the robot passes anywhere along it
DOOR_SIDE = 0.15  # keep-out beyond each jamb
CHAIR_GAP = 0.03  # between a dining chair's front and its table
SURFACE_MARGIN = 0.04  # small objects keep this far inside a top's or shelf's edge


class FurnishError(RuntimeError):
    """Furniture that could not be placed (no room for it)."""


@dataclass
class Placement:
    cls: str  # catalogue class, or clutter kind for furniture outside the catalogue (labelled 0)
    asset: str
    position: tuple[float, float, float]
    yaw: float
    size: tuple[float, float, float]
    room: int
    group: int
    on: int | None = None  # index of the supporting placement for surface objects
    labelled: bool = True  # a catalogue class (obj/...) or clutter (clutter/..., label 0)
    floor: bool = False  # lies flat on the floor (a rug): never in anybody's way
    colors: tuple | None = None  # rgba per visual geom (a style drawn per piece); None: the asset's own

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


_WITHOUT: frozenset = frozenset()  # asset names left out of every draw (`without_assets`)


@contextmanager
def without_assets(names):
    """Furnish without these assets (mesh names such as "chair_2"): `generate_scene(exclude_assets=...)`
    uses it for apartments that never hold a held-out mesh. A class keeps at least one asset."""
    global _WITHOUT
    names = frozenset(names)
    unknown = sorted(names - set(assetlib.load_index()))
    if unknown:
        raise ValueError(f"unknown assets {', '.join(unknown)}; assets are {', '.join(sorted(assetlib.load_index()))}")
    for cls in {assetlib.load_index()[n].cls for n in names}:
        if all(a.name in names for a in assetlib.assets_for_class(cls)):
            raise ValueError(f"leaving out {', '.join(sorted(names))} leaves class {cls} no asset")
    before, _WITHOUT = _WITHOUT, names
    try:
        yield
    finally:
        _WITHOUT = before


def _options(kind: str) -> list:
    return [a for a in assetlib.assets_for_class(kind) if a.name not in _WITHOUT]


def pick(kind: str, rng: np.random.Generator, variants: tuple[int, ...] | None = None) -> assetlib.Asset:
    """A random style of a class or clutter kind (optionally among some variants)."""
    options = _options(kind)
    if variants is not None:
        options = [a for a in options if a.variant in variants] or options
    return options[int(rng.integers(len(options)))]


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
            depth = OPEN_DEPTH if door.open else DOOR_DEPTH
            if door.axis == "x":
                self.keepout.append((a, door.line - depth, b, door.line + depth))
            else:
                self.keepout.append((door.line - depth, a, door.line + depth, b))
        self._next_group = 1 + max((p.group for p in placed), default=0)

    @property
    def size(self) -> tuple[float, float]:
        x0, y0, x1, y1 = self.box
        return x1 - x0, y1 - y0

    def _fits(self, rects, group: int) -> bool:
        for r in rects:
            if not _inside(r, self.box) or any(_overlap(r, k) for k in self.keepout):
                return False
            for p in self.placed:
                if p.on is None and not p.floor and p.group != group and _overlap(r, p.rect(), CLEARANCE):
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
                         asset.size, self.room.index, group, labelled=asset.labelled,
                         floor=asset.placement == "floor")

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

    def corner(self, asset, tries: int = 12, oriented: bool = False) -> Placement | None:
        """In a corner; `oriented`: the asset's back (-x) and right (-y) sides against the walls (a shower)."""
        x0, y0, x1, y1 = self.box
        for _ in range(tries):
            east, north = self.rng.random() < 0.5, self.rng.random() < 0.5
            yaw = float(self.rng.choice(list(WALL_YAW.values())))
            if oriented:
                yaw = {(False, False): 0.0, (True, False): np.pi / 2, (True, True): np.pi,
                       (False, True): -np.pi / 2}[(east, north)]
            dx, dy = footprint_extent(asset.size, yaw)
            cx = x1 - 0.05 - dx / 2 if east else x0 + 0.05 + dx / 2
            cy = y1 - 0.05 - dy / 2 if north else y0 + 0.05 + dy / 2
            group = self.new_group()
            p = self._make(asset, cx, cy, yaw, group)
            if self._fits([p.rect()], group):
                return self._commit([p])[0]
        return self.against_wall(asset)

    def _relative(self, anchor: Placement, asset, along: float, ahead: float, turn: float) -> Placement:
        """A piece in anchor's group at (ahead, along) in the anchor's frame, turned by `turn`."""
        c, s = np.cos(anchor.yaw), np.sin(anchor.yaw)
        x = anchor.position[0] + c * ahead - s * along
        y = anchor.position[1] + s * ahead + c * along
        yaw = float(np.mod(anchor.yaw + turn + np.pi, 2 * np.pi) - np.pi)
        return self._make(asset, x, y, yaw, anchor.group)

    def beside(self, anchor: Placement, asset, side: int, gap: float = 0.05) -> Placement | None:
        """Next to anchor along its wall (side -1 / +1 of its width), backs flush: a nightstand by a bed."""
        along = side * (anchor.size[1] / 2 + gap + asset.size[1] / 2)
        p = self._relative(anchor, asset, along, (asset.size[0] - anchor.size[0]) / 2, 0.0)
        if self._fits([p.rect()], anchor.group) and _inside(_front(p), self.box):
            return self._commit([p])[0]
        return None

    def in_front(self, anchor: Placement, asset, distance: float, facing: bool = False) -> Placement | None:
        """`distance` in front of anchor (a coffee table before a couch; facing: a chair at a desk)."""
        ahead = anchor.size[0] / 2 + distance + asset.size[0] / 2
        p = self._relative(anchor, asset, 0.0, ahead, np.pi if facing else 0.0)
        if self._fits([p.rect()], anchor.group):
            return self._commit([p])[0]
        return None

    def rug(self, asset, under: Placement | None = None, tries: int = 10) -> Placement | None:
        """A rug under a piece (centred on it) or anywhere on the free floor; never over another rug."""
        x0, y0, x1, y1 = self.box
        for _ in range(tries):
            yaw = float(self.rng.choice([0.0, np.pi / 2])) if under is None else under.yaw
            dx, dy = footprint_extent(asset.size, yaw)
            if under is not None:
                cx, cy = under.position[0], under.position[1]
            elif x1 - x0 > dx + 0.2 and y1 - y0 > dy + 0.2:
                cx = float(self.rng.uniform(x0 + 0.1 + dx / 2, x1 - 0.1 - dx / 2))
                cy = float(self.rng.uniform(y0 + 0.1 + dy / 2, y1 - 0.1 - dy / 2))
            else:
                return None
            p = self._make(asset, cx, cy, yaw, self.new_group())
            if _inside(p.rect(), self.box) and not any(q.floor and _overlap(p.rect(), q.rect()) for q in self.placed):
                return self._commit([p])[0]
            under = None
        return None

    def wall_run(self, items: list, tries: int = 30) -> list[Placement]:
        """Pieces side by side along one wall (a kitchen run); as many as fit, in order."""
        for attempt in range(tries):
            if attempt and attempt % 6 == 0 and len(items) > 1:
                items = items[:-1]  # a shorter run fits between more doors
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
        """A table in the open with chairs around it, facing it; fewer chairs if need be.

        The set keeps FREE_WALL_MARGIN from the walls where the room allows, at least MIN_WALL_GAP.
        """
        x0, y0, x1, y1 = self.box
        for attempt in range(tries):
            n = max(1, len(chairs) - attempt // 8)
            yaw_t = float(self.rng.choice([0.0, np.pi / 2]))
            group = self.new_group()
            items = self._dining_items(table, chairs[:n], yaw_t, group)
            rects = np.array([p.rect() for p in items])
            lo, hi = rects[:, :2].min(0), rects[:, 2:].max(0)
            slack = np.array([x1 - x0, y1 - y0]) - (hi - lo)
            if np.any(slack < 0):
                continue
            margin = np.minimum(FREE_WALL_MARGIN, slack / 2)
            if np.any(margin < MIN_WALL_GAP):  # a gap the robot could only just squeeze through
                continue
            room = slack - 2 * margin  # where the set's low corner may go, beyond its margins
            cx = x0 + margin[0] + float(self.rng.uniform(0.0, max(room[0], 0.0))) - lo[0]
            cy = y0 + margin[1] + float(self.rng.uniform(0.0, max(room[1], 0.0))) - lo[1]
            for p in items:
                p.position = (round(p.position[0] + cx, 4), round(p.position[1] + cy, 4), 0.0)
            if self._fits([p.rect() for p in items], group):
                return self._commit(items)
        return []

    def _dining_items(self, table, chairs: list, yaw_t: float, group: int) -> list[Placement]:
        """A dining set centred on the origin: the table, then chairs pulled out just clear of it."""
        items = [self._make(table, 0.0, 0.0, yaw_t, group)]
        hx, hy = table.size[0] / 2, table.size[1] / 2
        # slots in the table frame: (x, y, chair yaw) with the chair facing the table
        slots = [(-1, -0.5), (1, 0.5), (-1, 0.5), (1, -0.5)] if hy > 0.6 else [(-1, 0), (1, 0)]
        slots = [(sx * hx, f * hy, np.pi if sx > 0 else 0.0) for sx, f in slots]
        if len(slots) < len(chairs):
            slots += [(0.0, -hy, np.pi / 2), (0.0, hy, -np.pi / 2)]
        c, s = np.cos(yaw_t), np.sin(yaw_t)
        for chair, (lx, ly, lyaw) in zip(chairs, slots):
            push = chair.size[0] / 2 + CHAIR_GAP  # footprints never overlap
            if abs(lx) > 0:
                lx += np.sign(lx) * push
            else:
                ly += np.sign(ly) * push
            items.append(self._make(chair, c * lx - s * ly, s * lx + c * ly,
                                    float(np.mod(lyaw + yaw_t + np.pi, 2 * np.pi) - np.pi), group))
        return items


def must(place, kind: str, rng, **kwargs) -> Placement | None:
    """Place a must-have: a drawn style first, then the other styles (a single bed fits where a double does not)."""
    options = _options(kind)
    first = int(rng.integers(len(options)))
    for asset in options[first:] + options[:first]:
        p = place(asset, **kwargs)
        if p is not None:
            return p
    return None


def support_levels(base: Placement) -> list[tuple[float, float]]:
    """(height, clearance) of each level of a support: its open shelves and its top (no limit)."""
    asset = assetlib.load_index()[base.asset]
    levels = [(float(z), float(clear)) for z, clear in asset.shelves]
    if asset.surface_height:
        levels.append((float(asset.surface_height), np.inf))
    return levels


def place_on_surfaces(placed: list[Placement], support: int, small: list, rng) -> int:
    """Stand small objects on one support's top or shelves; returns how many were placed."""
    base = placed[support]
    levels = support_levels(base)
    count = 0
    for asset in small:
        fits = [lv for lv in levels if lv[1] > asset.size[2] + 0.02]
        for _ in range(12 if fits else 0):
            z = fits[int(rng.integers(len(fits)))][0]
            # in the support's frame: inside its footprint, turned by a multiple of 90 deg on shelves
            turn = float(rng.uniform(-np.pi, np.pi)) if z == levels[-1][0] and np.isinf(levels[-1][1]) \
                else float(rng.choice([0.0, np.pi]))
            ex, ey = footprint_extent(asset.size, turn)
            hx = base.size[0] / 2 - SURFACE_MARGIN - ex / 2
            hy = base.size[1] / 2 - SURFACE_MARGIN - ey / 2
            if hx < 0 or hy < 0:
                break
            lx, ly = float(rng.uniform(-hx, hx)), float(rng.uniform(-hy, hy))
            c, s = np.cos(base.yaw), np.sin(base.yaw)
            x, y = base.position[0] + c * lx - s * ly, base.position[1] + s * lx + c * ly
            yaw = float(np.mod(base.yaw + turn + np.pi, 2 * np.pi) - np.pi)
            p = Placement(asset.cls, asset.name, (round(x, 4), round(y, 4), round(z, 4)), round(yaw, 4),
                          asset.size, base.room, base.group, on=support, labelled=asset.labelled)
            if any(q.on == support and abs(q.position[2] - z) < 1e-6 and _overlap(p.rect(), q.rect(), 0.03)
                   for q in placed):
                continue
            placed.append(p)
            count += 1
            break
    return count

