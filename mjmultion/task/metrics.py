"""Episode metrics: the SAM paper's (Sec. IV), Habitat's SPL/SoftSPL and MultiON's Progress/PPL.

Per-episode values are fractions in [0, 1]; only ``summarize`` turns rates into
percentages, as the paper's tables show them.

``found_steps`` maps a target class -> the number of actions taken when it was
first found (0 = already found at the start, before any action); a class that is
absent or maps to None was not found. A class found at step s counts under a step
limit L iff s <= L (the limit is the number of actions allowed and a class found
by the L-th action counts), so ``truncate(found_steps, L)`` keeps the steps s <= L.

Path-efficiency ratios x / max(x, p) (G-SPL, SPL, PPL) have one 0/0 case: when the
optimal length x and the travelled length p are both 0 (the start already lies in
every success region and the robot did not move), the robot was exactly optimal
and the ratio is defined as 1.0. With x = 0 and p > 0 the ratio is 0 / p = 0.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field

import numpy as np


def _count_found(found_steps: Mapping, k: int) -> int:
    if int(k) != k or k < 1:
        raise ValueError(f"k must be a positive integer, got {k!r}")
    n = sum(1 for s in found_steps.values() if s is not None)
    if n > k:
        raise ValueError(f"{n} classes found but the episode has only k = {k} targets: {dict(found_steps)}")
    return n


def success(found_steps: Mapping, k: int) -> bool:
    """True iff every one of the k target classes was found."""
    return _count_found(found_steps, k) == k


def sub_success(found_steps: Mapping, k: int) -> float:
    """Fraction of the k target classes found (the paper's Sub-success, per episode)."""
    return _count_found(found_steps, k) / k


def _check_length(name: str, x: float, allow_inf: bool = False) -> float:
    x = float(x)
    if math.isnan(x) or x < 0 or (math.isinf(x) and not allow_inf):
        raise ValueError(f"{name} must be a finite length >= 0, got {x}")
    return x


def _efficiency(opt: float, p: float) -> float:
    """opt / max(opt, p), 1.0 when both are 0."""
    if opt == 0.0 and p == 0.0:
        return 1.0
    return opt / max(opt, p)


def _success_value(s) -> float:
    s = float(s)
    if s not in (0.0, 1.0):
        raise ValueError(f"success must be 0/1 or a bool, got {s}")
    return s


def g_spl(success: bool | float, g: float, p: float) -> float:
    """The paper's G-SPL for one episode (eq. 7): success * g / max(g, p).

    g: the shortest length that reaches every target class (shortest.shortest_visit_all);
    p: the length the robot travelled to find them all. g = p = 0 gives success * 1.0.
    An unsuccessful episode scores 0 whatever g is (g may then be inf).
    """
    s = _success_value(success)
    p = _check_length("p", p)
    g = _check_length("g", g, allow_inf=(s == 0.0))
    return 0.0 if s == 0.0 else _efficiency(g, p)


def spl(success: bool | float, d0: float, p: float) -> float:
    """Habitat's SPL: S * d0 / max(d0, p), with d0 the optimal length (0/0 -> S * 1.0)."""
    s = _success_value(success)
    p = _check_length("p", p)
    d0 = _check_length("d0", d0, allow_inf=(s == 0.0))
    return 0.0 if s == 0.0 else _efficiency(d0, p)


def soft_spl(d_final: float, d0: float, p: float) -> float:
    """Habitat's SoftSPL: max(0, 1 - d_T / d0) * d0 / max(d0, p).

    d_final (d_T): distance to the goal at the end; d0: at the start; p: travelled.
    d0 = 0 (start at the goal): the soft-success term is 1 if d_T = 0 and 0 otherwise,
    and the efficiency term is 1 only when p = 0, so the result is 1 iff d_T = p = 0.
    """
    d_final, d0, p = _check_length("d_final", d_final), _check_length("d0", d0), _check_length("p", p)
    if d0 == 0.0:
        return 1.0 if (d_final == 0.0 and p == 0.0) else 0.0
    return max(0.0, 1.0 - d_final / d0) * _efficiency(d0, p)


def progress(found_in_order_count: int, k: int) -> float:
    """MultiON's Progress: the fraction of the k goals found (in the given order)."""
    if int(k) != k or k < 1:
        raise ValueError(f"k must be a positive integer, got {k!r}")
    if not 0 <= found_in_order_count <= k:
        raise ValueError(f"found_in_order_count must be in [0, {k}], got {found_in_order_count}")
    return found_in_order_count / k


def ppl(progress: float, d: float, p: float) -> float:
    """MultiON's PPL: progress * d / max(d, p), d = the ordered optimal path length (0/0 -> 1)."""
    progress = float(progress)
    if not 0.0 <= progress <= 1.0:
        raise ValueError(f"progress must be in [0, 1], got {progress}")
    p = _check_length("p", p)
    d = _check_length("d", d, allow_inf=(progress == 0.0))
    return 0.0 if progress == 0.0 else progress * _efficiency(d, p)


STUCK_RADIUS = 0.5  # m: a stretch of steps that keeps the robot within this of where it began is "stuck"
STUCK_LONG = 100  # steps: a stuck stretch longer than this is counted (tables.md) and shown (the report)


def stuck_steps(positions, radius: float = STUCK_RADIUS) -> int:
    """The longest stretch of consecutive actions after which the robot was always within `radius`
    (net) of where the stretch began. positions: (n, >=2) x, y after the reset and after every action."""
    p = np.asarray(positions, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] < 2 or not np.all(np.isfinite(p[:, :2])):
        raise ValueError(f"positions must be an (n, 2) or (n, 3) array of finite numbers, got shape {p.shape}")
    n, best = len(p), 0
    for i in range(n - 1):
        if n - 1 - i <= best:
            break
        far = np.flatnonzero(np.hypot(*(p[i + 1:, :2] - p[i, :2]).T) >= radius)
        best = max(best, int(far[0]) if len(far) else n - 1 - i)
    return best


def found_order(found_steps: Mapping, targets: Sequence | None = None) -> tuple:
    """The classes in the order they were found (ties at one step keep the targets' order)."""
    rank = {c: i for i, c in enumerate(targets if targets is not None else found_steps)}
    hits = [(s, rank.get(c, len(rank)), c) for c, s in found_steps.items() if s is not None]
    return tuple(c for _, _, c in sorted(hits, key=lambda t: (t[0], t[1])))


def ordered_progress(found_order: Sequence, sequence: Sequence) -> int:
    """How many classes of ``sequence`` were found in that order before the first miss.

    E.g. sequence (a, b, c) found as (a, c, b) -> 1; found as (a, b) -> 2; as (b, a) -> 0.
    """
    n = 0
    for got, want in zip(found_order, sequence):
        if got != want:
            break
        n += 1
    return n


def truncate(found_steps: Mapping, limit: int) -> dict:
    """found_steps restricted to the classes found within ``limit`` actions (step <= limit)."""
    if int(limit) != limit or limit < 0:
        raise ValueError(f"limit must be an integer >= 0, got {limit!r}")
    return {c: s for c, s in found_steps.items() if s is not None and s <= limit}


@dataclass
class EpisodeResult:
    """One evaluated episode. Build with ``EpisodeResult.make`` (which computes the metrics).

    timesteps: actions taken (forward and turns; the episode ends when all classes are
    found or at the step limit); path_length: metres the base travelled (for a successful
    episode, up to the last find, the paper's p); g: the optimal multi-goal length.
    sequence / d_ordered: the class order a pre-sequenced agent was given and the
    shortest length that follows it; spl uses d_ordered when given and g otherwise.
    error: non-empty when the episode crashed (it then scores as a failure).
    """

    agent: str
    k: int
    scene: str
    episode_id: str
    targets: tuple
    found_steps: dict
    timesteps: int
    path_length: float
    g: float
    success: bool = False
    sub_success: float = 0.0
    g_spl: float = 0.0
    spl: float = 0.0
    found_order: tuple = ()
    sequence: tuple | None = None
    d_ordered: float | None = None
    error: str = ""
    extra: dict = field(default_factory=dict)

    @classmethod
    def make(cls, agent: str, k: int, scene: str, episode_id, targets: Sequence, found_steps: Mapping,
             timesteps: int, path_length: float, g: float, *, sequence: Sequence | None = None,
             d_ordered: float | None = None, error: str = "", extra: dict | None = None) -> EpisodeResult:
        targets = tuple(targets)
        if len(targets) != k:
            raise ValueError(f"k = {k} but {len(targets)} targets were given: {targets}")
        steps = {c: found_steps.get(c) for c in targets}
        unknown = set(found_steps) - set(targets)
        if unknown:
            raise ValueError(f"found_steps names classes that are not targets: {sorted(unknown)}")
        if error:
            ok, sub, gs, sp = False, 0.0, 0.0, 0.0
        else:
            ok, sub = success(steps, k), sub_success(steps, k)
            gs = g_spl(ok, g, path_length)
            sp = spl(ok, d_ordered if d_ordered is not None else g, path_length)
        return cls(agent=agent, k=int(k), scene=scene, episode_id=str(episode_id), targets=targets,
                   found_steps=steps, timesteps=int(timesteps), path_length=float(path_length), g=float(g),
                   success=ok, sub_success=sub, g_spl=gs, spl=sp,
                   found_order=found_order(steps, targets),
                   sequence=tuple(sequence) if sequence is not None else None,
                   d_ordered=None if d_ordered is None else float(d_ordered), error=error,
                   extra=dict(extra or {}))

    def to_dict(self) -> dict:
        d = asdict(self)
        d["targets"], d["found_order"] = list(self.targets), list(self.found_order)
        d["sequence"] = None if self.sequence is None else list(self.sequence)
        return d

    @classmethod
    def from_dict(cls, d: Mapping) -> EpisodeResult:
        d = dict(d)
        d["targets"], d["found_order"] = tuple(d["targets"]), tuple(d.get("found_order", ()))
        if d.get("sequence") is not None:
            d["sequence"] = tuple(d["sequence"])
        return cls(**d)


def truncate_result(result: EpisodeResult, limit: int) -> EpisodeResult:
    """The result the same run gives under a shorter step limit (Tables III/IV).

    An episode that found every class within ``limit`` actions is unchanged (runs end at
    the last find, so its timesteps and path_length are those of the cut). Otherwise it is
    a failure at the cut: success, G-SPL and SPL are 0, sub-success counts the classes
    found by step ``limit``, timesteps becomes min(timesteps, limit) and path_length,
    unknown at the cut, becomes NaN (summaries only average it over successes).
    """
    if result.error:
        return result
    if result.success and max(result.found_steps.values()) <= limit:
        return result
    steps = truncate(result.found_steps, limit)
    full = {c: steps.get(c) for c in result.targets}
    return EpisodeResult(
        agent=result.agent, k=result.k, scene=result.scene, episode_id=result.episode_id,
        targets=result.targets, found_steps=full, timesteps=min(result.timesteps, int(limit)),
        path_length=result.path_length if result.timesteps <= limit else math.nan, g=result.g,
        success=False, sub_success=sub_success(full, result.k), g_spl=0.0, spl=0.0,
        found_order=found_order(full, result.targets), sequence=result.sequence,
        d_ordered=result.d_ordered, error=result.error, extra=dict(result.extra))


def mean_se(values: Sequence[float]) -> tuple[float, float]:
    """Mean and standard error of the mean (NaN for fewer than two values): of paired differences."""
    if len(values) < 2:
        return float("nan"), float("nan")
    mean = sum(values) / len(values)
    sd = math.sqrt(sum((x - mean) ** 2 for x in values) / (len(values) - 1))
    return mean, sd / math.sqrt(len(values))


def summarize(results: Iterable[EpisodeResult]) -> dict:
    """The paper's table entries over a set of episodes.

    success, sub_success, g_spl, spl: percentages over all episodes (mean of the
    per-episode values x 100), crashed episodes counting 0. timesteps and path_length:
    means over the successful episodes only (the paper's Timesteps and Global path
    length are "to successfully complete" an episode); None when none succeeded.
    episodes: all episodes, crashed ones included; successes: how many succeeded;
    errors: how many crashed.
    """
    results = list(results)
    if not results:
        raise ValueError("summarize needs at least one episode result")
    n = len(results)
    good = [r for r in results if not r.error]
    wins = [r for r in good if r.success]

    def pct(attr: str) -> float:
        return 100.0 * sum(float(getattr(r, attr)) for r in good) / n

    return {
        "success": pct("success"),
        "sub_success": pct("sub_success"),
        "timesteps": sum(r.timesteps for r in wins) / len(wins) if wins else None,
        "path_length": sum(r.path_length for r in wins) / len(wins) if wins else None,
        "g_spl": pct("g_spl"),
        "spl": pct("spl"),
        "episodes": n,
        "successes": len(wins),
        "errors": n - len(good),
    }
