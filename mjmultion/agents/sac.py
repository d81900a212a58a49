"""SAM's actor-critic: DrQ's SAC (Kostrikov, Yarats, Fergus 2020) over the policy's view of the map.

The paper's networks (section III-B):

- encoder: 4 conv 3x3, 32 channels, ReLU after each; a fully connected layer to 50, LayerNorm,
  tanh; orthogonal weights, zero biases. Actor and critic share the conv layers; each has its own
  fully connected head; only the critic's optimiser updates the convs (the actor sees them detached).
- the remaining targets (multi-hot over 16) join the 50 features;
- actor: MLP (2 hidden layers, ReLU) to the mean and log-std of a tanh Gaussian over the 2D goal;
- critic: clipped double Q (two 3-layer MLPs over features, targets and action), target networks
  updated by Polyak averaging;
- learned temperature with target entropy -|A| (or `SACConfig.target_entropy`);
  random-shift augmentation (pad 4, replicate).
- ``anchor_weight`` w > 0 (0 by default, off) regularises the actor toward the action 0, which with
  ``goal="residual"`` or ``"blob"`` is the frontier explorer's choice: the actor's loss gains
  w * mean|Q| * |tanh(mean)|^2, TD3+BC's form (Fujimoto and Gu 2021; its alpha 2.5 is w = 0.4) with
  the action 0 as the behaviour. The mean |Q| of the batch (no gradient) makes w independent of the
  reward's scale. Only the mean is pulled: the samples keep the spread the entropy target asks for.
- ``aux_weight`` w > 0 (0 by default, off) adds an auxiliary loss to the critic's: from the critic's
  50 features, a linear layer predicts where each of the 16 classes lies (`view.truth_view`: the
  ground-truth success regions, 12 x 12 in each of the view's two frames), w times the mean binary
  cross-entropy. It only shapes the convs and the critic's head (the critic's optimiser): the
  policy still acts on the map and the targets alone, and a shipped policy holds no part of it.
  The label is not shifted with the view's augmentation (at most 4 of 48 cells: one label cell).
- ``bc_weight`` w > 0 (0 by default, off) adds behaviour cloning toward a teacher's action stored
  with each transition (``batch["label"]``; DAgger when the teacher labels the learner's own
  states, `training.TrainConfig.bc_weight`): the actor's loss gains w * mean|Q| * |tanh(mean) -
  label|^2 (TD3+BC's form, as the anchor, whose behaviour is the action 0), and the critic's loss
  gains w * the same squared error through the shared convs (not detached), so that the convs,
  which only the critic's optimiser updates, learn what the teacher's choice depends on. Given a
  ``bc_batch`` (labelled states of their own, `LabelBuffer`: the teacher's labels between decisions
  too), `update` computes both BC terms on it, through its own augmented views, instead of on the
  transitions' labels; the Q that scales the actor's term is still the transitions' batch's.
- ``action_cell`` c > 0 (0 by default, DrQ's) moves the actions, the labels and the anchor's action
  0 with their randomly shifted views: they are points of the view's local window, so a shift of
  the view by d cells moves them by d * c in action units (`shift_points`); DrQ's own actions
  (torques) have no place in the image and stay put.

A transition is one decision; its reward is the task reward summed over its steps, and its
discount is gamma ** (n / 25) for the n low-level steps it (and, with n-step returns, the decisions
folded into it) took, 0 after a real end (all found or stop) and not 0 after the step limit, so
the target bootstraps through a time limit.

``arch="paper"`` keeps stride 1 in every conv; ``arch="cpu"`` (the default) uses strides 2, 2, 1, 1,
about 20x cheaper on 60 x 60 views (README, "Learned policies").
"""

from __future__ import annotations

import copy
import math
from dataclasses import asdict, dataclass, field

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from mjmultion.agents.view import TRUTH_SHAPE

ARCH_STRIDES = {"paper": (1, 1, 1, 1), "cpu": (2, 2, 1, 1)}


@dataclass(frozen=True)
class SACConfig:
    arch: str = "cpu"
    in_channels: int = 40
    view_size: int = 48
    num_targets: int = 16
    action_dim: int = 2
    feature_dim: int = 50
    hidden_dim: int = 256  # DrQ: 1024; 256 (RLPD's width) is 1.3x faster here (README)
    lr: float = 1e-3
    batch_size: int = 128
    discount: float = 0.99  # per decision of 25 steps
    critic_tau: float = 0.01
    init_temperature: float = 0.1
    actor_update_every: int = 2
    target_update_every: int = 2
    pad: int = 4
    target_augs: int = 1  # DrQ averages the target over 2 augmented next views
    log_std_bounds: tuple = (-10.0, 2.0)
    target_entropy: float | None = None  # None: SAC's -|A|
    anchor_weight: float = 0.0  # behaviour regularisation toward the action 0 (see `SAC.update`)
    aux_weight: float = 0.0  # the auxiliary loss that predicts where the classes are (see above)
    bc_weight: float = 0.0  # behaviour cloning toward the stored teacher's action (see above)
    action_cell: float = 0.0  # > 0: actions and labels move with their shifted views, a view cell this (see above)
    truth_shape: tuple = TRUTH_SHAPE  # its label, `view.truth_view`

    def __post_init__(self):
        if self.arch not in ARCH_STRIDES:
            raise ValueError(f"unknown arch {self.arch!r}; choose one of {', '.join(ARCH_STRIDES)}")
        for name in ("anchor_weight", "aux_weight", "bc_weight", "action_cell"):
            v = getattr(self, name)
            if not (v >= 0 and math.isfinite(v)):
                raise ValueError(f"{name} must be a number >= 0, not {v}")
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
    """The 4 shared conv layers: uint8 0/1 views in, flat features out."""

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
        self.aux = nn.Linear(cfg.feature_dim, int(np.prod(cfg.truth_shape))) if cfg.aux_weight > 0 else None

    def forward(self, conv: torch.Tensor, targets: torch.Tensor, action: torch.Tensor, truth: bool = False):
        """Q1, Q2 (and with truth=True the logits of where the classes are, flat)."""
        h = self.head(conv)
        x = torch.cat([h, targets, action], 1)
        if truth:
            return self.q1(x), self.q2(x), self.aux(h)
        return self.q1(x), self.q2(x)


def sample_tanh_gaussian(mu: torch.Tensor, std: torch.Tensor):
    """A reparameterised sample of tanh(N(mu, std)) and its log-probability."""
    u = mu + std * torch.randn_like(mu)
    a = torch.tanh(u)
    log_prob = (-0.5 * ((u - mu) / std) ** 2 - std.log() - 0.5 * math.log(2 * math.pi)).sum(-1, keepdim=True)
    log_prob = log_prob - (2 * (math.log(2) - u - F.softplus(-2 * u))).sum(-1, keepdim=True)
    return a, log_prob


def squared_miss(mu: torch.Tensor, behaviour: torch.Tensor | float = 0.0) -> torch.Tensor:
    """The batch mean of |tanh(mu) - behaviour|^2: the anchor's pull (behaviour 0) and the BC error."""
    return (torch.tanh(mu) - behaviour).pow(2).sum(-1).mean()


def random_shift(views: np.ndarray, pad: int, rng: np.random.Generator) -> np.ndarray:
    """DrQ's augmentation on uint8 (B, S, S, C) views: pad by repeating the edge, crop back at a
    random integer offset per sample. Returns float32 (B, S, S, C), ready for `to_input`."""
    return random_shift_moving(views, pad, rng, 0.0)[0]


def random_shift_moving(views: np.ndarray, pad: int, rng: np.random.Generator, cell: float, *points) -> tuple:
    """`random_shift`, and with ``cell`` > 0 (a view cell in action units) the points, each a
    (B, ..., 2) array of actions or None, moved with their views (`shift_points`, as float32 arrays);
    with ``cell`` 0 they stay as they are, as DrQ's actions do. Returns (float32 views, *points)."""
    if pad == 0:
        return (views.astype(np.float32), *points)
    off = rng.integers(0, 2 * pad + 1, (len(views), 2))
    if cell > 0:
        points = tuple(None if p is None else shift_points(np.asarray(p, np.float32), off, pad, cell) for p in points)
    return (shift_by(views, off, pad), *points)


def shift_points(points: np.ndarray, off: np.ndarray, pad: int, cell: float) -> np.ndarray:
    """Actions (B, ..., 2: x for columns, y for rows) moved with their views by `shift_by`'s offsets:
    a view cell is ``cell`` action units; the result is brought back into [-1, 1]."""
    d = (off[:, ::-1] - pad) * cell  # (B, 2): the content moves by pad - off cells, x from the columns
    d = d.reshape((len(off),) + (1,) * (points.ndim - 2) + (2,))
    return np.clip(points - d, -1.0, 1.0).astype(np.float32)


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


def to_input(views: np.ndarray) -> torch.Tensor:
    """(B, S, S, C) views to the float (B, C, S, S) channels-last input of the convs (no copy when float32)."""
    return torch.from_numpy(np.ascontiguousarray(views, dtype=np.float32)).permute(0, 3, 1, 2)


def imitate(conv: Convs, actor: Actor, view: np.ndarray, targets: np.ndarray, label: np.ndarray, epochs: int,
            rng: np.random.Generator, batch: int = 128, lr: float = 1e-3, pad: int = 4,
            cell: float | None = None) -> float:
    """Behaviour cloning alone: the convs and the actor fitted to labels by the mean squared error of
    tanh(mean), with random shifts, for ``epochs`` passes over uint8 (N, S, S, C) views (channels
    last, as the buffers keep them), (N, 16) targets and (N, 2) labels, in minibatches drawn by
    ``rng`` with an Adam of their own. With ``cell`` (a view cell in action units) the labels, which
    are points of the view's local window, move with their shifted views (`shift_points`); without,
    they stay put, as DrQ's actions do. Returns the last pass's mean loss."""
    opt = torch.optim.Adam(list(conv.parameters()) + list(actor.parameters()), lr=lr)
    label, targets = torch.as_tensor(label).float(), torch.as_tensor(targets).float()
    n, losses = len(view), []
    for _ in range(epochs):
        losses = []
        for idx in np.array_split(rng.permutation(n), max(1, n // batch)):
            shifted, y = random_shift_moving(view[idx], pad, rng, cell or 0.0, label[idx].numpy())
            mu, _ = actor(conv(to_input(shifted)), targets[idx])
            loss = squared_miss(mu, torch.from_numpy(y))
            opt.zero_grad()
            loss.backward()
            opt.step()
            losses.append(float(loss.detach()))
    return float(np.mean(losses)) if losses else float("nan")


@torch.no_grad()
def act(conv: Convs, actor: Actor, view: np.ndarray, targets: np.ndarray, sample: bool,
        generator: torch.Generator) -> np.ndarray:
    """The actor on a batch of uint8 (B, C, S, S) views and (B, 16) targets: tanh of a sample or of the mean."""
    x = torch.from_numpy(np.ascontiguousarray(view)).float().contiguous(memory_format=torch.channels_last)
    mu, std = actor(conv(x), torch.as_tensor(targets).float())
    if sample:
        return torch.tanh(mu + std * torch.randn(mu.shape, generator=generator)).numpy()
    return torch.tanh(mu).numpy()


class SAC(nn.Module):
    """The learner: networks, optimisers and one `update` step."""

    def __init__(self, cfg: SACConfig = SACConfig(), seed: int = 0):
        super().__init__()
        torch.manual_seed(seed)
        self.cfg = cfg
        self.generator = torch.Generator().manual_seed(seed)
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

    def update(self, batch: dict, bc_batch: dict | None = None) -> dict:
        """One SAC step on a batch (the replay buffer's `sample`): critic, then every
        `actor_update_every` updates the actor and temperature, every `target_update_every` the
        target networks. Behaviour cloning on ``bc_batch`` (`LabelBuffer.sample`) when given, else on
        the batch's labels. Returns the losses as floats."""
        cfg, rng = self.cfg, self.rng
        targets, next_targets = batch["targets"], batch["next_targets"]
        action, reward, discount = batch["action"], batch["reward"], batch["discount"]
        with torch.no_grad():
            target_q = 0.0
            for _ in range(cfg.target_augs):
                nv = to_input(random_shift(batch["next_view"], cfg.pad, rng))
                mu, std = self.actor(self.conv(nv), next_targets)
                next_action, log_prob = sample_tanh_gaussian(mu, std)
                q1, q2 = self.critic_target(self.conv_target(nv), next_targets, next_action)
                target_q = target_q + (torch.min(q1, q2) - self.alpha.detach() * log_prob) / cfg.target_augs
            target_q = reward + discount * target_q
        view, action, label, anchor = self._shifted(batch["view"], action, batch.get("label"))
        conv = self.conv(to_input(view))
        aux = cfg.aux_weight > 0
        q1, q2, *logits = self.critic(conv, targets, action, truth=aux)
        critic_loss = F.mse_loss(q1, target_q) + F.mse_loss(q2, target_q)
        out = {"critic_loss": float(critic_loss.detach()), "q": float(q1.detach().mean())}
        loss = critic_loss
        if aux:
            aux_loss = F.binary_cross_entropy_with_logits(logits[0], batch["truth"].flatten(1).float())
            loss = loss + cfg.aux_weight * aux_loss
            out["aux_loss"] = float(aux_loss.detach())
        bc = cfg.bc_weight > 0
        if bc:  # the convs learn what the teacher's choice depends on (the actor's own step is below)
            if bc_batch is None:
                bc_conv, bc_targets = conv, targets
            else:
                bc_view, _, label, _ = self._shifted(bc_batch["view"], None, bc_batch["label"])
                bc_conv, bc_targets = self.conv(to_input(bc_view)), bc_batch["targets"]
            mu, _ = self.actor(bc_conv, bc_targets)
            bc_loss = squared_miss(mu, label)
            loss = loss + cfg.bc_weight * bc_loss
            out["bc_loss"] = float(bc_loss.detach())
        self.critic_opt.zero_grad(set_to_none=True)
        loss.backward()
        self.critic_opt.step()
        self.updates += 1
        if self.updates % cfg.actor_update_every == 0:
            conv = conv.detach()  # the actor never trains the convs
            mu, std = self.actor(conv, targets)
            a, log_prob = sample_tanh_gaussian(mu, std)
            q1, q2 = self.critic(conv, targets, a)
            q = torch.min(q1, q2)
            actor_loss = (self.alpha.detach() * log_prob - q).mean()
            if cfg.anchor_weight > 0:
                pull = squared_miss(mu, anchor)
                actor_loss = actor_loss + cfg.anchor_weight * q.detach().abs().mean() * pull
                out["anchor_pull"] = float(pull.detach())
            if bc:
                if bc_batch is not None:
                    mu, _ = self.actor(bc_conv.detach(), bc_targets)
                miss = squared_miss(mu, label)
                actor_loss = actor_loss + cfg.bc_weight * q.detach().abs().mean() * miss
            self.actor_opt.zero_grad(set_to_none=True)
            actor_loss.backward()
            self.actor_opt.step()
            alpha_loss = (self.alpha * (-log_prob - self.target_entropy).detach()).mean()
            self.alpha_opt.zero_grad(set_to_none=True)
            alpha_loss.backward()
            self.alpha_opt.step()
            out.update(actor_loss=float(actor_loss.detach()), alpha_loss=float(alpha_loss.detach()),
                       alpha=float(self.alpha.detach()), entropy=float(-log_prob.detach().mean()))
        if self.updates % cfg.target_update_every == 0:
            with torch.no_grad():
                for net, tgt in ((self.conv, self.conv_target), (self.critic, self.critic_target)):
                    for p, tp in zip(net.parameters(), tgt.parameters()):
                        tp.lerp_(p, cfg.critic_tau)
        return out

    def _shifted(self, views: np.ndarray, action, label) -> tuple:
        """(float views, action, label, the anchor's action 0) after DrQ's random shift of the views:
        with ``action_cell`` the actions, the labels and the action 0 move with them
        (`random_shift_moving`); without, they stay as they are (and the action 0 is 0)."""
        cfg = self.cfg
        zero = np.zeros((len(views), cfg.action_dim), np.float32) if cfg.action_cell > 0 else None
        views, *moved = random_shift_moving(views, cfg.pad, self.rng, cfg.action_cell, action, label, zero)
        action, label, zero = (None if p is None else torch.as_tensor(p) for p in moved)
        return views, action, label, 0.0 if zero is None else zero

    def pretrain(self, view: np.ndarray, targets: np.ndarray, label: np.ndarray, epochs: int) -> float:
        """Behaviour cloning alone of the convs and the actor on labelled states (`imitate`, with this
        learner's generator), then the target convs set to the new ones (the critic's heads are kept).
        Returns the last epoch's mean squared error."""
        loss = imitate(self.conv, self.actor, view, targets, label, epochs, self.rng, self.cfg.batch_size,
                       self.cfg.lr, self.cfg.pad)
        self.conv_target.load_state_dict(self.conv.state_dict())
        return loss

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
        """What acting needs: the convs and the actor (a shipped policy)."""
        return {"conv": self.conv.state_dict(), "actor": self.actor.state_dict()}


class ReplayBuffer:
    """Transitions with views stored as uint8 (channels last: (S, S, C)), within a memory budget (bytes).

    Capacity = min(capacity, budget // bytes per transition); the arrays are allocated lazily by
    the OS (np.zeros), so memory grows with what is stored. Oldest transitions are overwritten."""

    def __init__(self, view_shape: tuple, num_targets: int = 16, action_dim: int = 2, capacity: int = 100_000,
                 budget: int = 4 * 2 ** 30, truth_shape: tuple | None = None, label: bool = False):
        per = 2 * int(np.prod(view_shape)) + 2 * num_targets * 4 + action_dim * 4 + 8
        per += (int(np.prod(truth_shape)) if truth_shape else 0) + (action_dim * 4 if label else 0)
        self.capacity = int(min(capacity, budget // per))
        if self.capacity < 1:
            raise ValueError(f"a memory budget of {budget} bytes holds no transition of {per} bytes")
        n, (c, h, w) = self.capacity, view_shape
        self.view = np.zeros((n, h, w, c), np.uint8)
        self.next_view = np.zeros((n, h, w, c), np.uint8)
        self.targets = np.zeros((n, num_targets), np.float32)
        self.next_targets = np.zeros((n, num_targets), np.float32)
        self.action = np.zeros((n, action_dim), np.float32)
        self.reward = np.zeros((n, 1), np.float32)
        self.discount = np.zeros((n, 1), np.float32)
        self.truth = np.zeros((n, *truth_shape), np.uint8) if truth_shape else None  # the view's label
        self.label = np.zeros((n, action_dim), np.float32) if label else None  # the teacher's action
        self.size, self.pos = 0, 0

    def add(self, view, targets, action, reward, discount, next_view, next_targets, truth=None,
            label=None) -> None:
        """One transition; views as the environment gives them, (C, S, S); the view's truth
        (`view.truth_view`) and the teacher's action for it when the buffer keeps them."""
        i = self.pos
        for name, value in (("truth", truth), ("label", label)):
            if (value is None) != (getattr(self, name) is None):
                raise ValueError(f"this buffer keeps a {name} label per transition" if value is None
                                 else f"this buffer keeps no {name} label")
        if truth is not None:
            self.truth[i] = truth
        if label is not None:
            self.label[i] = label
        self.view[i], self.targets[i], self.action[i] = view.transpose(1, 2, 0), targets, action
        self.reward[i], self.discount[i] = reward, discount
        self.next_view[i], self.next_targets[i] = next_view.transpose(1, 2, 0), next_targets
        self.pos = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, n: int, rng: np.random.Generator) -> dict:
        if self.size == 0:
            raise ValueError("the replay buffer is empty")
        idx = rng.integers(0, self.size, n)
        batch = {"view": self.view[idx], "next_view": self.next_view[idx]}  # uint8, augmented in `SAC.update`
        for name in (f for f in self.fields if f not in batch):
            batch[name] = torch.from_numpy(getattr(self, name)[idx])
        return batch

    def state(self) -> dict:
        k = self.size
        return {"size": k, "pos": self.pos, **{name: getattr(self, name)[:k].copy() for name in self.fields}}

    def load(self, state: dict) -> None:
        k = int(state["size"])
        if k > self.capacity:
            raise ValueError(f"a saved buffer of {k} transitions does not fit a capacity of {self.capacity}")
        for name in self.fields:
            getattr(self, name)[:k] = state[name]
        self.size, self.pos = k, int(state["pos"]) % self.capacity

    FIELDS = ("view", "next_view", "targets", "next_targets", "action", "reward", "discount")

    @property
    def fields(self) -> tuple:
        """The arrays this buffer keeps: FIELDS, and "truth" and "label" when it keeps them."""
        return self.FIELDS + tuple(name for name in ("truth", "label") if getattr(self, name) is not None)


class LabelBuffer:
    """States a teacher labelled, for behaviour cloning alone: the view (uint8, channels last, as
    `ReplayBuffer` keeps it), the targets and the teacher's action, within a memory budget (bytes);
    the oldest are overwritten."""

    FIELDS = ("view", "targets", "label")

    def __init__(self, view_shape: tuple, num_targets: int = 16, action_dim: int = 2, capacity: int = 1_000_000,
                 budget: int = 2 * 2 ** 30):
        per = int(np.prod(view_shape)) + num_targets * 4 + action_dim * 4
        self.capacity = int(min(capacity, budget // per))
        if self.capacity < 1:
            raise ValueError(f"a memory budget of {budget} bytes holds no labelled state of {per} bytes")
        n, (c, h, w) = self.capacity, view_shape
        self.view = np.zeros((n, h, w, c), np.uint8)
        self.targets = np.zeros((n, num_targets), np.float32)
        self.label = np.zeros((n, action_dim), np.float32)
        self.size, self.pos = 0, 0

    def add(self, view, targets, label) -> None:
        """One labelled state; the view as the environment gives it, (C, S, S)."""
        i = self.pos
        self.view[i], self.targets[i], self.label[i] = view.transpose(1, 2, 0), targets, label
        self.pos = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, n: int, rng: np.random.Generator) -> dict:
        if self.size == 0:
            raise ValueError("the label buffer is empty")
        idx = rng.integers(0, self.size, n)
        return {"view": self.view[idx], "targets": torch.from_numpy(self.targets[idx]),
                "label": torch.from_numpy(self.label[idx])}


def concat_batches(a: dict, b: dict) -> dict:
    """Symmetric sampling (RLPD): half a batch from each buffer."""
    return {k: np.concatenate([a[k], b[k]]) if isinstance(a[k], np.ndarray) else torch.cat([a[k], b[k]]) for k in a}


@dataclass
class NStep:
    """Folds consecutive decisions of one environment into n-step transitions.

    Each decision's (view, targets, action, reward, steps, terminal, and the view's truth label and
    the teacher's action, or None); `push` returns the transitions that are complete: the oldest
    decision with the next n rewards discounted by gamma ** (steps / 25), as `ReplayBuffer.add`'s
    arguments."""

    n: int
    gamma: float
    interval: int = 25
    pending: list = field(default_factory=list)

    def push(self, view, targets, action, reward, steps, next_view, next_targets, terminated, truncated,
             truth=None, label=None) -> list:
        self.pending.append((view, targets, action, float(reward), int(steps), truth, label))
        out = []
        end = terminated or truncated
        while self.pending and (len(self.pending) >= self.n or end):
            ret, disc = 0.0, 1.0
            for (_, _, _, r, s, _, _) in self.pending[:self.n]:
                ret += disc * r
                disc *= self.gamma ** (s / self.interval)
            v, t, a = self.pending[0][:3]
            out.append((v, t, a, ret, 0.0 if terminated else disc, next_view, next_targets, *self.pending[0][5:]))
            self.pending.pop(0)
            if not end:
                break
        return out
