"""Exact shortest multi-goal path lengths on a navigable grid: the paper's g (eq. 7).

g is the length of the shortest path from the start that comes within d_s of one
instance of every target class, minimised over the order of the classes and the
choice of instances. Each class is given as its success region (a bool mask: the
navigable cells within d_s of any of its instances); a path reaches a class when
it passes through a cell of that region.

The graph (``GridGraph``) has one node per navigable cell and 16-connected moves:
the 4 orthogonal moves (length res), the 4 diagonal moves (sqrt(2) res) and the
8 knight moves (sqrt(5) res). A move is allowed only when the cells it sweeps
past are navigable too (both orthogonal neighbours of a diagonal move; the two
cells a knight move passes between), so paths never cut corners. Grid distances
are never shorter than the Euclidean distance and at most ~2.7% longer in open
space (the worst direction lies between two of the 16 move directions).

The multi-goal length is computed exactly on that graph, stage by stage. For a
fixed order (c1, ..., ck) let H_0 = distance from the start and
H_j(y) = min over x in region(c_j) of [H_{j-1}(x) + d(x, y)]: the cost of being at
y having reached c1..c_j in that order. The cost of the order is
min over region(c_k) of H_{k-1}; each H_j is one multi-source Dijkstra with
initial costs (a virtual source node joined to each region cell by an edge of
weight H_{j-1}(x), shifted to stay positive). Orders share prefixes, so the
search walks the tree of ordered prefixes (each prefix's field computed once),
and the last two stages collapse into
min over x in region(c_{k-1}) of [H_{k-2}(x) + D_{c_k}(x)] with D_c the plain
distance-to-region field, one per class. For k = 4 that is 21 Dijkstras instead
of 41. Passing through a later class's region early is allowed in every order;
minimising over all orders still gives the exact optimum, since the optimal path
reaches the classes in some order of first arrival.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

# (drow, dcol) of the 16 moves and, for each, the cells (relative to the move's
# start) that must be navigable besides the two end cells.
_ORTHO = [((0, 1), ()), ((1, 0), ()), ((0, -1), ()), ((-1, 0), ())]
_DIAG = [((dr, dc), ((dr, 0), (0, dc))) for dr in (-1, 1) for dc in (-1, 1)]
_KNIGHT = (
    # (dr, dc) with |dr| = 1, |dc| = 2: passes between (0, dc/2) and (dr, dc/2)
    [((dr, dc), ((0, dc // 2), (dr, dc // 2))) for dr in (-1, 1) for dc in (-2, 2)]
    # |dr| = 2, |dc| = 1: passes between (dr/2, 0) and (dr/2, dc)
    + [((dr, dc), ((dr // 2, 0), (dr // 2, dc))) for dr in (-2, 2) for dc in (-1, 1)]
)
MOVES: tuple = tuple(_ORTHO + _DIAG + _KNIGHT)

_SHIFT = 1.0  # metres added to every virtual-source edge so that none has weight 0


def _shifted(a: np.ndarray, dr: int, dc: int) -> np.ndarray:
    """b[r, c] = a[r + dr, c + dc], False outside the array."""
    out = np.zeros_like(a)
    rows, cols = a.shape
    r0, r1 = max(0, -dr), min(rows, rows - dr)
    c0, c1 = max(0, -dc), min(cols, cols - dc)
    if r0 < r1 and c0 < c1:
        out[r0:r1, c0:c1] = a[r0 + dr:r1 + dr, c0 + dc:c1 + dc]
    return out


class GridGraph:
    """The 16-connected graph of the navigable cells of one grid; build once, query many times.

    ``navigable`` is a 2-D bool array (rows, cols) in the shared grid convention
    (mjmultion.geometry), ``res`` the cell size in metres. Fields returned by
    ``distance_field`` are float64 (rows, cols) arrays in metres, inf where not
    navigable or not reachable.
    """

    def __init__(self, navigable, res: float):
        nav = np.asarray(navigable)
        if nav.ndim != 2:
            raise ValueError(f"navigable must be a 2-D array, got shape {nav.shape}")
        if nav.dtype != bool:
            if not np.isin(nav, (0, 1)).all():
                raise ValueError("navigable must be a bool array (or hold only 0 and 1)")
            nav = nav.astype(bool)
        if not nav.any():
            raise ValueError("navigable has no navigable cell")
        res = float(res)
        if not np.isfinite(res) or res <= 0:
            raise ValueError(f"res must be a positive number of metres, got {res}")
        self.navigable = nav.copy()
        self.navigable.flags.writeable = False
        self.shape: tuple[int, int] = nav.shape
        self.res = res
        self.index = np.full(nav.shape, -1, dtype=np.int64)
        self.index[nav] = np.arange(int(nav.sum()))
        self.cells = np.argwhere(nav)  # (n, 2) row, col of node i (row-major order)
        self.n = len(self.cells)

        src, dst, wts = [], [], []
        for (dr, dc), via in MOVES:
            ok = nav & _shifted(nav, dr, dc)
            for vr, vc in via:
                ok &= _shifted(nav, vr, vc)
            r, c = np.nonzero(ok)
            src.append(self.index[r, c])
            dst.append(self.index[r + dr, c + dc])
            wts.append(np.full(len(r), res * np.hypot(dr, dc)))
        src, dst, wts = np.concatenate(src), np.concatenate(dst), np.concatenate(wts)
        # Every move's reverse is also a move with the same swept cells: the graph is symmetric.
        graph = csr_matrix((wts, (src, dst)), shape=(self.n + 1, self.n + 1))
        graph.sort_indices()
        self.num_edges = graph.nnz
        self._indptr = graph.indptr.astype(np.int32 if graph.nnz < 2**31 - 2 * self.n else np.int64)
        self._indices = graph.indices.astype(self._indptr.dtype)
        self._data = graph.data.astype(np.float64)
        # The plain graph (n nodes + an isolated spare node n, used as the virtual source).
        self._csr = csr_matrix((self._data, self._indices, self._indptr), shape=(self.n + 1, self.n + 1))

    # ------------------------------------------------------------------ inputs
    def _cell_node(self, cell, what: str = "cell") -> int:
        try:
            r, c = (int(v) for v in cell)
        except (TypeError, ValueError):
            raise ValueError(f"{what} must be a (row, col) pair, got {cell!r}") from None
        if not (0 <= r < self.shape[0] and 0 <= c < self.shape[1]):
            raise ValueError(f"{what} {(r, c)} is outside the grid of shape {self.shape}")
        if not self.navigable[r, c]:
            raise ValueError(f"{what} {(r, c)} is not navigable")
        return int(self.index[r, c])

    def _mask_nodes(self, mask, what: str = "source mask") -> np.ndarray:
        m = np.asarray(mask)
        if m.shape != self.shape:
            raise ValueError(f"{what} has shape {m.shape}, the grid has shape {self.shape}")
        if m.dtype != bool:
            raise ValueError(f"{what} must be a bool array, got dtype {m.dtype}")
        nodes = self.index[m & self.navigable]
        if len(nodes) == 0:
            raise ValueError(f"{what} has no navigable cell")
        return nodes

    def _sources(self, sources, what: str = "sources") -> np.ndarray:
        if isinstance(sources, np.ndarray) and sources.ndim == 2:
            return self._mask_nodes(sources, what)
        return np.array([self._cell_node(sources, what)])

    def _to_grid(self, dist_nodes: np.ndarray) -> np.ndarray:
        out = np.full(self.shape, np.inf)
        out[self.navigable] = dist_nodes[: self.n]
        return out

    # ------------------------------------------------------------------ queries
    def distance_field(self, sources, initial=None, limit: float = np.inf) -> np.ndarray:
        """Distances (metres) from the nearest source, each source starting at its initial cost.

        ``sources``: a (row, col) navigable cell, or a bool mask of the grid's shape
        (cells of it that are not navigable are ignored; at least one must be navigable).
        ``initial``: None (all sources start at 0), a number, or a float array of the
        grid's shape whose values at the source cells are their starting costs
        (+inf allowed: that cell is then no source; NaN is not).
        ``limit``: optional bound; cells whose distance would exceed limit get inf
        (the search stops early). Returns float64 (rows, cols), inf where unreachable.
        field(y) = min over sources x of [initial(x) + d(x, y)].
        """
        nodes = self._sources(sources)
        if initial is None:
            init = np.zeros(len(nodes))
        elif np.ndim(initial) == 0:
            init = np.full(len(nodes), float(initial))
        else:
            ini = np.asarray(initial, dtype=np.float64)
            if ini.shape != self.shape:
                raise ValueError(f"initial has shape {ini.shape}, the grid has shape {self.shape}")
            init = ini[self.cells[nodes, 0], self.cells[nodes, 1]]
        if np.isnan(init).any() or (init == -np.inf).any():
            raise ValueError("initial costs must be numbers or +inf (no NaN, no -inf)")
        keep = np.isfinite(init)
        nodes, init = nodes[keep], init[keep]
        if len(nodes) == 0:
            return np.full(self.shape, np.inf)
        base = float(init.min())
        limit = float(limit)
        if np.all(init == base):
            # Equal starting costs: a plain multi-source search.
            d = dijkstra(self._csr, directed=True, indices=nodes, min_only=True,
                         limit=limit - base if np.isfinite(limit) else np.inf)
            return self._to_grid(d + base)
        # Virtual source = spare node n, joined to each source by an edge of weight
        # (initial - base + _SHIFT) > 0; every path from it uses exactly one such edge.
        nnz = len(self._indices)
        order = np.argsort(nodes)
        indptr = self._indptr.copy()
        indptr[-1] = nnz + len(nodes)
        indices = np.concatenate([self._indices, nodes[order].astype(self._indices.dtype)])
        data = np.concatenate([self._data, init[order] - base + _SHIFT])
        g = csr_matrix((data, indices, indptr), shape=(self.n + 1, self.n + 1))
        lim = limit - base + _SHIFT if np.isfinite(limit) else np.inf
        d = dijkstra(g, directed=True, indices=self.n, limit=lim)
        return self._to_grid(d - _SHIFT + base)

    def distance(self, a, b) -> float:
        """Grid distance (metres) between two navigable cells, inf if not connected."""
        field = self.distance_field(a)
        nb = self._cell_node(b, "b")
        return float(field[tuple(self.cells[nb])])


# ---------------------------------------------------------------------- multi-goal
def _region_nodes(graph: GridGraph, regions: Mapping, names: Sequence) -> dict:
    if not isinstance(regions, Mapping):
        raise ValueError("regions must be a dict: class name -> bool mask")
    out = {}
    for name in names:
        if name not in regions:
            raise ValueError(f"no region for class {name!r}; regions has {sorted(regions)}")
        m = np.asarray(regions[name])
        if m.shape != graph.shape:
            raise ValueError(f"region of {name!r} has shape {m.shape}, the grid has shape {graph.shape}")
        if m.dtype != bool:
            raise ValueError(f"region of {name!r} must be a bool array, got dtype {m.dtype}")
        if not (m & graph.navigable).any():
            raise ValueError(f"region of {name!r} has no navigable cell")
        out[name] = m & graph.navigable
    return out


def _min_on(field: np.ndarray, mask: np.ndarray) -> float:
    return float(field[mask].min())


def shortest_visit_all(graph: GridGraph, start, regions: Mapping) -> tuple[float, tuple]:
    """(g, order): the exact length of the shortest path from ``start`` through every region.

    ``start`` is a navigable (row, col); ``regions`` maps class name -> bool mask of
    the grid's shape (its success region). Minimises over all orders (k! of them;
    meant for k <= 4 or so) with shared prefixes. A region containing the start costs
    nothing. Returns g in metres and the optimal order as a tuple of class names
    (ties go to the earlier order in the permutations of the dict's key order);
    (inf, ()) if some class cannot be reached.
    """
    names = list(regions) if isinstance(regions, Mapping) else []
    if not names:
        raise ValueError("regions must be a non-empty dict: class name -> bool mask")
    graph._cell_node(start, "start")
    reg = _region_nodes(graph, regions, names)
    h0 = graph.distance_field(start)
    if any(not np.isfinite(_min_on(h0, reg[c])) for c in names):
        return np.inf, ()
    if len(names) == 1:
        return _min_on(h0, reg[names[0]]), (names[0],)
    to_region = {c: graph.distance_field(reg[c]) for c in names}
    best = [np.inf, ()]

    def offer(cost: float, order: tuple) -> None:
        if cost < best[0] - 1e-9:
            best[0], best[1] = cost, order

    def walk(prefix: tuple, field: np.ndarray) -> None:
        rest = [c for c in names if c not in prefix]
        if len(rest) == 2:
            for a, b in (rest, rest[::-1]):
                offer(_min_on(field + to_region[b], reg[a]), prefix + (a, b))
            return
        for a in rest:
            if not np.isfinite(_min_on(field, reg[a])):
                continue
            walk(prefix + (a,), graph.distance_field(reg[a], initial=field))

    walk((), h0)
    return float(best[0]), tuple(best[1])


def ordered_path_length(graph: GridGraph, start, regions: Mapping, order: Sequence) -> float:
    """Length (metres) of the shortest path from ``start`` that reaches the classes in ``order``.

    For pre-sequenced evaluation (PSM, MultiON's SPL and PPL). ``order`` lists distinct
    class names, each a key of ``regions`` (other keys are ignored); a class counts as
    reached at its first visit in the sequence (passing through a later class's region
    early does no harm). inf if some class cannot be reached.
    """
    order = list(order)
    if not order:
        raise ValueError("order must name at least one class")
    if len(set(order)) != len(order):
        raise ValueError(f"order repeats a class: {order}")
    graph._cell_node(start, "start")
    reg = _region_nodes(graph, regions, order)
    field = graph.distance_field(start)
    for c in order[:-1]:
        if not np.isfinite(_min_on(field, reg[c])):
            return np.inf
        field = graph.distance_field(reg[c], initial=field)
    return _min_on(field, reg[order[-1]])

