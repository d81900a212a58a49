import math

import numpy as np
import pytest

from mjmultion.task.metrics import (
    EpisodeResult,
    found_order,
    g_spl,
    ordered_progress,
    ppl,
    progress,
    soft_spl,
    spl,
    stuck_steps,
    sub_success,
    success,
    summarize,
    truncate,
    truncate_result,
)


def test_success_and_sub_success():
    steps = {"chair": 40, "bed": None, "tv": 120}
    assert not success(steps, 3)
    assert sub_success(steps, 3) == pytest.approx(2 / 3)
    assert success({"chair": 40, "tv": 120}, 2)
    assert sub_success({}, 2) == 0.0
    with pytest.raises(ValueError, match="k = 1"):
        success({"chair": 1, "tv": 2}, 1)
    with pytest.raises(ValueError, match="positive integer"):
        sub_success({}, 0)


def test_g_spl():
    assert g_spl(True, 8.0, 10.0) == pytest.approx(0.8)
    assert g_spl(1.0, 8.0, 7.5) == 1.0  # a path shorter than g (grid vs continuous) caps at 1
    assert g_spl(False, 8.0, 8.0) == 0.0
    assert g_spl(False, math.inf, 3.0) == 0.0
    # the 0/0 case: start inside every success region, robot did not move
    assert g_spl(True, 0.0, 0.0) == 1.0
    assert g_spl(False, 0.0, 0.0) == 0.0
    assert g_spl(True, 0.0, 2.0) == 0.0
    with pytest.raises(ValueError):
        g_spl(True, math.inf, 3.0)
    with pytest.raises(ValueError):
        g_spl(True, 1.0, -1.0)
    with pytest.raises(ValueError):
        g_spl(0.5, 1.0, 1.0)


def test_spl_soft_spl():
    assert spl(True, 5.0, 20.0) == pytest.approx(0.25)
    assert spl(False, 5.0, 5.0) == 0.0
    assert spl(True, 0.0, 0.0) == 1.0
    # stopped 1 m short of a goal 4 m away after walking 8 m
    assert soft_spl(1.0, 4.0, 8.0) == pytest.approx(0.75 * 0.5)
    assert soft_spl(6.0, 4.0, 8.0) == 0.0  # ended farther than it started
    assert soft_spl(0.0, 4.0, 2.0) == 1.0
    assert soft_spl(0.0, 0.0, 0.0) == 1.0
    assert soft_spl(0.5, 0.0, 0.0) == 0.0
    assert soft_spl(0.0, 0.0, 1.0) == 0.0


def test_progress_ppl_ordered_progress():
    assert progress(2, 3) == pytest.approx(2 / 3)
    assert ppl(2 / 3, 9.0, 12.0) == pytest.approx(2 / 3 * 0.75)
    assert ppl(0.0, math.inf, 12.0) == 0.0
    assert ppl(1.0, 0.0, 0.0) == 1.0
    seq = ("chair", "bed", "tv")
    assert ordered_progress(("chair", "bed", "tv"), seq) == 3
    assert ordered_progress(("chair", "tv", "bed"), seq) == 1
    assert ordered_progress(("chair", "bed"), seq) == 2
    assert ordered_progress(("bed", "chair"), seq) == 0
    assert ordered_progress((), seq) == 0
    with pytest.raises(ValueError):
        progress(4, 3)


def test_found_order_and_truncate():
    steps = {"chair": 300, "bed": 40, "tv": None, "couch": 40}
    assert found_order(steps) == ("bed", "couch", "chair")
    assert found_order(steps, targets=("couch", "bed", "chair", "tv")) == ("couch", "bed", "chair")
    assert truncate(steps, 300) == {"chair": 300, "bed": 40, "couch": 40}
    assert truncate(steps, 299) == {"bed": 40, "couch": 40}
    assert truncate(steps, 0) == {}
    with pytest.raises(ValueError):
        truncate(steps, -1)


def _ep(agent, found, timesteps, path, g, k=2, targets=("chair", "tv"), error="", **kw):
    return EpisodeResult.make(agent, k, "scene0", f"{agent}-{timesteps}", targets, found, timesteps, path, g,
                              error=error, **kw)


def test_episode_result_make():
    r = _ep("sam", {"chair": 30, "tv": 100}, 100, 12.0, 9.0)
    assert r.success and r.sub_success == 1.0
    assert r.g_spl == pytest.approx(0.75) and r.spl == pytest.approx(0.75)
    assert r.found_order == ("chair", "tv")
    assert r.found_steps == {"chair": 30, "tv": 100}
    # pre-sequenced: spl against the ordered optimal length
    r = _ep("psm", {"chair": 30, "tv": 100}, 100, 12.0, 9.0, sequence=("tv", "chair"), d_ordered=10.0)
    assert r.spl == pytest.approx(10.0 / 12.0) and r.g_spl == pytest.approx(0.75)
    r = _ep("sam", {"chair": 30}, 600, 40.0, 9.0)
    assert not r.success and r.sub_success == 0.5 and r.g_spl == 0.0
    assert r.found_steps == {"chair": 30, "tv": None}
    with pytest.raises(ValueError, match="not targets"):
        _ep("sam", {"bed": 3}, 600, 40.0, 9.0)
    with pytest.raises(ValueError, match="k = 3"):
        _ep("sam", {}, 600, 40.0, 9.0, k=3)
    assert EpisodeResult.from_dict(r.to_dict()) == r


def test_summarize():
    results = [
        _ep("sam", {"chair": 30, "tv": 100}, 100, 12.0, 9.0),  # success, g_spl 0.75
        _ep("sam", {"chair": 50, "tv": 200}, 200, 18.0, 9.0),  # success, g_spl 0.5
        _ep("sam", {"chair": 30}, 600, 40.0, 9.0),  # failure, sub 0.5
        _ep("sam", {}, 17, 1.0, 9.0, error="RuntimeError: boom"),  # crash
    ]
    s = summarize(results)
    assert s["episodes"] == 4 and s["errors"] == 1 and s["successes"] == 2
    assert s["success"] == pytest.approx(50.0)
    assert s["sub_success"] == pytest.approx(100 * (1 + 1 + 0.5 + 0) / 4)
    assert s["timesteps"] == pytest.approx(150.0)  # successful episodes only
    assert s["path_length"] == pytest.approx(15.0)
    assert s["g_spl"] == pytest.approx(100 * (0.75 + 0.5) / 4)
    assert s["spl"] == pytest.approx(100 * (0.75 + 0.5) / 4)
    s = summarize([results[2]])
    assert s["success"] == 0.0 and s["timesteps"] is None and s["path_length"] is None
    with pytest.raises(ValueError):
        summarize([])


def test_truncate_result_for_tables_3_and_4():
    results = [
        _ep("sam", {"chair": 30, "tv": 100}, 100, 12.0, 9.0),
        _ep("sam", {"chair": 50, "tv": 250}, 250, 18.0, 9.0),
        _ep("sam", {"chair": 210}, 600, 40.0, 9.0),
    ]
    cut = [truncate_result(r, 200) for r in results]
    assert cut[0] is results[0]
    assert not cut[1].success and cut[1].sub_success == 0.5 and cut[1].g_spl == 0.0
    assert cut[1].timesteps == 200 and math.isnan(cut[1].path_length)
    assert cut[2].sub_success == 0.0 and cut[2].found_order == ()
    s = summarize(cut)
    assert s["success"] == pytest.approx(100 / 3)
    assert s["sub_success"] == pytest.approx(100 * 1.5 / 3)
    assert s["timesteps"] == 100.0 and s["path_length"] == 12.0
    # the same runs at the full limit
    assert summarize([truncate_result(r, 600) for r in results]) == summarize(results)


def test_stuck_steps_is_the_longest_stretch_within_half_a_metre():
    # 3 steps out along x (0.25 m each), then 7 turns in place, then out again
    xs = [0.0, 0.25, 0.5, 0.75] + [0.75] * 7 + [1.0, 1.25, 1.5]
    poses = [[x, 2.0, 0.0] for x in xs]
    # from the first pose at x = 0.75 (after 3 actions): 7 turns and one step to x = 1.0 stay within
    # 0.5 m, the step to x = 1.25 does not: 8 actions (as from x = 0.5: the step to 0.75, 7 turns)
    assert stuck_steps(poses) == 8
    assert stuck_steps([[0, 0, 0]]) == 0
    assert stuck_steps(np.zeros((50, 3))) == 49  # never moved: every action of the episode
    wiggle = [[0.1 * (i % 2), 0.0] for i in range(30)] + [[5.0, 5.0]]
    assert stuck_steps(wiggle) == 29
    with pytest.raises(ValueError, match="positions"):
        stuck_steps([[0.0, float("nan")]])
