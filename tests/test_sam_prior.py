"""sam_prior: SAM whose view also holds the map prior's potentials (thermometer-coded), trained and
loaded with its prior file; a policy without its prior, or with another, is refused by name."""

from __future__ import annotations

import numpy as np
import pytest

from mjmultion.agents import make_agent
from mjmultion.agents.learned import PolicyError, load_policy
from mjmultion.agents.training import TrainConfig, train
from mjmultion.agents.view import PRIOR_CHANNELS, PRIOR_LEVELS, ViewConfig, prior_channels
from mjmultion.mapping.semantic_map import NUM_CHANNELS
from mjmultion.prior.features import FACTOR, OUTPUTS
from mjmultion.prior.net import PriorNet, PriorNetConfig, save_prior

TINY = dict(workers=0, prior_decisions=3, batch_size=4, eval_episodes=1, max_steps=10, checkpoint_minutes=100.0,
            ks=(2,), fresh=0.0, view_size=24, hidden_dim=16)


@pytest.fixture(scope="module")
def prior_file(tmp_path_factory):
    return save_prior(tmp_path_factory.mktemp("prior") / "prior.pt", PriorNet(PriorNetConfig(base=4, levels=2)))


@pytest.fixture(scope="module")
def run(prior_file, tmp_path_factory):
    out = tmp_path_factory.mktemp("sam_prior") / "run"
    cfg = TrainConfig(agent="sam_prior", map_prior=str(prior_file), **TINY)
    return out, cfg, train(out, cfg, steps=6, progress=False, device="cpu")


def test_the_view_codes_the_potentials_of_the_classes_left():
    assert ViewConfig(prior=True).channels == 2 * (NUM_CHANNELS + PRIOR_CHANNELS) and ViewConfig().channels == 40
    pot = np.zeros((len(OUTPUTS), 4, 4), np.float32)
    pot[OUTPUTS.index("bed"), 1, 1] = 0.6
    pot[OUTPUTS.index("tv"), 2, 2] = 0.9  # a class not asked for
    pot[OUTPUTS.index("area"), 3, 3] = 0.3
    ch = prior_channels(pot, ("bed", "chair"), FACTOR)
    assert ch.shape == (PRIOR_CHANNELS, 4 * FACTOR, 4 * FACTOR) and ch.dtype == np.uint8
    at = ch[:, 1 * FACTOR, 1 * FACTOR]
    assert list(at[:len(PRIOR_LEVELS)]) == [1, 1, 0] and not ch[:len(PRIOR_LEVELS), 2 * FACTOR, 2 * FACTOR].any()
    assert list(ch[len(PRIOR_LEVELS):, 3 * FACTOR, 3 * FACTOR]) == [1, 0, 0]


@pytest.mark.slow  # about 20 s: a training run
def test_a_tiny_sam_prior_training_ships_a_policy_that_carries_its_prior(run, prior_file, tmp_path):
    out, cfg, counts = run
    assert counts["decisions"] == 6 and counts["updates"] > 0
    policy = load_policy(out / "policy.pt", "sam_prior")
    from mjmultion.paths import file_sha

    assert policy.view.prior and policy.prior.sha == file_sha(prior_file) and policy.sac_config.in_channels == 52
    agent = make_agent("sam_prior", seed=0, policy=out / "policy.pt")
    import mjmultion
    from mjmultion.runner import run_episode

    result, _ = run_episode(mjmultion.load("Alderbrook", k=2, episode=0, max_steps=12), agent)
    assert result.timesteps == 12 or result.success
    # its prior changed since: refused, naming both
    import shutil

    moved = tmp_path / "prior.pt"
    shutil.copyfile(prior_file, moved)
    import torch

    payload = torch.load(out / "policy.pt", weights_only=True)
    payload["prior"]["path"] = str(moved)
    torch.save(payload, tmp_path / "ok.pt")
    assert load_policy(tmp_path / "ok.pt", "sam_prior").prior.path == moved
    save_prior(moved, PriorNet(PriorNetConfig(base=8, levels=2)))  # another prior at that path
    with pytest.raises(PolicyError, match="trained with the map prior .* that file is now"):
        load_policy(tmp_path / "ok.pt", "sam_prior")
    payload["prior"]["path"] = str(tmp_path / "gone.pt")
    torch.save(payload, tmp_path / "gone_policy.pt")
    with pytest.raises(PolicyError, match="gone.pt .* which does not exist"):
        load_policy(tmp_path / "gone_policy.pt", "sam_prior")
    with pytest.raises(ValueError, match="map_prior is the prior file of sam_prior's view"):
        TrainConfig(agent="sam", map_prior=str(prior_file), **TINY).validate()
