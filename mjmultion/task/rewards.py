"""Per-step rewards: SAM's (the paper's eqs. 1-5), M-SemExp's (eq. 6) and a PSM one.

Pure functions of numbers. Distances are geodesic distances to the nearest
instance of each class ("dtg"), in metres, before and after one step. For SAM
and M-SemExp the arrays run over the N target classes that were still remaining
(not yet found) at the start of the step, N >= 1.
"""

from __future__ import annotations

import numpy as np

R_SUBGOAL = 2.0  # r_sub-goal, SAM paper Sec. III-C, eqs. (2)-(3): "we experimentally set r_sub-goal = 2"
ALPHA_PROCESS = 0.1  # alpha_process, SAM paper eq. (1): "scaling factor alpha_process = 0.1"
CNR = -0.01  # CNR, SAM paper eq. (1): the per-timestep cost, "currently -0.01"
# alpha_SemExp of the paper's eq. (6). The paper gives no value; SemExp (Chaplot et al. 2020,
# Object-Goal-Navigation) rewards 0.1 x the decrease of geodesic distance to the goal per step,
# so the M-SemExp baseline uses SemExp's coefficient.
ALPHA_SEMEXP = 0.1
DECREASE_TOL = 1e-9  # metres: a dtg counts as decreased (eq. 5's n) only when it drops by more than this


def _distances(name: str, value) -> np.ndarray:
    a = np.atleast_1d(np.asarray(value, dtype=np.float64))
    if a.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array over the remaining classes, got shape {a.shape}")
    if a.size == 0:
        raise ValueError(f"{name} is empty: at least one target class must remain (N >= 1)")
    if not np.isfinite(a).all():
        raise ValueError(f"{name} holds NaN or infinite distances: {a.tolist()}")
    if (a < 0).any():
        raise ValueError(f"{name} holds negative distances: {a.tolist()}")
    return a


def _pair(dtg_prev, dtg_now) -> tuple[np.ndarray, np.ndarray]:
    prev, now = _distances("dtg_prev", dtg_prev), _distances("dtg_now", dtg_now)
    if prev.shape != now.shape:
        raise ValueError(f"dtg_prev has shape {prev.shape} but dtg_now has shape {now.shape}")
    return prev, now


def _found(found, shape) -> np.ndarray:
    f = np.atleast_1d(np.asarray(found))
    if f.shape != shape:
        raise ValueError(f"found has shape {f.shape}, the distances have shape {shape}")
    if f.dtype != bool:
        if not np.isin(f, (0, 1)).all():
            raise ValueError(f"found must be bools, got {f.tolist()}")
        f = f.astype(bool)
    return f


def sam_reward_terms(dtg_prev, dtg_now, found, *, r_subgoal: float = R_SUBGOAL,
                     alpha_process: float = ALPHA_PROCESS, cnr: float = CNR, process_bonus: float = 1.0) -> dict:
    """The parts of SAM's reward for one step (eqs. 1-5).

    ``dtg_prev``, ``dtg_now``: distances (m) to the nearest instance of each of the N
    classes still remaining at the start of the step, before and after it;
    ``found``: bools over the same classes, which were found during this step.

    - subgoal = r_subgoal if any class was found in this step, else 0 (eqs. 2-3:
      an indicator, so finding two classes at once still pays r_subgoal once);
    - d_t = sum_i (dtg_prev_i - dtg_now_i) (eq. 4);
    - n = number of classes whose dtg decreased by more than DECREASE_TOL;
      process = n / N + d_t if n > 0 else d_t (eq. 5); ``process_bonus`` weighs the n / N term
      (1, the paper's; 0 leaves d_t alone, an ablation: n / N is paid at every step that brings the
      robot nearer any remaining class, a bonus for moving that a longer episode earns more of);
    - total = subgoal + alpha_process * process + cnr (eq. 1).

    Returns {"subgoal", "process", "d_t", "n", "N", "cnr", "total"}.
    """
    prev, now = _pair(dtg_prev, dtg_now)
    hit = _found(found, prev.shape)
    N = int(prev.size)
    d_t = float(np.sum(prev - now))
    n = int(np.count_nonzero(prev - now > DECREASE_TOL))
    process = float(process_bonus) * n / N + d_t if n > 0 else d_t
    subgoal = float(r_subgoal) if hit.any() else 0.0
    total = subgoal + float(alpha_process) * process + float(cnr)
    return {"subgoal": subgoal, "process": float(process), "d_t": d_t, "n": n, "N": N,
            "cnr": float(cnr), "total": float(total)}


def decision_bonus(dtg_prev, dtg_now, found, *, alpha_process: float = ALPHA_PROCESS,
                   process_bonus: float = 1.0) -> float:
    """Eq. (5)'s n / N paid once per long-term goal instead of at every step (an ablation, the
    learner's ``bonus_per="decision"``): alpha_process * process_bonus * n / N, where N is the number
    of classes remaining at the decision's start (``dtg_prev``, their distances then) and n those of
    them found during the decision (``found``) or nearer at its end (``dtg_now``; a found class's
    entry is not read). At most alpha_process per decision, less than the step cost of the decision's
    25 steps, so it no longer pays for moving; it still pays for nearing more classes at once.
    """
    prev, now = _pair(dtg_prev, dtg_now)
    hit = _found(found, prev.shape)
    n = int(np.count_nonzero(hit | (prev - now > DECREASE_TOL)))
    return float(alpha_process) * float(process_bonus) * n / prev.size


def sam_reward(dtg_prev, dtg_now, found, *, r_subgoal: float = R_SUBGOAL,
               alpha_process: float = ALPHA_PROCESS, cnr: float = CNR, process_bonus: float = 1.0) -> float:
    """SAM's reward for one step (eq. 1); see ``sam_reward_terms`` for the parts."""
    return sam_reward_terms(dtg_prev, dtg_now, found, r_subgoal=r_subgoal,
                            alpha_process=alpha_process, cnr=cnr, process_bonus=process_bonus)["total"]


def msemexp_reward(dtg_prev, dtg_now, *, alpha: float = ALPHA_SEMEXP) -> float:
    """M-SemExp's reward for one step (eq. 6): alpha * sum_i (dtg_prev_i - dtg_now_i).

    Over the N classes still remaining at the start of the step, as in eq. (4).
    No sub-goal term and no per-step cost: eq. (6) is the whole reward.
    """
    prev, now = _pair(dtg_prev, dtg_now)
    return float(alpha) * float(np.sum(prev - now))


def psm_reward(dtg_prev: float, dtg_now: float, found: bool, *, r_subgoal: float, alpha: float,
               cnr: float) -> float:
    """A pre-sequenced (PSM) step reward for the current class of the sequence only.

    r_subgoal if that class was found in this step, + alpha * (dtg_prev - dtg_now), + cnr.
    The paper gives no numbers for PSM's reward (its prior ON work), so the caller
    chooses them (R_SUBGOAL, ALPHA_PROCESS and CNR keep it comparable with SAM).
    """
    prev = _distances("dtg_prev", dtg_prev)
    now = _distances("dtg_now", dtg_now)
    if prev.size != 1 or now.size != 1:
        raise ValueError("psm_reward takes one distance each for dtg_prev and dtg_now (the current class)")
    hit = _found(found, (1,))
    return (float(r_subgoal) if hit[0] else 0.0) + float(alpha) * float(prev[0] - now[0]) + float(cnr)
