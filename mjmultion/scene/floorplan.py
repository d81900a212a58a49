"""Floor plans of real homes: a room programme laid out in strips along a corridor.

A home is drawn in two steps, both from the one generator:

1. **Programme** (`draw_programme`): 4-12 rooms: a living room, a kitchen, 1-4 bedrooms and
   1-3 bathrooms, then, as the home grows, a corridor (hallway), a dining room, a study and a
   utility room. Each room draws its floor area from a range typical of its type.
2. **Layout** (`layout`): rooms are rectangles in three strips (ProcTHOR's public/private zoning,
   shared/reference/anchors.md): a public strip (kitchen, dining room), a corridor strip and a
   private strip (bedrooms, bathrooms, study, utility), with the living room at one end spanning
   the public strip and the corridor, and often the private strip too. Strips of different
   lengths give L-shaped outlines; a room moved to the far end of the public strip, with the
   corridor's outer wall in between, gives a U. Small flats have no corridor: their private rooms
   open onto the living room and kitchen. The plan is then mirrored and turned at random.

Doors join rooms along a spanning tree grown from the living room through the public rooms and
the corridor (bathrooms last), plus a few extra doors between public rooms; the kitchen and
dining room are often open to the living room, and a corridor narrower than a door wall meets
the living room through an open arch.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

ROOM_TYPES = ("living_room", "kitchen", "dining_room", "bedroom", "bathroom", "hallway", "study", "utility")
PUBLIC = ("living_room", "kitchen", "dining_room", "hallway")
PRIVATE = ("bedroom", "bathroom", "study", "utility")
MIN_ROOMS, MAX_ROOMS = 4, 12
WALL_HEIGHT = 2.5
WALL_THICKNESS = 0.1
DOOR_WIDTH = 1.0  # the robot is 0.36 m wide
DOOR_HEIGHT = 2.1
MIN_DOOR_WALL = 1.5  # a shared wall must be this long to hold a door
MIN_ARCH_WALL = 1.1  # ... or this long for an open arch into a corridor
ARCH_INSET = 0.05  # an arch leaves this much wall at each end (>= 1.0 m wide)
OPEN_INSET = 0.25  # a wide opening (open kitchen) leaves this much
MAX_EXTENT = 16.0  # metres per side: the semantic map (34 m) covers the home from any start
MAX_AREA = 170.0  # m^2 of floor inside the wall centre lines
# Floor area drawn per room type (m^2), and the narrowest side it may have (m).
AREA = {"living_room": (16.0, 30.0), "kitchen": (7.0, 13.0), "dining_room": (9.0, 14.0),
        "bedroom": (9.0, 15.0), "bathroom": (3.6, 6.5), "study": (7.0, 10.0), "utility": (3.6, 6.0)}
MIN_SIDE = {"living_room": 3.2, "kitchen": 2.4, "dining_room": 2.8, "bedroom": 2.8, "bathroom": 1.7,
            "study": 2.4, "utility": 1.7, "hallway": 1.2}
MAX_WIDTH = {"living_room": 6.5, "kitchen": 4.5, "dining_room": 4.5, "bedroom": 4.8, "bathroom": 2.6,
             "study": 3.6, "utility": 2.4}
ROOM_COUNT_P = {4: 0.13, 5: 0.13, 6: 0.12, 7: 0.11, 8: 0.11, 9: 0.1, 10: 0.1, 11: 0.1, 12: 0.1}
GRID = 0.05  # room corners lie on this lattice (the navigable grid's cell)


class FloorPlanError(ValueError):
    """An impossible floor-plan request."""


@dataclass
class Room:
    index: int
    type: str
    rect: tuple[float, float, float, float]  # xmin, ymin, xmax, ymax of the wall centre lines

    @property
    def name(self) -> str:
        return f"room{self.index}"

    @property
    def area(self) -> float:
        x0, y0, x1, y1 = self.rect
        return (x1 - x0) * (y1 - y0)

    def interior(self, inset: float = WALL_THICKNESS / 2) -> tuple[float, float, float, float]:
        x0, y0, x1, y1 = self.rect
        return (x0 + inset, y0 + inset, x1 - inset, y1 - inset)

    def polygon(self) -> list[list[float]]:
        x0, y0, x1, y1 = self.rect
        return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


@dataclass
class WallSegment:
    """A straight wall on a grid line. axis 'x': along x at y = line; 'y': along y at x = line."""

    axis: str
    line: float
    start: float
    end: float
    rooms: tuple[int, int]  # room on the low side and on the high side (-1 = outside)


@dataclass
class Door:
    rooms: tuple[int, int]
    axis: str
    line: float
    start: float  # the gap along the wall
    end: float
    open: bool = False  # a wide opening without a header (open kitchen, arch into a corridor)

    @property
    def center(self) -> tuple[float, float]:
        mid = (self.start + self.end) / 2
        return (mid, self.line) if self.axis == "x" else (self.line, mid)

    @property
    def width(self) -> float:
        return self.end - self.start


@dataclass
class FloorPlan:
    rooms: list[Room]
    walls: list[WallSegment]
    doors: list[Door] = field(default_factory=list)
    outline: str = "rect"  # "rect" | "L" | "U": the shape of the home's outline

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        r = np.array([room.rect for room in self.rooms])
        return (float(r[:, 0].min()), float(r[:, 1].min()), float(r[:, 2].max()), float(r[:, 3].max()))

    @property
    def area(self) -> float:
        return float(sum(r.area for r in self.rooms))


# ---- programme -------------------------------------------------------------------------
def draw_room_count(rng: np.random.Generator) -> int:
    counts = sorted(ROOM_COUNT_P)
    return int(rng.choice(counts, p=np.array([ROOM_COUNT_P[c] for c in counts])))


def draw_programme(n_rooms: int, rng: np.random.Generator) -> list[str]:
    """Room types of a home with n_rooms rooms (4-12)."""
    if isinstance(n_rooms, bool) or not isinstance(n_rooms, (int, np.integer)) or \
            not MIN_ROOMS <= n_rooms <= MAX_ROOMS:
        raise FloorPlanError(f"a home has {MIN_ROOMS} to {MAX_ROOMS} rooms, not {n_rooms!r}")
    types = ["living_room", "kitchen", "bedroom", "bathroom"]
    if n_rooms >= 5 and (n_rooms >= 6 or rng.random() < 0.6):
        types.append("hallway")
    limits = {"bedroom": 4, "bathroom": 3, "dining_room": 1, "study": 1, "utility": 1}
    weights = {"bedroom": 3.0, "bathroom": 1.4, "dining_room": 1.6, "study": 1.0, "utility": 0.8}
    while len(types) < n_rooms:
        options = [t for t in weights if types.count(t) < limits[t]
                   and not (t == "bathroom" and types.count("bathroom") >= types.count("bedroom"))]
        p = np.array([weights[t] for t in options])
        types.append(options[int(rng.choice(len(options), p=p / p.sum()))])
    return types


# ---- layout ----------------------------------------------------------------------------
def _snap(v: float) -> float:
    return round(round(float(v) / GRID) * GRID, 4)


def _width(t: str, depth: float, rng: np.random.Generator) -> float:
    area = float(rng.uniform(*AREA[t]))
    return _snap(np.clip(area / depth, MIN_SIDE[t], MAX_WIDTH[t]))


def _run(types: list[str], x: float, depth: float, rng) -> list[tuple[str, float, float]]:
    """Rooms side by side from x: (type, x0, x1)."""
    out = []
    for t in types:
        w = _width(t, depth, rng)
        out.append((t, x, _snap(x + w)))
        x = _snap(x + w)
    return out


def layout(types: list[str], rng: np.random.Generator) -> list[tuple[str, tuple]] | None:
    """Room rectangles (type, rect) for a programme; None if they do not fit."""
    corridor = "hallway" in types
    private = [t for t in types if t in PRIVATE]
    public = [t for t in types if t in ("kitchen", "dining_room")]
    if not corridor and "utility" in private:  # in a small flat the washing machine sits by the kitchen
        private.remove("utility")
        public.append("utility")
    order = rng.permutation(len(private))
    private = [private[int(i)] for i in order]
    if len(public) > 1 and rng.random() < 0.3:
        public = public[::-1]  # dining room next to the living room, kitchen beyond

    big = len(types) >= 9
    d_pub = _snap(rng.uniform(4.4, 5.4) if big else rng.uniform(3.6, 5.0))
    d_cor = _snap(rng.uniform(1.2, 1.5)) if corridor else 0.0
    d_pri = _snap(rng.uniform(3.8, 4.6) if big else rng.uniform(3.0, 4.2))
    y_pri, y_cor, y_pub = 0.0, d_pri, _snap(d_pri + d_cor)
    top = _snap(y_pub + d_pub)
    full = rng.random() < (0.55 if corridor else 0.3)  # living room spans the private strip too
    living_depth = top if full else top - y_cor
    living_area = rng.uniform(*AREA["living_room"]) * (0.75 if len(types) <= 5 else 1.0)  # a flat's is smaller
    w_living = _snap(np.clip(living_area / living_depth, MIN_SIDE["living_room"],
                             MAX_WIDTH["living_room"]))
    x_pri = w_living if full else 0.0
    if corridor:  # balance the strips: private rooms cross to the public side of the corridor
        while len(private) > 1:
            len_pub = w_living + sum(float(np.mean(AREA[t])) / d_pub for t in public)
            len_pri = x_pri + sum(float(np.mean(AREA[t])) / d_pri for t in private)
            t = private[-1]
            if len_pri - len_pub < float(np.mean(AREA[t])) * (1 / d_pri + 1 / d_pub) / 2:
                break
            public.append(private.pop())
    pub = _run(public, w_living, d_pub, rng)
    pri = _run(private, x_pri, d_pri, rng)
    end_pub, end_pri = pub[-1][2], pri[-1][2] if pri else x_pri

    if corridor and len(pub) >= 2 and rng.random() < 0.35:
        # U: the public strip's last room moves on, leaving the corridor's outer wall in a notch
        gap = _snap(rng.uniform(1.6, 3.0))
        t, x0, x1 = pub[-1]
        pub[-1] = (t, _snap(x0 + gap), _snap(x1 + gap))
        end_pub = pub[-1][2]
    elif abs(end_pub - end_pri) < 1.0 or (abs(end_pub - end_pri) < 3.0 and rng.random() < 0.4):
        # square the outline: stretch the shorter strip's last room, within its type's limits
        strip = pub if end_pub < end_pri else pri
        t, x0, _ = strip[-1] if strip else (None, 0.0, 0.0)
        x1 = max(end_pub, end_pri)
        if t is not None and x1 - x0 <= MAX_WIDTH[t] + 1.0:
            strip[-1] = (t, x0, x1)
            end_pub = end_pri = x1
    rooms: list[tuple[str, tuple]] = [("living_room", (0.0, 0.0 if full else y_cor, w_living, top))]
    rooms += [(t, (x0, y_pub, x1, top)) for t, x0, x1 in pub]
    rooms += [(t, (x0, y_pri, x1, y_cor)) for t, x0, x1 in pri]  # y_cor == y_pub without a corridor
    if corridor:
        x_end = max(end_pub, end_pri)
        if x_end - w_living < 1.0:
            return None
        rooms.append(("hallway", (w_living, y_cor, x_end, y_pub)))
    xs = [r[1][2] for r in rooms]
    if max(max(xs), top) > MAX_EXTENT:
        return None
    return rooms


def _transform(rooms, rng):
    """Mirror and turn the plan at random (8 orientations), back into the positive quadrant."""
    flip_x, flip_y, swap = rng.random() < 0.5, rng.random() < 0.5, rng.random() < 0.5
    out = []
    for t, (x0, y0, x1, y1) in rooms:
        if swap:
            x0, y0, x1, y1 = y0, x0, y1, x1
        if flip_x:
            x0, x1 = -x1, -x0
        if flip_y:
            y0, y1 = -y1, -y0
        out.append((t, (x0, y0, x1, y1)))
    mx = min(r[0] for _, r in out)
    my = min(r[1] for _, r in out)
    return [(t, tuple(_snap(v - (mx if i % 2 == 0 else my)) + 0.0 for i, v in enumerate(r))) for t, r in out]


# ---- walls and doors ---------------------------------------------------------------------
def _owner(rooms: list[Room]):
    """The room owning each cell of the grid of all room edges, padded by one outside cell (-1)."""
    xs = sorted({v for r in rooms for v in (r.rect[0], r.rect[2])})
    ys = sorted({v for r in rooms for v in (r.rect[1], r.rect[3])})
    owner = np.full((len(ys) + 1, len(xs) + 1), -1)
    for r in rooms:
        c0, c1 = xs.index(r.rect[0]), xs.index(r.rect[2])
        r0, r1 = ys.index(r.rect[1]), ys.index(r.rect[3])
        owner[r0 + 1:r1 + 1, c0 + 1:c1 + 1] = r.index
    return owner, xs, ys


def outline_shape(rooms: list[Room]) -> str:
    """'rect', 'L' or 'U' by the number of concave corners of the home's outline (0, 1, 2 or more)."""
    inside = (_owner(rooms)[0] >= 0).astype(int)
    around = inside[:-1, :-1] + inside[1:, :-1] + inside[:-1, 1:] + inside[1:, 1:]
    concave = int((around == 3).sum())
    return "rect" if concave == 0 else "L" if concave == 1 else "U"


def _walls(rooms: list[Room]) -> list[WallSegment]:
    """Merge the cell edges between different owners into straight wall segments."""
    owner, xs, ys = _owner(rooms)
    walls = []
    for i, y in enumerate(ys):  # horizontal lines: cells below are row i, above row i + 1
        run = None
        for c in range(len(xs)):
            pair = (int(owner[i, c + 1]), int(owner[i + 1, c + 1])) if c < len(xs) - 1 else None
            if run and pair != run[0]:
                if run[0][0] != run[0][1]:
                    walls.append(WallSegment("x", y, xs[run[1]], xs[c], run[0]))
                run = None
            if pair is not None and run is None:
                run = (pair, c)
    for j, x in enumerate(xs):
        run = None
        for r in range(len(ys)):
            pair = (int(owner[r + 1, j]), int(owner[r + 1, j + 1])) if r < len(ys) - 1 else None
            if run and pair != run[0]:
                if run[0][0] != run[0][1]:
                    walls.append(WallSegment("y", x, ys[run[1]], ys[r], run[0]))
                run = None
            if pair is not None and run is None:
                run = (pair, r)
    return walls


def _connect(rooms: list[Room], walls: list[WallSegment], rng) -> list[Door] | None:
    """Doors along a spanning tree from the living room, plus extra doors between public rooms."""
    shared = {}
    for w in walls:
        a, b = w.rooms
        if a < 0 or b < 0:
            continue
        corridor = "hallway" in (rooms[a].type, rooms[b].type)
        if w.end - w.start >= MIN_DOOR_WALL or (corridor and w.end - w.start >= MIN_ARCH_WALL):
            key = (min(a, b), max(a, b))
            if key not in shared or (w.end - w.start) > (shared[key].end - shared[key].start):
                shared[key] = w
    start = next(r.index for r in rooms if r.type == "living_room")
    connected, edges = {start}, []
    expand_cost = {"living_room": 0.0, "hallway": 0.0, "kitchen": 0.5, "dining_room": 0.5, "study": 2.5,
                   "utility": 2.5, "bedroom": 2.0, "bathroom": 9.0}
    while len(connected) < len(rooms):
        best = None
        for (a, b) in shared:
            for u, v in ((a, b), (b, a)):
                if u in connected and v not in connected:
                    cost = expand_cost[rooms[u].type] + (1.0 if rooms[v].type == "bathroom" else 0.0)
                    cost += 0.3 * rng.random()
                    if best is None or cost < best[0]:
                        best = (cost, u, v)
        if best is None:
            return None
        _, u, v = best
        connected.add(v)
        edges.append((min(u, v), max(u, v)))
    for key in sorted(shared):
        a, b = key
        if key not in edges and rooms[a].type in PUBLIC and rooms[b].type in PUBLIC and rng.random() < 0.4:
            edges.append(key)
    doors = []
    open_p = {frozenset(("kitchen", "living_room")): 0.5, frozenset(("dining_room", "living_room")): 0.5,
              frozenset(("dining_room", "kitchen")): 0.35}
    for key in edges:
        w = shared[key]
        kinds = frozenset((rooms[key[0]].type, rooms[key[1]].type))
        length = w.end - w.start
        if length < MIN_DOOR_WALL or rng.random() < open_p.get(kinds, 0.0):
            inset = ARCH_INSET if length < MIN_DOOR_WALL else OPEN_INSET
            doors.append(Door(key, w.axis, w.line, _snap(w.start + inset), _snap(w.end - inset), open=True))
            continue
        lo, hi = w.start + 0.3 + DOOR_WIDTH / 2, w.end - 0.3 - DOOR_WIDTH / 2
        mid = float(rng.uniform(lo, hi)) if hi > lo else (w.start + w.end) / 2
        mid = round(mid, 3)
        doors.append(Door(key, w.axis, w.line, mid - DOOR_WIDTH / 2, mid + DOOR_WIDTH / 2))
    return doors


def generate_floorplan(rng: np.random.Generator, n_rooms: int | None = None,
                       max_tries: int = 200) -> FloorPlan:
    """A connected floor plan with n_rooms rooms (4-12, drawn when None)."""
    if n_rooms is None:
        n_rooms = draw_room_count(rng)
    types = draw_programme(n_rooms, rng)
    for _ in range(max_tries):
        laid = layout(types, rng)
        if laid is None:
            continue
        rooms = [Room(i, t, rect) for i, (t, rect) in enumerate(_transform(laid, rng))]
        if sum(r.area for r in rooms) > MAX_AREA:
            continue
        walls = _walls(rooms)
        doors = _connect(rooms, walls, rng)
        if doors is None:
            continue
        return FloorPlan(rooms, walls, doors, outline_shape(rooms))
    raise FloorPlanError(f"no valid floor plan with {n_rooms} rooms after {max_tries} tries")
