"""Each shipped policy's recipe (assets/recipes/<agent>.json) is what it was trained with, and the
train command's defaults are that recipe: `mjmultion train --agent sam --out DIR` trains the
shipped SAM's config for its budget; --recipe FILE reads another; flags override either."""

from __future__ import annotations

import json

import pytest

from mjmultion.agents.learned import POLICY_DIR
from mjmultion.agents.training import ADDED, RECIPES_DIR, RETIRED, TrainConfig, read_recipe
from mjmultion.commands import train as command

AGENTS = ("sam", "psm", "msemexp")


@pytest.mark.parametrize("agent", AGENTS)
def test_the_shipped_policys_config_is_its_recipe(agent):
    shipped = json.loads((POLICY_DIR / f"{agent}.json").read_text())
    recipe = json.loads((RECIPES_DIR / f"{agent}.json").read_text())
    config, budget = read_recipe(RECIPES_DIR / f"{agent}.json")
    # the recipe lists every option this version has, and the shipped run's config holds them all,
    # but for options retired since (each at the value this version behaves as)
    assert {k: v for k, v in recipe.items() if k != "budget"} == config.to_dict()
    kept = {k: v for k, v in shipped["config"].items() if k not in RETIRED}
    assert {**ADDED, **kept} == config.to_dict()  # options added since: the value the run had
    assert {k for k in shipped["config"] if k in RETIRED} <= set(RETIRED)
    assert TrainConfig.from_dict(shipped["config"]) == config  # retired keys hold what this version does
    assert shipped["config"]["goal"] == "point"
    # and its budget: every run stopped at the first decision that reached it
    assert budget == {"env_steps": 93595}
    assert budget["env_steps"] <= shipped["trained"]["env_steps"] < budget["env_steps"] + 100


@pytest.mark.parametrize("agent", AGENTS)
def test_the_defaults_are_the_shipped_recipe(agent):
    assert TrainConfig(agent=agent) == TrainConfig.recipe(agent)
    config, budget = command.config_and_budget(command.parser().parse_args(["--agent", agent, "--out", "x"]))
    assert config == TrainConfig.recipe(agent) and budget == {"env_steps": 93595}


def test_the_sam_recipe_is_the_papers_goal_with_the_oracles_prior_and_the_bonus_per_decision():
    config, _ = command.config_and_budget(command.parser().parse_args(["--out", "x"]))  # no --agent: SAM
    assert config.agent == "sam" and config.bonus_per == "decision"
    assert (config.prior, config.prior_decisions, config.workers, config.eval_minutes) == ("oracle", 1000, 1, 20.0)
    assert config.view().to_dict() == {"size": 48, "local_size": 240, "prior": False}  # point goals: the only ones
    psm, _ = command.config_and_budget(command.parser().parse_args(["--agent", "psm", "--out", "x"]))
    assert psm.bonus_per == "step" and {k for k, v in psm.to_dict().items() if config.to_dict()[k] != v} == {
        "agent", "bonus_per"}  # the shipped recipes differ only in the agent and where the bonus is paid


def test_a_recipe_file_is_read_and_flags_override_it(tmp_path):
    recipe = tmp_path / "mine.json"
    recipe.write_text(json.dumps({"agent": "msemexp", "n_step": 1, "prior": "frontier", "prior_decisions": 50,
                                  "budget": {"steps": 300}}))
    args = command.parser().parse_args(["--recipe", str(recipe), "--out", "x", "--n-step", "2", "--utd", "0.5"])
    config, budget = command.config_and_budget(args)
    assert (config.agent, config.n_step, config.utd, config.prior, config.prior_decisions) == (
        "msemexp", 2, 0.5, "frontier", 50)
    assert config.hidden_dim == TrainConfig().hidden_dim and budget == {"steps": 300}  # the rest: defaults
    args = command.parser().parse_args(["--recipe", str(recipe), "--out", "x", "--agent", "sam", "--hours", "0.5"])
    config, budget = command.config_and_budget(args)
    assert config.agent == "sam" and config.bonus_per == "decision" and budget == {"hours": 0.5}


def test_a_resumed_run_starts_from_its_own_config(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    mine = TrainConfig(agent="psm", n_step=1, seed=3)
    (run / "config.json").write_text(json.dumps(mine.to_dict()))
    config, budget = command.config_and_budget(command.parser().parse_args(["--out", str(run), "--resume"]))
    assert config == mine and budget == {"env_steps": 93595}


@pytest.mark.parametrize("content, message", [
    ("{", "not valid JSON"),
    ("[1, 2]", "must hold a JSON object"),
    ('{"anchor_weight": 0.4}', "anchor_weight=0.4 .this version only does 0.0."),
    ('{"goal": "blob"}', "goal='blob'"),
    ('{"hiden_dim": 8}', "hiden_dim=8 .unknown."),
    ('{"budget": {"days": 2}}', "budget must be one of hours, steps, env_steps"),
    ('{"budget": {"steps": 0}}', "budget must be"),
])
def test_a_bad_recipe_is_refused_naming_what_is_wrong(tmp_path, content, message):
    path = tmp_path / "bad.json"
    path.write_text(content)
    with pytest.raises(ValueError, match=message):
        read_recipe(path)
    with pytest.raises(ValueError, match="does not exist"):
        read_recipe(tmp_path / "none.json")
    assert command.main(["--recipe", str(path), "--out", str(tmp_path / "r")]) == 2
    assert not (tmp_path / "r").exists()


def test_an_old_recipe_with_retired_options_at_what_this_version_does_is_read(tmp_path):
    path = tmp_path / "old.json"
    path.write_text(json.dumps({"goal": "point", "centre": "action", "bc_weight": 0.0, "prior_utd": None}))
    assert read_recipe(path) == (TrainConfig(), {})


def test_the_train_command_shows_the_recipes_defaults(capsys):
    with pytest.raises(SystemExit) as done:
        command.main(["--help"])
    out = capsys.readouterr().out
    assert done.value.code == 0 and "usage: mjmultion train" in out
    text = " ".join(out.split())
    for shown in ("--recipe FILE", "--device {auto,cpu,cuda}", "SAM's oracle", "SAM's 1000", "SAM's 20.0",
                  "env steps 93595", "SAM's decision"):
        assert shown in text, shown
    for gone in ("--goal", "--anchor-weight", "--bc-weight", "--aux-weight", "--label-every", "--prior-utd"):
        assert gone not in text, gone
