"""The learner's transitions: n-step folding of decisions, the replay buffer and its chunks on disk.

A transition is one decision (or, with n-step returns, the decisions folded into it): the
policy's view and targets, the action, the reward (summed over the low-level steps, the later
decisions' discounted by gamma ** (steps / 25)), ``steps`` (the low-level steps of every decision
folded in: `sac.td_target` discounts the bootstrap by gamma ** (steps / 25)), ``terminated``
(1.0 after a real end: no bootstrap; a truncation by the step limit is 0.0) and the next view and
targets. Views are stored as uint8, channels last, and written to disk bit-packed (their values
are 0/1).
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from mjmultion.agents.base import LTG_INTERVAL


class TrainingError(RuntimeError):
    """A training run that cannot go on: a damaged or mismatched run directory, a lost worker, a NaN."""


FIELDS = ("view", "next_view", "targets", "next_targets", "action", "reward", "steps", "terminated")


class ReplayBuffer:
    """Transitions with views stored as uint8 (channels last: (S, S, C)), within a memory budget (bytes).

    Capacity = min(capacity, budget // bytes per transition); the arrays are allocated lazily by
    the OS (np.zeros), so memory grows with what is stored. Oldest transitions are overwritten."""

    def __init__(self, view_shape: tuple, num_targets: int = 16, action_dim: int = 2, capacity: int = 100_000,
                 budget: int = 4 * 2 ** 30):
        per = 2 * int(np.prod(view_shape)) + 2 * num_targets * 4 + action_dim * 4 + 12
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
        self.steps = np.zeros((n, 1), np.float32)
        self.terminated = np.zeros((n, 1), np.float32)
        self.size, self.pos = 0, 0

    def add(self, view, targets, action, reward, steps, terminated, next_view, next_targets) -> None:
        """One transition; views as the environment gives them, (C, S, S)."""
        i = self.pos
        self.view[i], self.targets[i], self.action[i] = view.transpose(1, 2, 0), targets, action
        self.reward[i], self.steps[i], self.terminated[i] = reward, steps, float(terminated)
        self.next_view[i], self.next_targets[i] = next_view.transpose(1, 2, 0), next_targets
        self.pos = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, n: int, rng: np.random.Generator) -> dict:
        """n transitions drawn with replacement: the views as uint8 arrays (augmented in `SAC.update`),
        the rest as CPU tensors."""
        if self.size == 0:
            raise ValueError("the replay buffer is empty")
        idx = rng.integers(0, self.size, n)
        batch = {"view": self.view[idx], "next_view": self.next_view[idx]}
        for name in FIELDS[2:]:
            batch[name] = torch.from_numpy(getattr(self, name)[idx])
        return batch

    def load_chunk(self, path: Path) -> None:
        """Append a chunk written by `save_chunk`."""
        if not path.is_file():
            raise TrainingError(f"the checkpoint needs replay chunk {path}, which is missing")
        c = read_chunk(path)
        for i in range(len(c["view"])):
            self.add(*(c[name][i] for name in ("view", "targets", "action", "reward", "steps", "terminated",
                                               "next_view", "next_targets")))


def concat_batches(a: dict, b: dict) -> dict:
    """Symmetric sampling (RLPD): half a batch from each buffer."""
    return {k: np.concatenate([a[k], b[k]]) if isinstance(a[k], np.ndarray) else torch.cat([a[k], b[k]]) for k in a}


@dataclass
class NStep:
    """Folds consecutive decisions of one environment into n-step transitions.

    Each decision's (view, targets, action, reward, steps, next view, next targets, terminated,
    truncated); `push` returns the transitions that are complete, as `ReplayBuffer.add`'s
    arguments: the oldest decision with the next n rewards, each discounted by gamma ** (steps / 25)
    of the decisions before it, and the steps of all n."""

    n: int
    gamma: float
    interval: int = LTG_INTERVAL
    pending: list = field(default_factory=list)

    def push(self, view, targets, action, reward, steps, next_view, next_targets, terminated, truncated) -> list:
        self.pending.append((view, targets, action, float(reward), int(steps)))
        out = []
        end = terminated or truncated
        while self.pending and (len(self.pending) >= self.n or end):
            ret, disc, total = 0.0, 1.0, 0
            for (_, _, _, r, s) in self.pending[:self.n]:
                ret += disc * r
                disc *= self.gamma ** (s / self.interval)
                total += s
            v, t, a = self.pending[0][:3]
            out.append((v, t, a, ret, float(total), float(bool(terminated)), next_view, next_targets))
            self.pending.pop(0)
            if not end:
                break
        return out


# ---- chunks on disk: bit-packed views ------------------------------------------------------------
def _write_npz(path: Path, **arrays) -> None:
    """np.savez to a temporary file, then renamed: a chunk on disk is whole or absent."""
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez(tmp, **arrays)
    os.replace(tmp, path)


def _unpack(bits: np.ndarray, shape) -> np.ndarray:
    shape = tuple(int(v) for v in shape)
    return np.unpackbits(bits, count=int(np.prod(shape))).reshape(shape)


def save_chunk(path: Path, transitions: list) -> None:
    """Transitions (`NStep.push`'s) as one .npz, the views bit-packed."""
    view, targets, action, reward, steps, terminated, next_view, next_targets = (np.stack(x) for x in
                                                                                 zip(*transitions))
    for v in (view, next_view):
        if v.max(initial=0) > 1:
            raise TrainingError("views hold values above 1: they cannot be bit-packed")
    _write_npz(path, shape=np.array(view.shape), view=np.packbits(view), next_view=np.packbits(next_view),
               targets=targets, action=action, reward=reward, steps=steps, terminated=terminated,
               next_targets=next_targets)


def read_chunk(path: Path) -> dict:
    """One replay chunk (`save_chunk`) as arrays, the views unpacked to uint8 (N, C, S, S)."""
    with np.load(path) as z:
        if "steps" not in z:
            raise TrainingError(f"{path} is a replay chunk of an older version (no steps): start a new run")
        chunk = {name: z[name] for name in ("targets", "action", "reward", "steps", "terminated", "next_targets")}
        for name in ("view", "next_view"):
            chunk[name] = _unpack(z[name], z["shape"])
    return chunk
