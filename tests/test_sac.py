"""SAC's TD target and update steps on a tiny network: terminated transitions do not bootstrap,
truncated ones do, the target networks (not the online ones) score the next state, the discount
is gamma ** (the decision's low-level steps / 25), and the actor's step leaves the convs as they
were. The learner on a GPU where torch sees one."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import torch

from mjmultion.agents.replay import NStep, ReplayBuffer
from mjmultion.agents.sac import SAC, SACConfig, td_target, to_input

TINY = SACConfig(in_channels=3, view_size=24, hidden_dim=16, feature_dim=8, batch_size=8, pad=0)


pytestmark = pytest.mark.usefixtures("one_torch_thread")  # tests/conftest.py


def _batch(n: int = 8, seed: int = 0, **overrides) -> dict:
    """A replay batch (`ReplayBuffer.sample`'s layout) of random 0/1 views."""
    rng = np.random.default_rng(seed)
    shape = (TINY.in_channels, TINY.view_size, TINY.view_size)
    buf = ReplayBuffer(shape, capacity=n)
    for i in range(n):
        buf.add((rng.random(shape) < 0.3).astype(np.uint8), np.eye(16, dtype=np.float32)[i % 3],
                rng.uniform(-1, 1, 2), rng.normal(), 25, False, (rng.random(shape) < 0.3).astype(np.uint8),
                np.eye(16, dtype=np.float32)[i % 3])
    batch = {"view": buf.view[:n], "next_view": buf.next_view[:n],
             **{k: torch.from_numpy(getattr(buf, k)[:n].copy())
                for k in ("targets", "next_targets", "action", "reward", "steps", "terminated")}}
    batch.update({k: torch.as_tensor(v, dtype=torch.float32).reshape(n, 1) for k, v in overrides.items()})
    return batch


def _next_value(sac: SAC, batch: dict) -> torch.Tensor:
    """What `SAC.target` bootstraps from: the soft value of the next state (gamma 1, one step, not terminated)."""
    probe = dict(batch, reward=torch.zeros(len(batch["view"]), 1), steps=torch.full((len(batch["view"]), 1), 25.0),
                 terminated=torch.zeros(len(batch["view"]), 1))
    state = sac.rng.bit_generator.state
    torch.manual_seed(0)  # the next action's sample
    value = sac.target(probe) / sac.cfg.discount
    sac.rng.bit_generator.state = state
    return value


def test_td_target_bootstraps_through_truncation_not_termination_discounted_by_steps_over_25():
    r, v = torch.tensor([[1.0], [1.0], [1.0], [2.0]]), torch.tensor([[10.0], [10.0], [10.0], [10.0]])
    steps = torch.tensor([[25.0], [50.0], [10.0], [25.0]])
    terminated = torch.tensor([[0.0], [0.0], [0.0], [1.0]])  # rows 0-2: going on or truncated; row 3 ended
    out = td_target(r, steps, terminated, v, gamma=0.9)
    expected = [1 + 0.9 * 10, 1 + 0.9 ** 2 * 10, 1 + 0.9 ** 0.4 * 10, 2.0]
    assert out[:, 0].tolist() == pytest.approx(expected)


def test_the_target_networks_score_the_next_state_and_terminated_transitions_do_not_bootstrap():
    sac = SAC(TINY, seed=0)
    batch = _batch(reward=[0.5] * 8, steps=[25, 50, 25, 10, 25, 25, 75, 25], terminated=[0, 0, 1, 0, 1, 0, 0, 0])
    torch.manual_seed(0)
    state = sac.rng.bit_generator.state
    target = sac.target(batch)
    sac.rng.bit_generator.state = state
    value = _next_value(sac, batch)
    assert value.abs().min() > 1e-4  # a bootstrap that could be seen
    gamma, steps, term = TINY.discount, batch["steps"], batch["terminated"]
    expected = 0.5 + (1 - term) * gamma ** (steps / 25) * value
    assert torch.allclose(target, expected, atol=1e-6)
    assert torch.allclose(target[term[:, 0] == 1], torch.full((2, 1), 0.5))  # no bootstrap after a real end
    # the online critic changed: the bootstrap stays; the target critic or the target convs changed: it moves
    # (the online actor, on the online convs, picks the next action, as in DrQ)
    sac2 = SAC(TINY, seed=0)
    with torch.no_grad():
        for p in sac2.critic.parameters():
            p.add_(torch.randn_like(p))
    assert torch.allclose(_next_value(sac2, batch), _next_value(SAC(TINY, seed=0), batch), atol=1e-6)
    with torch.no_grad():
        for p in sac2.critic_target.parameters():
            p.add_(torch.randn_like(p))
    assert not torch.allclose(_next_value(sac2, batch), _next_value(SAC(TINY, seed=0), batch), atol=1e-3)
    sac3 = SAC(TINY, seed=0)
    with torch.no_grad():
        for p in sac3.conv_target.parameters():
            p.add_(0.5 * torch.randn_like(p))
    assert not torch.allclose(_next_value(sac3, batch), _next_value(SAC(TINY, seed=0), batch), atol=1e-3)


def test_the_update_fits_the_target_and_the_actor_leaves_the_convs_untouched():
    sac = SAC(TINY, seed=0)
    batch = _batch(seed=1)
    _, _, targets = sac.update_critic(batch)
    conv = sac.conv(to_input(batch["view"].astype(np.float32)))  # live features, with their graph to the convs
    before = copy.deepcopy(sac.conv.state_dict())
    critic = copy.deepcopy(sac.critic.state_dict())
    actor = copy.deepcopy(sac.actor.state_dict())
    for p in sac.conv.parameters():
        p.grad = None  # the critic's step left its gradients: none may come from the actor's
    metrics, log_prob = sac.update_actor(conv, targets)
    assert set(metrics) == {"actor_loss", "entropy"} and log_prob.shape == (8, 1)
    for k, v in sac.conv.state_dict().items():
        assert torch.equal(v, before[k]), k  # the actor's loss never reaches the convs
    for k, v in sac.critic.state_dict().items():
        assert torch.equal(v, critic[k]), k  # nor the critic
    assert any(not torch.equal(v, actor[k]) for k, v in sac.actor.state_dict().items())  # the actor moved
    assert all(p.grad is None for p in sac.conv.parameters())  # not even a gradient reached them
    alpha = float(sac.alpha.detach())
    assert set(sac.update_alpha(log_prob)) == {"alpha_loss", "alpha"} and float(sac.alpha.detach()) != alpha
    # the critic's step trains the convs, and a full update reports every group's metrics by name
    first, second = sac.update(batch), sac.update(batch)
    assert any(not torch.equal(v, before[k]) for k, v in sac.conv.state_dict().items())
    assert set(first) == {"critic_loss", "q"}  # the actor and temperature every actor_update_every (2) updates
    assert set(second) == {"critic_loss", "q", "actor_loss", "alpha_loss", "alpha", "entropy"}
    tgt = copy.deepcopy(sac.critic_target.state_dict())
    sac.update_targets()
    moved = [k for k, v in sac.critic_target.state_dict().items() if not torch.equal(v, tgt[k])]
    assert moved and all(torch.allclose(sac.critic_target.state_dict()[k],
                                        tgt[k] + TINY.critic_tau * (sac.critic.state_dict()[k] - tgt[k]), atol=1e-6)
                         for k in moved)


def test_repeated_updates_bring_the_critic_to_a_fixed_reward():
    """With every transition terminal and reward 1, the target is 1 and the critic's loss falls."""
    sac = SAC(TINY, seed=0)
    batch = _batch(seed=2, reward=[1.0] * 8, terminated=[1] * 8)
    first = sac.update(batch)["critic_loss"]
    for _ in range(40):
        last = sac.update(batch)["critic_loss"]
    assert last < 0.1 * first


def test_n_step_transitions_carry_the_steps_the_target_discounts():
    """The replay's steps are those of every decision folded in: gamma ** (their sum / 25) is the
    bootstrap's discount, as the returns' inner terms are discounted decision by decision."""
    g = 0.9
    fold, v, t = NStep(n=2, gamma=g), np.zeros((1, 1, 1), np.uint8), np.zeros(16, np.float32)
    fold.push(v, t, [0, 0], 1.0, 10, v, t, False, False)
    (_, _, _, ret, steps, terminated, _, _), = fold.push(v, t, [0, 0], 1.0, 40, v, t, False, False)
    out = td_target(torch.tensor([[ret]]), torch.tensor([[steps]]), torch.tensor([[terminated]]),
                    torch.tensor([[5.0]]), gamma=g)
    assert float(out) == pytest.approx(1.0 + g ** 0.4 * 1.0 + g ** 2 * 5.0)


@pytest.mark.skipif(not torch.cuda.is_available(), reason="torch sees no CUDA GPU here (the learner's GPU path)")
def test_a_tiny_update_runs_on_cuda_and_its_policy_loads_on_the_cpu(tmp_path):
    from mjmultion.agents.learned import Policy, load_policy, save_policy
    from mjmultion.agents.view import ViewConfig

    sac = SAC(TINY, seed=0, device="cuda")
    assert next(sac.critic.parameters()).is_cuda and sac.log_alpha.is_cuda
    for _ in range(3):
        out = sac.update(_batch(seed=3))
    assert np.isfinite(list(out.values())).all()
    views = (np.random.default_rng(0).random((2, 3, 24, 24)) < 0.3).astype(np.uint8)
    actions = sac.act(views, np.eye(16, dtype=np.float32)[:2], sample=False)
    # the policy file holds CPU tensors and acts the same on the CPU
    cfg = dict(TINY.to_dict(), in_channels=40, view_size=24)
    big = SAC(SACConfig(**cfg), seed=0, device="cuda")
    path = save_policy(tmp_path / "gpu.pt", big, "sam", ViewConfig(size=24))
    payload = torch.load(path, weights_only=True)
    assert all(not v.is_cuda for part in payload["policy"].values() for v in part.values())
    policy = load_policy(path, "sam")
    view = (np.random.default_rng(1).random((40, 24, 24)) < 0.3).astype(np.uint8)
    on_gpu = big.act(view[None], np.eye(16, dtype=np.float32)[:1], sample=False)[0]
    assert np.allclose(policy.act(view, np.eye(16, dtype=np.float32)[0]), on_gpu, atol=1e-4)
    # evaluation during training acts on the CPU from a copy
    live = Policy.from_sac(big, "sam", ViewConfig(size=24))
    assert not next(live.actor.parameters()).is_cuda
    assert actions.shape == (2, 2)


def test_the_learners_device_is_chosen_and_a_missing_gpu_is_refused_by_name(tmp_path, capsys):
    from mjmultion.agents.training import TrainConfig, Trainer, TrainingError, resolve_device

    assert resolve_device("cpu").type == "cpu"
    assert resolve_device("auto").type == ("cuda" if torch.cuda.is_available() else "cpu")
    with pytest.raises(TrainingError, match="unknown device 'tpu'"):
        resolve_device("tpu")
    if not torch.cuda.is_available():
        with pytest.raises(TrainingError, match="torch sees no CUDA GPU"):
            Trainer(tmp_path / "run", TrainConfig(), device="cuda")
        assert not (tmp_path / "run").exists()  # refused before anything is written
        from mjmultion.commands.train import main

        assert main(["--out", str(tmp_path / "run"), "--device", "cuda", "--steps", "1"]) == 2
        assert "torch sees no CUDA GPU" in capsys.readouterr().err
