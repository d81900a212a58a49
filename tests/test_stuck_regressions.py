"""Episodes the fuzz (`mjmultion fuzz`, docs/evaluation.md) found stuck, replayed as its listed command
does: the apartment is generated from its seed here, the agent and episode drawn as the evaluation drew
them. With the navigator of before (collision marks forgotten after 8 stalled forwards, a goal out of
reach pushed at for ever) each of them held the robot within 0.5 m for more than 100 steps."""

from __future__ import annotations

import pytest

from mjmultion.evaluation.rollout import rollout
from mjmultion.task.metrics import STUCK_LONG, stuck_steps


def replay(tmp_path, agent: str, seed: int, episode: int, max_steps: int) -> dict:
    return rollout(agent, f"procedural:{seed}", 3, episode=episode, seed=0, out=tmp_path, video=False,
                   max_steps=max_steps)


def test_sam_no_longer_pushes_at_a_wall_towards_a_goal_out_of_reach(tmp_path):
    # procedural:7000042 3-ON #0: before, the robot stood within 0.5 m from step 110 to step 224,
    # pushing at a wall towards a goal it could not reach on the map (its marks forgotten every 8
    # stalls). Giving such goals up, it was out at step 170 and done at 302; planning once more on the
    # thinly dilated map before giving up, it goes through the opening and finds all three by step 164
    rep = replay(tmp_path, "sam", 7000042, 0, max_steps=170)
    poses = rep["trajectory"].poses
    assert stuck_steps(poses) < 50  # before: 60 by step 170 (and 114 in all)
    assert rep["result"].success and len(poses) <= 171


@pytest.mark.slow
def test_sam_escapes_the_living_room_wall_it_pushed_at_for_587_steps(tmp_path):
    # procedural:7000026 3-ON #0: stuck from step 413 to the end (1000 steps) before; it now
    # finds all three targets
    rep = replay(tmp_path, "sam", 7000026, 0, max_steps=600)
    assert stuck_steps(rep["trajectory"].poses) <= STUCK_LONG
    assert rep["result"].success


@pytest.mark.slow
def test_sam_no_longer_circles_for_590_steps_in_the_bathroom_corridor(tmp_path):
    # procedural:7000067 3-ON #1: stuck for 590 steps before
    rep = replay(tmp_path, "sam", 7000067, 1, max_steps=700)
    assert stuck_steps(rep["trajectory"].poses) <= STUCK_LONG


@pytest.mark.slow
def test_the_explorer_goes_through_the_opening_the_dilation_closed(tmp_path):
    # Alderbrook 3-ON #27 (the test split): giving up the goal beyond an opening the 3-cell dilation
    # closed, then every goal whose nearest reachable cell was that failed push, the explorer lost the
    # potted plant in 1,000 steps (35 goals given up); planning once more with 1 cell of dilation, it
    # finds all three by step 201 (the navigator before the give-up rule: 225)
    import mjmultion
    from mjmultion.evaluation.plan import build_agent, episode_seed, scene_episodes
    from mjmultion.runner import run_episode
    from mjmultion.scene.scene import load_scene

    scene = load_scene("Alderbrook", "test", check=False)
    ep = scene_episodes(scene, 3, 28, "test", 0)[27]
    env = mjmultion.load("Alderbrook", k=3, split="test", episode=ep, seed=0, max_steps=300)
    result, _ = run_episode(env, build_agent("frontier", episode_seed(0, "frontier", 3, "Alderbrook", 27), None))
    env.close()
    assert result.success and result.extra["escapes"] == 0
