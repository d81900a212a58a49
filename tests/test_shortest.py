import heapq
import itertools
import math

import numpy as np
import pytest

from mjmultion.task.shortest import GridGraph, ordered_path_length, shortest_visit_all

RES = 0.05


# ---------------------------------------------------------------- a naive reference
def _naive_moves(nav):
    """16-connected moves, checked independently: sample the move's segment, thickened by a
    hair on both sides, and require every cell it touches to be navigable."""
    rows, cols = nav.shape
    deltas = [(dr, dc) for dr in range(-2, 3) for dc in range(-2, 3)
              if (dr, dc) != (0, 0) and max(abs(dr), abs(dc)) <= 2 and abs(dr) + abs(dc) <= 3
              and math.gcd(abs(dr), abs(dc)) == 1]
    assert len(deltas) == 16
    ts = np.linspace(0.0, 1.0, 201)
    nbrs = {}
    for r, c in zip(*np.nonzero(nav)):
        out = []
        for dr, dc in deltas:
            length = math.hypot(dr, dc)
            pr, pc = -dc / length * 1e-6, dr / length * 1e-6
            ok = True
            for side in (-1, 1):
                rr = np.floor(r + ts * dr + side * pr + 0.5).astype(int)
                cc = np.floor(c + ts * dc + side * pc + 0.5).astype(int)
                if (rr < 0).any() or (rr >= rows).any() or (cc < 0).any() or (cc >= cols).any():
                    ok = False
                    break
                if not nav[rr, cc].all():
                    ok = False
                    break
            if ok:
                out.append(((r + dr, c + dc), length * RES))
        nbrs[(r, c)] = out
    return nbrs


def _naive_field(nbrs, init):
    """Dijkstra with a heap seeded by {cell: initial cost}."""
    dist = dict(init)
    heap = [(d, cell) for cell, d in init.items()]
    heapq.heapify(heap)
    while heap:
        d, u = heapq.heappop(heap)
        if d > dist[u]:
            continue
        for v, w in nbrs[u]:
            if d + w < dist.get(v, math.inf):
                dist[v] = d + w
                heapq.heappush(heap, (d + w, v))
    return dist


def _naive_order_cost(nbrs, start, regions, order):
    field = _naive_field(nbrs, {start: 0.0})
    for c in order:
        cells = [tuple(x) for x in np.argwhere(regions[c])]
        init = {x: field[x] for x in cells if x in field}
        if not init:
            return math.inf
        if c == order[-1]:
            return min(init.values())
        field = _naive_field(nbrs, init)


def _largest_component(nav):
    from scipy import ndimage

    lab, _ = ndimage.label(nav, structure=np.ones((3, 3)))
    sizes = np.bincount(lab.ravel())
    sizes[0] = 0
    return lab == sizes.argmax()


def _disk(shape, r, c, radius):
    yy, xx = np.mgrid[: shape[0], : shape[1]]
    return (yy - r) ** 2 + (xx - c) ** 2 <= radius**2


# ---------------------------------------------------------------- tests
def test_empty_room_distances():
    nav = np.ones((60, 80), bool)
    g = GridGraph(nav, RES)
    f = g.distance_field((30, 40))
    assert f[30, 70] == pytest.approx(30 * RES)
    assert f[5, 40] == pytest.approx(25 * RES)
    assert f[10, 20] == pytest.approx(20 * math.sqrt(2) * RES)
    assert f[40, 60] == pytest.approx(10 * math.sqrt(5) * RES)
    rr, cc = np.mgrid[:60, :80]
    eu = np.hypot(rr - 30, cc - 40) * RES
    m = eu > 0
    ratio = f[m] / eu[m]
    assert ratio.min() >= 1.0 - 1e-12
    assert ratio.max() <= 1.03
    # the symmetric query
    assert g.distance((2, 3), (50, 71)) == pytest.approx(g.distance((50, 71), (2, 3)))


def test_no_corner_cutting():
    nav = np.ones((3, 3), bool)
    nav[0, 1] = False
    g = GridGraph(nav, 1.0)
    # (0,0) -> (1,1) diagonally would brush the blocked cell (0,1): go round via (1,0)
    assert g.distance((0, 0), (1, 1)) == pytest.approx(2.0)
    # knight move (0,0) -> (1,2) passes between (0,1) and (1,1): blocked (sqrt(5) if it were not)
    assert g.distance((0, 0), (1, 2)) == pytest.approx(3.0)
    # the knight move (0,0) -> (2,1) passes between (1,0) and (1,1): allowed
    assert g.distance((0, 0), (2, 1)) == pytest.approx(math.sqrt(5))
    nav = np.ones((3, 3), bool)
    nav[1, 1] = False
    g = GridGraph(nav, 1.0)
    assert g.distance((0, 0), (2, 2)) == pytest.approx(4.0)


def test_corridor_nearer_end_first():
    nav = np.zeros((5, 100), bool)
    nav[1:4, :] = True
    regions = {"far": np.zeros_like(nav), "near": np.zeros_like(nav)}
    regions["far"][1:4, 90:] = True
    regions["near"][1:4, :5] = True
    g = GridGraph(nav, RES)
    length, order = shortest_visit_all(g, (2, 30), regions)
    assert order == ("near", "far")
    assert length == pytest.approx((26 + 86) * RES)
    assert ordered_path_length(g, (2, 30), regions, ("far", "near")) == pytest.approx((60 + 86) * RES)
    assert ordered_path_length(g, (2, 30), regions, ("near", "far")) == pytest.approx(length)


def test_l_corridor_where_nearest_first_loses():
    # 1-cell-wide L: arm A goes right from the corner (10, 10), arm B/C goes down.
    nav = np.zeros((60, 40), bool)
    nav[10, 10:21] = True
    nav[10:51, 10] = True
    regions = {c: np.zeros_like(nav) for c in "ABC"}
    regions["A"][10, 20] = True  # 10 cells from the corner
    regions["B"][18, 10] = True  # 8 cells
    regions["C"][50, 10] = True  # 40 cells
    g = GridGraph(nav, RES)
    length, order = shortest_visit_all(g, (10, 10), regions)
    assert order == ("A", "B", "C")
    assert length == pytest.approx(60 * RES)
    # greedy nearest-first (B, A, C) costs 8 + 18 + 50
    assert ordered_path_length(g, (10, 10), regions, "BAC") == pytest.approx(76 * RES)


def test_region_containing_the_start():
    nav = np.ones((30, 30), bool)
    home = _disk(nav.shape, 5, 5, 3) & nav
    other = np.zeros_like(nav)
    other[5, 25] = True
    g = GridGraph(nav, RES)
    assert shortest_visit_all(g, (5, 5), {"home": home}) == (0.0, ("home",))
    length, order = shortest_visit_all(g, (5, 5), {"home": home, "other": other})
    assert order == ("home", "other")
    assert length == pytest.approx(20 * RES)
    assert ordered_path_length(g, (5, 5), {"home": home}, ["home"]) == 0.0


def test_unreachable_region():
    nav = np.ones((20, 41), bool)
    nav[:, 20] = False  # a wall splitting the room
    left, right = np.zeros_like(nav), np.zeros_like(nav)
    left[5, 5] = True
    right[5, 35] = True
    g = GridGraph(nav, RES)
    assert shortest_visit_all(g, (10, 10), {"left": left, "right": right}) == (math.inf, ())
    assert math.isinf(ordered_path_length(g, (10, 10), {"left": left, "right": right}, ["left", "right"]))
    assert math.isinf(g.distance((0, 0), (0, 40)))


def test_distance_field_initial_costs_and_limit():
    nav = np.ones((1, 30), bool)
    g = GridGraph(nav, 1.0)
    src = np.zeros_like(nav)
    src[0, [0, 20]] = True
    init = np.zeros(nav.shape)
    init[0, 0], init[0, 20] = 0.0, 7.0
    f = g.distance_field(src, initial=init)
    assert f[0, 10] == pytest.approx(10.0)
    assert f[0, 14] == pytest.approx(13.0)  # from 20: 7 + 6 beats 14
    assert f[0, 29] == pytest.approx(16.0)
    f = g.distance_field(src, initial=3.0)
    assert f[0, 10] == pytest.approx(13.0)
    init[0, 0] = np.inf  # an infinite initial cost removes that source
    f = g.distance_field(src, initial=init)
    assert f[0, 0] == pytest.approx(27.0)
    f = g.distance_field((0, 0), limit=5.5)
    assert f[0, 5] == pytest.approx(5.0) and math.isinf(f[0, 6])
    f = g.distance_field(src, initial=np.where(src, [[2.0]], 0.0) + np.arange(30)[None] * 0.1, limit=6.0)
    assert f[0, 3] == pytest.approx(5.0) and math.isinf(f[0, 5])


def test_k4_matches_brute_force_on_a_random_grid():
    rng = np.random.default_rng(7)
    nav = rng.random((22, 28)) > 0.22
    nav = _largest_component(nav)
    cells = np.argwhere(nav)
    start = tuple(int(v) for v in cells[rng.integers(len(cells))])
    regions = {}
    for name in ("chair", "bed", "tv", "toilet"):
        m = np.zeros_like(nav)
        for _ in range(int(rng.integers(1, 3))):  # one or two instances
            r, c = cells[rng.integers(len(cells))]
            m |= _disk(nav.shape, r, c, 2.5)
        regions[name] = m & nav
    g = GridGraph(nav, RES)
    nbrs = _naive_moves(nav)
    # the graph itself
    f = g.distance_field(start)
    ref = _naive_field(nbrs, {start: 0.0})
    for (r, c), d in ref.items():
        assert f[r, c] == pytest.approx(d, abs=1e-9)
    assert np.isinf(f[nav]).sum() == nav.sum() - len(ref)
    # every order, and the optimum
    costs = {o: _naive_order_cost(nbrs, start, regions, o) for o in itertools.permutations(regions)}
    for o, cost in costs.items():
        assert ordered_path_length(g, start, regions, o) == pytest.approx(cost, abs=1e-9)
    length, order = shortest_visit_all(g, start, regions)
    assert length == pytest.approx(min(costs.values()), abs=1e-9)
    assert costs[order] == pytest.approx(length, abs=1e-9)
    assert len(set(costs.values())) > 1  # the order matters on this grid


def test_invalid_input():
    nav = np.ones((10, 12), bool)
    nav[0, 0] = False
    g = GridGraph(nav, RES)
    reg = np.zeros_like(nav)
    reg[5, 5] = True
    with pytest.raises(ValueError, match="not navigable"):
        shortest_visit_all(g, (0, 0), {"a": reg})
    with pytest.raises(ValueError, match="outside the grid"):
        shortest_visit_all(g, (10, 3), {"a": reg})
    with pytest.raises(ValueError, match="no navigable cell"):
        shortest_visit_all(g, (3, 3), {"a": reg, "b": np.zeros_like(nav)})
    only_blocked = np.zeros_like(nav)
    only_blocked[0, 0] = True
    with pytest.raises(ValueError, match="no navigable cell"):
        shortest_visit_all(g, (3, 3), {"a": only_blocked})
    with pytest.raises(ValueError, match="shape"):
        shortest_visit_all(g, (3, 3), {"a": np.ones((10, 11), bool)})
    with pytest.raises(ValueError, match="bool"):
        shortest_visit_all(g, (3, 3), {"a": reg.astype(float)})
    with pytest.raises(ValueError, match="non-empty"):
        shortest_visit_all(g, (3, 3), {})
    with pytest.raises(ValueError, match="no region"):
        ordered_path_length(g, (3, 3), {"a": reg}, ["a", "b"])
    with pytest.raises(ValueError, match="repeats"):
        ordered_path_length(g, (3, 3), {"a": reg}, ["a", "a"])
    with pytest.raises(ValueError, match="2-D"):
        GridGraph(np.ones((2, 3, 4), bool), RES)
    with pytest.raises(ValueError, match="no navigable"):
        GridGraph(np.zeros((4, 4), bool), RES)
    with pytest.raises(ValueError, match="res"):
        GridGraph(nav, 0.0)
    with pytest.raises(ValueError, match="shape"):
        g.distance_field((3, 3), initial=np.zeros((3, 3)))
    with pytest.raises(ValueError, match="NaN"):
        g.distance_field(reg, initial=np.full(nav.shape, np.nan))


def test_apartment_sized_grid_k4():
    rng = np.random.default_rng(3)
    nav = np.ones((200, 240), bool)
    nav[:, 118:122] = False
    nav[60:80, 118:122] = True  # a door
    nav[98:102, :] = False
    nav[98:102, 30:50] = True
    nav[98:102, 180:200] = True
    for _ in range(25):
        r, c = rng.integers(0, 190), rng.integers(0, 230)
        nav[r:r + 10, c:c + 10] = False
    nav = _largest_component(nav)
    cells = np.argwhere(nav)
    regions = {}
    for name in ("chair", "bed", "tv", "toilet"):
        r, c = cells[rng.integers(len(cells))]
        regions[name] = _disk(nav.shape, r, c, 20) & nav
    start = tuple(int(v) for v in cells[rng.integers(len(cells))])
    g = GridGraph(nav, RES)
    length, order = shortest_visit_all(g, start, regions)
    assert math.isfinite(length) and sorted(order) == sorted(regions)
    # speed is measured by tools/bench.py, not asserted here
