"""Bad input to the API and the tools: each is a clear error that names what was wrong (issue 9)."""

from __future__ import annotations

import dataclasses

import gymnasium
import pytest

import mjmultion
from mjmultion.scene.scene import SceneError
from mjmultion.task.episodes import split_episodes


@pytest.mark.parametrize("scene", [None, 3, ""])
def test_a_scene_that_is_not_a_name_or_path(scene):
    with pytest.raises(SceneError, match="scene must be a shipped scene's name.*procedural:SEED, not"):
        mjmultion.load(scene)


@pytest.mark.parametrize("seed", ["abc", -1, 1.5, True])
def test_a_bad_seed_names_the_seed(seed):
    with pytest.raises(ValueError, match=f"seed must be None or a non-negative integer, not {seed!r}"):
        mjmultion.load("Alderbrook", seed=seed)


def test_a_sequence_given_as_one_string_is_refused_not_read_letter_by_letter():
    with pytest.raises(ValueError, match="sequence must be a list or tuple of class names.*not 'couch'"):
        mjmultion.load("Alderbrook", k=2, sequence="couch")


def test_a_class_alias_in_an_episode_is_its_class():
    ep = split_episodes("test", 2, ["Alderbrook"])[0]
    assert "couch" in ep.targets
    aliased = dataclasses.replace(ep, targets=tuple("sofa" if c == "couch" else c for c in ep.targets))
    env = mjmultion.load("Alderbrook", k=2, episode=aliased, max_steps=2)
    env.reset()
    assert env.episode_stats()["targets"] == list(ep.targets)
    env.close()


def test_the_life_cycle_of_an_environment_is_enforced():
    env = mjmultion.load("Alderbrook", k=2, episode=0, max_steps=2)
    with pytest.raises(RuntimeError, match="no episode yet: call reset\\(\\) first"):
        env.episode_stats()
    env.reset()
    env.step(1)
    env.close()
    with pytest.raises(RuntimeError, match="environment is closed"):
        env.step(1)
    with pytest.raises(RuntimeError, match="environment is closed"):
        env.reset()


def test_gymnasium_step_after_the_end_asks_for_reset():
    env = gymnasium.make("MjMultiON-v0", scene="Alderbrook", k=2, episode=0, max_steps=2)
    with pytest.raises(gymnasium.error.ResetNeeded):
        env.step(1)
    env.reset(seed=0)
    env.step(1)
    *_, truncated, _ = env.step(1)
    assert truncated
    with pytest.raises(gymnasium.error.ResetNeeded, match="the episode is over.*call reset\\(\\)"):
        env.step(1)
    env.reset(seed=0)
    env.step(1)  # a new episode steps again
    env.close()


@pytest.mark.parametrize("args, message", [
    (["--seed", "-1"], "--seed must be a non-negative integer, not -1"),
    (["--seed", "3", "--rooms", "0"], "--rooms must be between 4 and 12, not 0"),
    (["--seed", "3", "--rooms", "2"], "--rooms must be between 4 and 12, not 2"),
    (["--seed", "3", "--names", "../x"], "scene names must be plain file names (no folders, not hidden): '../x'"),
])
def test_generate_scenes_bad_arguments_are_clear(tmp_path, args, message, run_command):
    p = run_command("generate_scenes", *args, "--out", tmp_path / "o")
    assert p.returncode == 2 and message in p.stderr and "Traceback" not in p.stderr, p.stderr
    assert not (tmp_path / "x.xml").exists() and not list(tmp_path.glob("o/*"))


def test_generate_scenes_refuses_an_output_below_a_file(tmp_path, run_command):
    (tmp_path / "afile").write_text("")
    p = run_command("generate_scenes", "--seed", "3", "--out", tmp_path / "afile" / "sub")
    assert p.returncode == 2 and "Traceback" not in p.stderr, p.stderr
    assert "--out" in p.stderr and "afile" in p.stderr
