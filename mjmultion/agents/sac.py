"""SAM's actor-critic: DrQ's SAC (Kostrikov, Yarats, Fergus 2020) over the policy's view of the map.

The paper's networks (section III-B):

- encoder: 4 conv 3x3, 32 channels, ReLU after each; a fully connected layer to 50, LayerNorm,
  tanh; orthogonal weights, zero biases. Actor and critic share the conv layers; each has its own
  fully connected head; only the critic's optimiser updates the convs (the actor sees them detached);
- the remaining targets (multi-hot over 16) join the 50 features;
- actor: MLP (2 hidden layers, ReLU) to the mean and log-std of a tanh Gaussian over the 2D goal;
- critic: clipped double Q (two 3-layer MLPs over features, targets and action), target networks
  (convs and critic) updated by Polyak averaging;
- learned temperature with target entropy -|A| (or `SACConfig.target_entropy`);
  random-shift augmentation (pad 4, replicate), applied inside the update.

A transition is one decision (`agents.replay`): its reward is the task reward summed over its
low-level steps (and, with n-step returns, the decisions folded into it, each discounted), and
`td_target` discounts its bootstrap by ``discount ** (steps / 25)`` for the n steps it took, not
at all after a real end (all found or a stop) and as usual after the step limit (a time limit is
not an end of the task).

``arch="paper"`` keeps stride 1 in every conv; ``arch="cpu"`` (the default) uses strides 2, 2, 1, 1,
about 20x cheaper on 48 x 48 views (docs/training.md). The learner runs on ``device`` (a GPU when
asked); acting from a policy file is on the CPU.
"""

from __future__ import annotations

import copy
import math
from dataclasses import asdict, dataclass

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from mjmultion.agents.base import LTG_INTERVAL

ARCH_STRIDES = {"paper": (1, 1, 1, 1), "cpu": (2, 2, 1, 1)}


@dataclass(frozen=True)
class SACConfig:
    arch: str = "cpu"
    in_channels: int = 40
    view_size: int = 48
    num_targets: int = 16
    action_dim: int = 2
    feature_dim: int = 50
    hidden_dim: int = 256  # DrQ: 1024; 256 (RLPD's width) is 1.3x faster here
    lr: float = 1e-3
    batch_size: int = 128
    discount: float = 0.99  # gamma per LTG_INTERVAL (25) low-level steps: `td_target`
    critic_tau: float = 0.01
    init_temperature: float = 0.1
    actor_update_every: int = 2
    target_update_every: int = 2
    pad: int = 4
    target_augs: int = 1  # DrQ averages the target over 2 augmented next views
    log_std_bounds: tuple = (-10.0, 2.0)
    target_entropy: float | None = None  # None: SAC's -|A|

    def __post_init__(self):
        if self.arch not in ARCH_STRIDES:
            raise ValueError(f"unknown arch {self.arch!r}; choose one of {', '.join(ARCH_STRIDES)}")
        if not 0 < self.discount <= 1:
            raise ValueError(f"discount must be in (0, 1], not {self.discount}")
        lo, hi = self.log_std_bounds
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            raise ValueError(f"log_std_bounds must be two finite numbers, low < high, not {self.log_std_bounds}")

    def to_dict(self) -> dict:
        return asdict(self)


def _orthogonal(m: nn.Module) -> None:
    if isinstance(m, (nn.Linear, nn.Conv2d)):
        nn.init.orthogonal_(m.weight.data, gain=nn.init.calculate_gain("relu") if isinstance(m, nn.Conv2d) else 1.0)
        if m.bias is not None:
            m.bias.data.fill_(0.0)


def _mlp(inp: int, hidden: int, out: int) -> nn.Sequential:
    return nn.Sequential(nn.Linear(inp, hidden), nn.ReLU(inplace=True), nn.Linear(hidden, hidden),
                         nn.ReLU(inplace=True), nn.Linear(hidden, out))


class Convs(nn.Module):
    """The 4 shared conv layers: 0/1 views in, flat features out (their size computed from the input)."""

    def __init__(self, cfg: SACConfig):
        super().__init__()
        layers, c = [], cfg.in_channels
        for stride in ARCH_STRIDES[cfg.arch]:
            layers += [nn.Conv2d(c, 32, 3, stride=stride), nn.ReLU(inplace=True)]
            c = 32
        self.net = nn.Sequential(*layers)
        with torch.no_grad():
            self.out_dim = int(self.net(torch.zeros(1, cfg.in_channels, cfg.view_size, cfg.view_size)).numel())

    def forward(self, view: torch.Tensor) -> torch.Tensor:
        return self.net(view).flatten(1)


class Head(nn.Module):
    """Fully connected to 50, LayerNorm, tanh."""

    def __init__(self, inp: int, cfg: SACConfig):
        super().__init__()
        self.fc, self.ln = nn.Linear(inp, cfg.feature_dim), nn.LayerNorm(cfg.feature_dim)

    def forward(self, h: torch.Tensor) -> torch.Tensor:
        return torch.tanh(self.ln(self.fc(h)))


class Actor(nn.Module):
    def __init__(self, conv_dim: int, cfg: SACConfig):
        super().__init__()
        self.head = Head(conv_dim, cfg)
        self.mlp = _mlp(cfg.feature_dim + cfg.num_targets, cfg.hidden_dim, 2 * cfg.action_dim)
        self.log_std_bounds = cfg.log_std_bounds

    def forward(self, conv: torch.Tensor, targets: torch.Tensor):
        mu, log_std = self.mlp(torch.cat([self.head(conv), targets], 1)).chunk(2, dim=-1)
        lo, hi = self.log_std_bounds
        log_std = lo + 0.5 * (hi - lo) * (torch.tanh(log_std) + 1)  # DrQ's soft bounds
        return mu, log_std.exp()


class Critic(nn.Module):
    def __init__(self, conv_dim: int, cfg: SACConfig):
        super().__init__()
        self.head = Head(conv_dim, cfg)
        inp = cfg.feature_dim + cfg.num_targets + cfg.action_dim
        self.q1, self.q2 = _mlp(inp, cfg.hidden_dim, 1), _mlp(inp, cfg.hidden_dim, 1)

    def forward(self, conv: torch.Tensor, targets: torch.Tensor, action: torch.Tensor):
        x = torch.cat([self.head(conv), targets, action], 1)
        return self.q1(x), self.q2(x)


def sample_tanh_gaussian(mu: torch.Tensor, std: torch.Tensor):
    """A reparameterised sample of tanh(N(mu, std)) and its log-probability."""
    u = mu + std * torch.randn_like(mu)
    a = torch.tanh(u)
    log_prob = (-0.5 * ((u - mu) / std) ** 2 - std.log() - 0.5 * math.log(2 * math.pi)).sum(-1, keepdim=True)
    log_prob = log_prob - (2 * (math.log(2) - u - F.softplus(-2 * u))).sum(-1, keepdim=True)
    return a, log_prob


def td_target(reward: torch.Tensor, steps: torch.Tensor, terminated: torch.Tensor, next_value: torch.Tensor,
              gamma: float, interval: int = LTG_INTERVAL) -> torch.Tensor:
    """The TD target of transitions that took ``steps`` low-level steps: r + gamma ** (steps / interval)
    * next_value, with no bootstrap where the episode ``terminated`` (1.0) and the usual one where it was
    only truncated (``terminated`` 0.0)."""
    return reward + (1.0 - terminated) * gamma ** (steps / interval) * next_value


def random_shift(views: np.ndarray, pad: int, rng: np.random.Generator) -> np.ndarray:
    """DrQ's augmentation on uint8 (B, S, S, C) views: pad by repeating the edge, crop back at a
    random integer offset per sample. Returns float32 (B, S, S, C), ready for `to_input`."""
    if pad == 0:
        return views.astype(np.float32)
    return shift_by(views, rng.integers(0, 2 * pad + 1, (len(views), 2)), pad)


def shift_by(views: np.ndarray, off: np.ndarray, pad: int) -> np.ndarray:
    """`random_shift` at given offsets (B, 2) in [0, 2 pad]: the content at row r, column c moves to
    row r + pad - off[0], column c + pad - off[1], the edges held."""
    n, h, w, _ = views.shape
    # the padded view's row off + r is the view's row off + r - pad, held at the edges: one gather
    # of every sample's rows and columns (3x faster here than padding, then cropping each sample)
    rows = np.clip(np.arange(h) + off[:, :1] - pad, 0, h - 1)
    cols = np.clip(np.arange(w) + off[:, 1:] - pad, 0, w - 1)
    out = np.empty(views.shape, np.float32)
    out[...] = views[np.arange(n)[:, None, None], rows[:, :, None], cols[:, None, :]]
    return out


def to_input(views: np.ndarray, device: torch.device | str = "cpu") -> torch.Tensor:
    """(B, S, S, C) views to the float (B, C, S, S) channels-last input of the convs (no copy on a CPU when float32)."""
    return torch.from_numpy(np.ascontiguousarray(views, dtype=np.float32)).to(device).permute(0, 3, 1, 2)


@torch.no_grad()
def act(conv: Convs, actor: Actor, view: np.ndarray, targets: np.ndarray, sample: bool,
        generator: torch.Generator) -> np.ndarray:
    """The actor on a batch of uint8 (B, C, S, S) views and (B, 16) targets: tanh of a sample or of
    the mean (the noise drawn from ``generator``, on the CPU, whatever the networks' device)."""
    device = next(actor.parameters()).device
    x = torch.from_numpy(np.ascontiguousarray(view)).to(device).float().contiguous(memory_format=torch.channels_last)
    mu, std = actor(conv(x), torch.as_tensor(targets).float().to(device))
    if sample:
        return torch.tanh(mu + std * torch.randn(mu.shape, generator=generator).to(device)).cpu().numpy()
    return torch.tanh(mu).cpu().numpy()


class SAC(nn.Module):
    """The learner: networks, optimisers and the update steps, each returning its metrics."""

    def __init__(self, cfg: SACConfig = SACConfig(), seed: int = 0, device: str | torch.device = "cpu"):
        super().__init__()
        torch.manual_seed(seed)
        self.cfg, self.device = cfg, torch.device(device)
        self.generator = torch.Generator().manual_seed(seed)  # acting (CPU)
        self.rng = np.random.default_rng(seed)  # augmentation
        self.conv = Convs(cfg)
        self.critic = Critic(self.conv.out_dim, cfg)
        self.actor = Actor(self.conv.out_dim, cfg)
        self.apply(_orthogonal)
        self.conv.to(memory_format=torch.channels_last)  # 2-3x faster convs on a CPU
        self.conv_target, self.critic_target = copy.deepcopy(self.conv), copy.deepcopy(self.critic)
        for p in list(self.conv_target.parameters()) + list(self.critic_target.parameters()):
            p.requires_grad_(False)
        self.log_alpha = nn.Parameter(torch.tensor(math.log(cfg.init_temperature)))
        self.to(self.device)
        self.target_entropy = -float(cfg.action_dim) if cfg.target_entropy is None else float(cfg.target_entropy)
        self.critic_opt = torch.optim.Adam(list(self.conv.parameters()) + list(self.critic.parameters()), lr=cfg.lr)
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=cfg.lr)
        self.alpha_opt = torch.optim.Adam([self.log_alpha], lr=cfg.lr)
        self.updates = 0

    @property
    def alpha(self) -> torch.Tensor:
        return self.log_alpha.exp()

    @torch.no_grad()
    def act(self, view: np.ndarray, targets: np.ndarray, sample: bool) -> np.ndarray:
        """Actions for a batch of views (uint8 (B, C, S, S), as `policy_view` makes them) and targets
        ((B, 16)): a sample of the policy (training) or its mean (evaluation)."""
        return act(self.conv, self.actor, view, targets, sample, self.generator)

    def _tensor(self, x) -> torch.Tensor:
        return torch.as_tensor(x).to(self.device)

    @torch.no_grad()
    def target(self, batch: dict) -> torch.Tensor:
        """`td_target` of a batch: the next state scored by the target convs and critic (the online
        actor choosing the next action, as in DrQ), soft (less alpha * log-prob), averaged over
        ``target_augs`` shifts of the next view."""
        cfg, next_targets = self.cfg, self._tensor(batch["next_targets"])
        value = 0.0
        for _ in range(cfg.target_augs):
            nv = to_input(random_shift(batch["next_view"], cfg.pad, self.rng), self.device)
            mu, std = self.actor(self.conv(nv), next_targets)
            next_action, log_prob = sample_tanh_gaussian(mu, std)
            q1, q2 = self.critic_target(self.conv_target(nv), next_targets, next_action)
            value = value + (torch.min(q1, q2) - self.alpha.detach() * log_prob) / cfg.target_augs
        return td_target(self._tensor(batch["reward"]), self._tensor(batch["steps"]),
                         self._tensor(batch["terminated"]), value, cfg.discount)

    def update_critic(self, batch: dict) -> tuple[dict, torch.Tensor, torch.Tensor]:
        """One step of the critic and the convs toward `target`; returns (metrics, the convs' features
        of the batch's shifted views, detached, and its targets) for the actor's step."""
        target_q = self.target(batch)
        conv = self.conv(to_input(random_shift(batch["view"], self.cfg.pad, self.rng), self.device))
        targets = self._tensor(batch["targets"])
        q1, q2 = self.critic(conv, targets, self._tensor(batch["action"]))
        loss = F.mse_loss(q1, target_q) + F.mse_loss(q2, target_q)
        self.critic_opt.zero_grad(set_to_none=True)
        loss.backward()
        self.critic_opt.step()
        return {"critic_loss": float(loss.detach()), "q": float(q1.detach().mean())}, conv.detach(), targets

    def update_actor(self, conv: torch.Tensor, targets: torch.Tensor) -> tuple[dict, torch.Tensor]:
        """One step of the actor on detached conv features (the actor never trains the convs);
        returns (metrics, the samples' log-probabilities for `update_alpha`)."""
        mu, std = self.actor(conv.detach(), targets)
        a, log_prob = sample_tanh_gaussian(mu, std)
        q1, q2 = self.critic(conv.detach(), targets, a)
        loss = (self.alpha.detach() * log_prob - torch.min(q1, q2)).mean()
        self.actor_opt.zero_grad(set_to_none=True)
        loss.backward()
        self.actor_opt.step()
        return {"actor_loss": float(loss.detach()), "entropy": float(-log_prob.detach().mean())}, log_prob.detach()

    def update_alpha(self, log_prob: torch.Tensor) -> dict:
        """One step of the temperature toward the target entropy."""
        loss = (self.alpha * (-log_prob - self.target_entropy)).mean()
        self.alpha_opt.zero_grad(set_to_none=True)
        loss.backward()
        self.alpha_opt.step()
        return {"alpha_loss": float(loss.detach()), "alpha": float(self.alpha.detach())}

    def update_targets(self) -> None:
        """Polyak averaging of the target convs and critic toward the online ones."""
        with torch.no_grad():
            for net, tgt in ((self.conv, self.conv_target), (self.critic, self.critic_target)):
                for p, tp in zip(net.parameters(), tgt.parameters()):
                    tp.lerp_(p, self.cfg.critic_tau)

    def update(self, batch: dict) -> dict:
        """One SAC step on a batch (`ReplayBuffer.sample`): the critic, every `actor_update_every`
        updates the actor and the temperature, every `target_update_every` the target networks.
        Returns the metrics as floats."""
        out, conv, targets = self.update_critic(batch)
        self.updates += 1
        if self.updates % self.cfg.actor_update_every == 0:
            metrics, log_prob = self.update_actor(conv, targets)
            out.update(metrics, **self.update_alpha(log_prob))
        if self.updates % self.cfg.target_update_every == 0:
            self.update_targets()
        return out

    # ---- checkpoints ---------------------------------------------------------------------------
    def training_state(self) -> dict:
        return {"model": self.state_dict(), "critic_opt": self.critic_opt.state_dict(),
                "actor_opt": self.actor_opt.state_dict(), "alpha_opt": self.alpha_opt.state_dict(),
                "updates": self.updates, "generator": self.generator.get_state(),
                "rng": self.rng.bit_generator.state}

    def load_training_state(self, state: dict) -> None:
        self.load_state_dict(state["model"])
        self.critic_opt.load_state_dict(state["critic_opt"])
        self.actor_opt.load_state_dict(state["actor_opt"])
        self.alpha_opt.load_state_dict(state["alpha_opt"])
        self.updates = int(state["updates"])
        self.generator.set_state(state["generator"])
        self.rng.bit_generator.state = state["rng"]

    def policy_state(self) -> dict:
        """What acting needs, on the CPU: the convs and the actor (a shipped policy)."""
        return {"conv": {k: v.cpu() for k, v in self.conv.state_dict().items()},
                "actor": {k: v.cpu() for k, v in self.actor.state_dict().items()}}
