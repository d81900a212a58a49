import numpy as np
import pytest

from mjmultion.task import rewards
from mjmultion.task.rewards import decision_bonus, msemexp_reward, psm_reward, sam_reward, sam_reward_terms


def test_constants_are_the_papers():
    assert rewards.R_SUBGOAL == 2.0
    assert rewards.ALPHA_PROCESS == 0.1
    assert rewards.CNR == -0.01
    assert rewards.ALPHA_SEMEXP == 0.1


def test_one_closer_one_farther():
    # 0.25 m closer to the first class, 0.1 m farther from the second.
    t = sam_reward_terms([3.0, 2.0], [2.75, 2.1], [False, False])
    assert t["d_t"] == pytest.approx(0.15)
    assert t["n"] == 1 and t["N"] == 2
    assert t["subgoal"] == 0.0
    assert t["process"] == pytest.approx(0.65)
    assert t["cnr"] == -0.01
    assert t["total"] == pytest.approx(0.1 * 0.65 - 0.01)
    assert t["total"] == pytest.approx(0.055)
    assert sam_reward([3.0, 2.0], [2.75, 2.1], [False, False]) == t["total"]


def test_step_that_finds_a_class():
    # The first class's dtg drops from 1.2 to 0.95 (within d_s): found; the other is unchanged.
    t = sam_reward_terms([1.2, 4.0], [0.95, 4.0], [True, False])
    assert t["subgoal"] == 2.0
    assert t["d_t"] == pytest.approx(0.25)
    assert t["n"] == 1
    assert t["process"] == pytest.approx(0.75)
    assert t["total"] == pytest.approx(2.0 + 0.075 - 0.01)


def test_finding_two_classes_at_once_pays_the_indicator_once():
    t = sam_reward_terms([1.1, 1.2], [0.9, 1.0], [True, True])
    assert t["subgoal"] == 2.0
    assert t["process"] == pytest.approx(1.0 + 0.4)
    assert t["total"] == pytest.approx(2.0 + 0.14 - 0.01)


def test_no_change():
    t = sam_reward_terms([2.0, 3.0, 1.5], [2.0, 3.0, 1.5], [False] * 3)
    assert t["d_t"] == 0.0 and t["n"] == 0 and t["process"] == 0.0
    assert t["total"] == pytest.approx(-0.01)


def test_tiny_decrease_is_not_counted():
    t = sam_reward_terms([2.0], [2.0 - 1e-12], [False])
    assert t["n"] == 0


def test_all_three_decreasing():
    t = sam_reward_terms([3.0, 2.0, 5.0], [2.8, 1.9, 4.75], [False, False, False])
    assert t["d_t"] == pytest.approx(0.55)
    assert t["n"] == 3 and t["N"] == 3
    assert t["process"] == pytest.approx(1.55)
    assert t["total"] == pytest.approx(0.155 - 0.01)


def test_only_increases_give_negative_process():
    t = sam_reward_terms([2.0, 3.0], [2.2, 3.3], [False, False])
    assert t["n"] == 0
    assert t["process"] == pytest.approx(-0.5)
    assert t["total"] == pytest.approx(-0.05 - 0.01)


def test_single_remaining_class_and_scalars():
    assert sam_reward(2.0, 1.75, False) == pytest.approx(0.1 * (1.0 + 0.25) - 0.01)


def test_overrides():
    t = sam_reward_terms([1.0], [0.5], [True], r_subgoal=5.0, alpha_process=1.0, cnr=0.0)
    assert t["total"] == pytest.approx(5.0 + 1.0 + 0.5)


def test_process_bonus_weighs_the_n_over_N_term():
    t = sam_reward_terms([3.0, 2.0], [2.75, 2.1], [False, False], process_bonus=0.0)
    assert t["process"] == pytest.approx(0.15) and t["n"] == 1
    assert sam_reward([3.0, 2.0], [2.75, 2.1], [False, False], process_bonus=0.5) == pytest.approx(0.1 * 0.4 - 0.01)


def test_the_decision_bonus_pays_n_over_N_once_over_a_decision():
    # three classes at the decision's start: one nearer at its end, one found, one farther
    assert decision_bonus([3.0, 2.0, 4.0], [2.5, 9.0, 4.5], [False, True, False]) == pytest.approx(0.1 * 2 / 3)
    assert decision_bonus([3.0, 2.0], [3.0, 2.5], [False, False]) == 0.0
    assert decision_bonus([3.0], [1.0], [False], process_bonus=0.5, alpha_process=1.0) == pytest.approx(0.5)
    with pytest.raises(ValueError, match="shape"):
        decision_bonus([1.0, 2.0], [1.0, 2.0], [True])


def test_same_step_under_msemexp_and_psm():
    prev, now = [3.0, 2.0], [2.75, 2.1]
    assert msemexp_reward(prev, now) == pytest.approx(0.1 * 0.15)
    assert msemexp_reward(prev, now, alpha=1.0) == pytest.approx(0.15)
    # PSM only sees the current class of its sequence: the first here, then the second.
    kw = dict(r_subgoal=2.0, alpha=0.1, cnr=-0.01)
    assert psm_reward(3.0, 2.75, False, **kw) == pytest.approx(0.025 - 0.01)
    assert psm_reward(2.0, 2.1, False, **kw) == pytest.approx(-0.01 - 0.01)
    assert psm_reward(1.2, 0.95, True, **kw) == pytest.approx(2.0 + 0.025 - 0.01)


@pytest.mark.parametrize(
    "prev, now, found, match",
    [
        ([1.0, 2.0], [1.0], [False, False], "shape"),
        ([], [], [], "empty"),
        ([1.0, np.nan], [1.0, 2.0], [False, False], "NaN or infinite"),
        ([1.0, 2.0], [1.0, np.inf], [False, False], "NaN or infinite"),
        ([1.0, -0.5], [1.0, 2.0], [False, False], "negative"),
        ([1.0, 2.0], [1.0, 2.0], [False], "found has shape"),
        ([[1.0, 2.0]], [[1.0, 2.0]], [[False, False]], "1-D"),
    ],
)
def test_bad_input(prev, now, found, match):
    with pytest.raises(ValueError, match=match):
        sam_reward(prev, now, found)


def test_bad_input_other_rewards():
    with pytest.raises(ValueError, match="shape"):
        msemexp_reward([1.0, 2.0], [1.0])
    with pytest.raises(ValueError, match="negative"):
        psm_reward(-1.0, 1.0, False, r_subgoal=2.0, alpha=0.1, cnr=-0.01)
    with pytest.raises(ValueError, match="one distance"):
        psm_reward([1.0, 2.0], [1.0, 2.0], False, r_subgoal=2.0, alpha=0.1, cnr=-0.01)
