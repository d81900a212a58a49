"""Floor plans: rooms on a grid by recursive subdivision, typed, joined by doors.

ProcTHOR-style (see shared/reference/anchors.md): a rectangular outline of grid
cells 1.8-2.3 m wide is split into 3-8 rooms; room types are assigned by size and
shape; doors join rooms along a spanning tree grown from the living room (public
rooms first, bathrooms last) plus a few extra doors between public rooms; the
kitchen-living-room wall is often left open.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

ROOM_TYPES = ("living_room", "kitchen", "bedroom", "bathroom", "hallway")
PUBLIC = ("living_room", "kitchen", "hallway")
WALL_HEIGHT = 2.5
WALL_THICKNESS = 0.1
DOOR_WIDTH = 1.0  # >= 0.9 m, as the issue asks; the robot is 0.36 m wide
DOOR_HEIGHT = 2.1
MIN_DOOR_WALL = 1.5  # a shared wall must be this long to hold a door
MAX_EXTENT = 11.5  # metres; keeps an apartment inside SemExp's 24 m map from any start
# Smallest floor area per room type, m^2.
MIN_AREA = {"living_room": 9.0, "kitchen": 4.5, "bedroom": 6.0, "bathroom": 3.2, "hallway": 4.0}


class FloorPlanError(ValueError):
    """An impossible floor-plan request."""


class _NoSplit(Exception):
    """This outline cannot be cut into that many rooms (the generator draws again)."""


@dataclass
class Room:
    index: int
    type: str
    cells: tuple[int, int, int, int]  # c0, r0, c1, r1 (half-open) on the outline grid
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
    open: bool = False  # a wide opening without a header (kitchen / living room)

    @property
    def center(self) -> tuple[float, float]:
        mid = (self.start + self.end) / 2
        return (mid, self.line) if self.axis == "x" else (self.line, mid)

    @property
    def width(self) -> float:
        return self.end - self.start


@dataclass
class FloorPlan:
    cell_size: float
    cols: int
    rows: int
    rooms: list[Room]
    walls: list[WallSegment]
    doors: list[Door] = field(default_factory=list)

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        return (0.0, 0.0, self.cols * self.cell_size, self.rows * self.cell_size)


def room_types_for(n_rooms: int, rng: np.random.Generator) -> list[str]:
    if not 3 <= n_rooms <= 8:
        raise FloorPlanError(f"an apartment has 3 to 8 rooms, not {n_rooms}")
    types = ["living_room", "bedroom", "bathroom"] + (["kitchen"] if n_rooms >= 4 else [])
    extras = {"bedroom": 0.5, "bathroom": 0.2, "hallway": 0.3}
    limits = {"bedroom": 3, "bathroom": 2, "hallway": 1}
    while len(types) < n_rooms:
        options = [t for t in extras if types.count(t) < limits[t]]
        p = np.array([extras[t] for t in options])
        types.append(options[int(rng.choice(len(options), p=p / p.sum()))])
    return types


def _split(rect, n, rng, out):
    """Recursively split a cell rectangle into n rectangles (roughly proportional areas)."""
    c0, r0, c1, r1 = rect
    if n == 1:
        out.append(rect)
        return
    w, h = c1 - c0, r1 - r0
    n1 = int(rng.integers(1, n)) if n > 2 else 1
    choices = []
    for axis, length in (("v", w), ("h", h)):
        for k in range(1, length):
            a1 = k * (h if axis == "v" else w)
            a2 = w * h - a1
            if a1 >= n1 and a2 >= n - n1:
                err = abs(a1 / (w * h) - n1 / n)
                # prefer cutting across the longer side
                choices.append((err + (0.15 if length < max(w, h) else 0.0) + 0.1 * rng.random(), axis, k))
    if not choices:
        raise _NoSplit(f"cannot split {w}x{h} cells into {n} rooms")
    _, axis, k = min(choices)
    if axis == "v":
        _split((c0, r0, c0 + k, r1), n1, rng, out)
        _split((c0 + k, r0, c1, r1), n - n1, rng, out)
    else:
        _split((c0, r0, c1, r0 + k), n1, rng, out)
        _split((c0, r0 + k, c1, r1), n - n1, rng, out)


def _assign_types(leaves, types, rng) -> list[str] | None:
    """Room type per leaf, or None when the leaves cannot hold these room types."""
    order = sorted(range(len(leaves)), key=lambda i: (-_cells(leaves[i]), rng.random()))
    assigned: dict[int, str] = {}
    types = list(types)
    if "hallway" in types:
        types.remove("hallway")
        slim = [i for i in order if min(_dims(leaves[i])) == 1 and max(_dims(leaves[i])) >= 3]
        if slim:
            assigned[slim[0]] = "hallway"
            order.remove(slim[0])
        else:
            types.append("bedroom")
    # biggest first: living room, kitchen, bedrooms; bathrooms take the smallest
    ranked = sorted(types, key=["living_room", "kitchen", "bedroom", "bathroom"].index)
    for i, t in zip(order, ranked):
        assigned[i] = t
    return [assigned[i] for i in range(len(leaves))]


def _cells(rect) -> int:
    c0, r0, c1, r1 = rect
    return (c1 - c0) * (r1 - r0)


def _dims(rect) -> tuple[int, int]:
    c0, r0, c1, r1 = rect
    return (c1 - c0, r1 - r0)


def _walls(owner: np.ndarray, cs: float) -> list[WallSegment]:
    """Merge unit cell edges between different owners into straight wall segments."""
    rows, cols = owner.shape
    pad = np.full((rows + 2, cols + 2), -1)
    pad[1:-1, 1:-1] = owner
    walls = []
    for r in range(rows + 1):  # horizontal lines y = r * cs
        run = None
        for c in range(cols + 1):
            pair = (int(pad[r, c + 1]), int(pad[r + 1, c + 1])) if c < cols else None
            if run and pair != run[0]:
                if run[0][0] != run[0][1]:
                    walls.append(WallSegment("x", r * cs, run[1] * cs, c * cs, run[0]))
                run = None
            if pair is not None and run is None:
                run = (pair, c)
    for c in range(cols + 1):  # vertical lines x = c * cs
        run = None
        for r in range(rows + 1):
            pair = (int(pad[r + 1, c]), int(pad[r + 1, c + 1])) if r < rows else None
            if run and pair != run[0]:
                if run[0][0] != run[0][1]:
                    walls.append(WallSegment("y", c * cs, run[1] * cs, r * cs, run[0]))
                run = None
            if pair is not None and run is None:
                run = (pair, r)
    return walls


def _connect(rooms: list[Room], walls: list[WallSegment], rng) -> list[Door] | None:
    """Doors along a spanning tree from the living room, plus extra doors between public rooms."""
    shared = {}
    for w in walls:
        a, b = w.rooms
        if a >= 0 and b >= 0 and w.end - w.start >= MIN_DOOR_WALL:
            key = (min(a, b), max(a, b))
            if key not in shared or (w.end - w.start) > (shared[key].end - shared[key].start):
                shared[key] = w
    start = next(r.index for r in rooms if r.type == "living_room")
    connected, edges = {start}, []
    expand_cost = {"living_room": 0.0, "hallway": 0.0, "kitchen": 0.5, "bedroom": 2.0, "bathroom": 9.0}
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
    for key in edges:
        w = shared[key]
        kinds = {rooms[key[0]].type, rooms[key[1]].type}
        if kinds == {"kitchen", "living_room"} and rng.random() < 0.5:
            doors.append(Door(key, w.axis, w.line, w.start + 0.25, w.end - 0.25, open=True))
            continue
        lo, hi = w.start + 0.3 + DOOR_WIDTH / 2, w.end - 0.3 - DOOR_WIDTH / 2
        mid = float(rng.uniform(lo, hi)) if hi > lo else (w.start + w.end) / 2
        mid = round(mid, 3)
        doors.append(Door(key, w.axis, w.line, mid - DOOR_WIDTH / 2, mid + DOOR_WIDTH / 2))
    return doors


def draw_room_count(rng: np.random.Generator) -> int:
    return int(rng.choice([3, 4, 5, 6, 7, 8], p=[0.1, 0.2, 0.25, 0.2, 0.15, 0.1]))


def generate_floorplan(rng: np.random.Generator, n_rooms: int | None = None,
                       max_tries: int = 200) -> FloorPlan:
    """A connected floor plan with n_rooms rooms (3..8, drawn when None)."""
    if n_rooms is None:
        n_rooms = draw_room_count(rng)
    types = room_types_for(n_rooms, rng)
    for _ in range(max_tries):
        cs = round(float(rng.uniform(1.8, 2.3)), 2)
        target = int(round(sum({"living_room": 4, "kitchen": 2, "bedroom": 2.5, "bathroom": 1,
                                "hallway": 3}[t] for t in types) * rng.uniform(0.9, 1.15)))
        max_cells = int(MAX_EXTENT // cs)
        shapes = [(c, r) for c in range(2, max_cells + 1) for r in range(2, c + 1)
                  if n_rooms <= c * r and abs(c * r - target) <= 2]
        if not shapes:
            continue
        cols, rows = shapes[int(rng.integers(len(shapes)))]
        if rng.random() < 0.5:
            cols, rows = rows, cols
        leaves: list = []
        try:
            _split((0, 0, cols, rows), n_rooms, rng, leaves)
        except _NoSplit:
            continue
        room_types = _assign_types(leaves, types, rng)
        rooms = [Room(i, t, leaf, (leaf[0] * cs, leaf[1] * cs, leaf[2] * cs, leaf[3] * cs))
                 for i, (leaf, t) in enumerate(zip(leaves, room_types))]
        if any(r.area < MIN_AREA[r.type] for r in rooms):
            continue
        living = next(r for r in rooms if r.type == "living_room")
        if min(living.rect[2] - living.rect[0], living.rect[3] - living.rect[1]) < 2.9:
            continue
        owner = np.full((rows, cols), -1)
        for r in rooms:
            c0, r0, c1, r1 = r.cells
            owner[r0:r1, c0:c1] = r.index
        walls = _walls(owner, cs)
        doors = _connect(rooms, walls, rng)
        if doors is None:
            continue
        return FloorPlan(cs, cols, rows, rooms, walls, doors)
    raise FloorPlanError(f"no valid floor plan with {n_rooms} rooms after {max_tries} tries")
