"""Training the map prior on pairs of `prior.data` (supervised, no RL), and measuring one.

`PriorTrainer(out, data, validation, config).run()` trains a `net.PriorNet` from scratch with a
masked binary cross-entropy on the soft potentials (`masked_losses`: object potentials on the
object mask, the area potential on the frontier mask, the two means added), Adam (PONI's lr 1e-3)
with a cosine schedule over the planned updates, and the eight flips / 90 degree rotations of the
map as augmentation. The run directory holds ``checkpoint.pt`` (written atomically every
``checkpoint_minutes``; the previous one kept as ``checkpoint.prev.pt``), ``log.csv`` (one line per
validation) and, at the end, ``prior.pt`` (`net.save_prior`): the weights of the best validation
loss, and ``prior.json``: its data, updates, epochs, hours and the per-output held-out losses and
mean absolute errors on the validation homes (`evaluate`) beside those of a constant that knows no
map (each output's mean training target, `constant_net`), also as a table in ``held_out.md``. A
stopped run resumes where its checkpoint left it (``resume``); one training per directory (an OS lock).
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from mjmultion import catalog
from mjmultion.checkpoints import has_checkpoint, load_checkpoint, locked_run, save_checkpoint
from mjmultion.prior.features import FACTOR, INPUTS, OUTPUTS

NUM_OBJECTS = len(catalog.GOAL_CLASSES)


@dataclass(frozen=True)
class PriorTrainConfig:
    """The prior's training recipe (the defaults are the shipped prior's)."""

    base: int = 16
    levels: int = 4
    convs: int = 1
    batch: int = 16
    lr: float = 1e-3  # PONI's
    weight_decay: float = 0.0
    epochs: float = 5.0  # passes over the training pairs; the cosine schedule spans them (30k pairs: ~9k updates)
    hours: float = 3.0  # stop (and keep the best so far) after this much training time
    validate_every: int = 500  # updates
    checkpoint_minutes: float = 10.0
    validation_pairs: int = 2000  # at most, drawn evenly from the validation shards
    seed: int = 0
    # torch threads: on the shared 2-core machine (load 7) one thread ran a tiny training 2.5-7x faster than
    # two, which mostly waited for each other; give 2 on an idle machine (not part of the recipe)
    threads: int = 1

    def __post_init__(self) -> None:
        for name in ("base", "levels", "convs", "batch", "validate_every", "validation_pairs", "threads"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"{name} must be a positive integer, got {v!r}")
        for name in ("lr", "epochs", "hours", "checkpoint_minutes"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be a positive number, got {v!r}")


# ---- data ---------------------------------------------------------------------------------------------
class Pairs:
    """The pairs of some shards in memory, still packed (`prior.data`'s layout), and their batches."""

    def __init__(self, shards, limit: int | None = None):
        inputs, episode, area, om, am, objects, homes = [], [], [], [], [], [], []
        size = None
        for path in shards:
            with np.load(path) as d:
                s = int(d["size"])
                if size is not None and s != size:
                    raise ValueError(f"{path} holds {s} x {s} pairs; the others are {size} x {size}")
                size = s
                inputs.append(d["inputs"])
                episode.append(d["episode"].astype(np.int64) + sum(len(o) for o in objects))
                area.append(d["area"])
                om.append(d["object_mask"])
                am.append(d["area_mask"])
                objects.append(d["objects"])
                homes += [Path(path).stem] * len(d["inputs"])
        self.size = size
        self.inputs, self.episode = np.concatenate(inputs), np.concatenate(episode)
        self.area, self.object_mask, self.area_mask = np.concatenate(area), np.concatenate(om), np.concatenate(am)
        self.objects, self.homes = np.concatenate(objects), homes
        if limit is not None and len(self.inputs) > limit:
            pick = np.linspace(0, len(self.inputs) - 1, limit).round().astype(int)
            for name in ("inputs", "episode", "area", "object_mask", "area_mask"):
                setattr(self, name, getattr(self, name)[pick])
            self.homes = [homes[i] for i in pick]

    def __len__(self) -> int:
        return len(self.inputs)

    @property
    def map_size(self) -> int:
        return self.size * FACTOR

    def batch(self, pick: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(inputs (B, len(INPUTS), S, S), targets (B, len(OUTPUTS), S, S), masks (B, len(OUTPUTS), S, S)),
        float32 each."""
        s = self.size
        x = np.unpackbits(self.inputs[pick], axis=-1, count=s).astype(np.float32)
        y = np.empty((len(pick), len(OUTPUTS), s, s), np.float32)
        y[:, :NUM_OBJECTS] = self.objects[self.episode[pick]] / 255.0
        y[:, NUM_OBJECTS] = self.area[pick] / 255.0
        m = np.empty_like(y)
        m[:, :NUM_OBJECTS] = np.unpackbits(self.object_mask[pick], axis=-1, count=s)[:, None]
        m[:, NUM_OBJECTS] = np.unpackbits(self.area_mask[pick], axis=-1, count=s)
        return x, y, m


def augment(tensors, gen):
    """The same random flip and 90 degree rotation (one of eight) of each sample's maps (torch tensors
    (B, C, S, S))."""
    import torch

    b = tensors[0].shape[0]
    turn = torch.randint(0, 4, (b,), generator=gen)
    flip = torch.randint(0, 2, (b,), generator=gen)
    out = [t.clone() for t in tensors]
    for i in range(b):
        for t, o in zip(tensors, out):
            v = torch.rot90(t[i], int(turn[i]), dims=(-2, -1))
            o[i] = v.flip(-1) if flip[i] else v
    return out


def masked_losses(logits, targets, masks):
    """(loss, per-output sums of BCE, of absolute error and of mask cells: tensors (len(OUTPUTS),)).

    loss = the object potentials' masked mean BCE + the area potential's masked mean BCE."""
    import torch.nn.functional as F

    bce = F.binary_cross_entropy_with_logits(logits, targets, reduction="none") * masks
    err = (logits.sigmoid() - targets).abs() * masks
    bce_sum, err_sum, cells = bce.sum((0, 2, 3)), err.sum((0, 2, 3)), masks.sum((0, 2, 3))
    obj = bce_sum[:NUM_OBJECTS].sum() / cells[:NUM_OBJECTS].sum().clamp(min=1)
    area = bce_sum[NUM_OBJECTS] / cells[NUM_OBJECTS].clamp(min=1)
    return obj + area, bce_sum.detach(), err_sum.detach(), cells.detach()


def evaluate(net, pairs: Pairs, batch: int = 32) -> dict:
    """Masked BCE and mean absolute error per output (and the loss) of a net on pairs."""
    import torch

    was = net.training
    net.eval()
    sums = np.zeros((3, len(OUTPUTS)))
    with torch.inference_mode():
        for i in range(0, len(pairs), batch):
            x, y, m = (torch.from_numpy(a) for a in pairs.batch(np.arange(i, min(i + batch, len(pairs)))))
            _, b, e, c = masked_losses(net(x), y, m)
            sums += np.stack([b.numpy(), e.numpy(), c.numpy()])
    net.train(was)
    bce, err, cells = sums
    per = {name: {"bce": _ratio(bce[j], cells[j]), "mae": _ratio(err[j], cells[j]), "cells": int(cells[j])}
           for j, name in enumerate(OUTPUTS)}
    obj = bce[:NUM_OBJECTS].sum() / max(cells[:NUM_OBJECTS].sum(), 1)
    area = bce[NUM_OBJECTS] / max(cells[NUM_OBJECTS], 1)
    return {"loss": round(float(obj + area), 5), "object_bce": round(float(obj), 5), "area_bce": round(float(area), 5),
            "object_mae": _ratio(err[:NUM_OBJECTS].sum(), cells[:NUM_OBJECTS].sum()), "outputs": per,
            "pairs": len(pairs)}


def target_means(pairs: Pairs, batch: int = 64) -> np.ndarray:
    """(len(OUTPUTS),) each output's mean target under its mask over the pairs."""
    total, cells = np.zeros(len(OUTPUTS)), np.zeros(len(OUTPUTS))
    for i in range(0, len(pairs), batch):
        _, y, m = pairs.batch(np.arange(i, min(i + batch, len(pairs))))
        total += (y * m).sum((0, 2, 3))
        cells += m.sum((0, 2, 3))
    return (total / np.maximum(cells, 1)).astype(np.float32)


def constant_net(means: np.ndarray):
    """A stand-in net predicting each output's mean everywhere: the baseline that knows no map."""
    import torch

    logit = torch.logit(torch.as_tensor(means).clamp(1e-4, 1 - 1e-4))

    class Constant(torch.nn.Module):
        def forward(self, x):
            return logit[None, :, None, None].expand(x.shape[0], -1, *x.shape[-2:])

    return Constant()


def held_out_table(validation: dict, baseline: dict | None = None) -> str:
    """A Markdown table of `evaluate`'s figures: per output, the masked BCE, the mean absolute error of
    the potential and the cells they are taken over (for docs/prior.md); with a baseline (`evaluate` of
    `constant_net`), its mean absolute error beside."""
    extra = baseline is not None
    lines = ["| output | masked BCE | mean abs. error |" + (" constant's error |" if extra else "") + " cells |",
             "|---|---:|---:|" + ("---:|" if extra else "") + "---:|"]
    for name, row in validation["outputs"].items():
        base = f" {baseline['outputs'][name]['mae']} |" if extra else ""
        lines.append(f"| {name} | {row['bce']} | {row['mae']} |{base} {row['cells']} |")
    base = f" {baseline['object_mae']} |" if extra else ""
    lines.append(f"| objects (all six) | {validation['object_bce']} | {validation['object_mae']} |{base} |")
    return "\n".join(lines) + "\n"


def _ratio(a: float, b: float) -> float | None:
    return round(float(a / b), 5) if b > 0 else None


# ---- training -----------------------------------------------------------------------------------------
class PriorTrainer:
    """One training run in a directory (see the module docstring)."""

    def __init__(self, out, data, validation, config: PriorTrainConfig = PriorTrainConfig(), resume: bool = False):
        from mjmultion.prior import data as prior_data

        self.out, self.config, self.resume = Path(out), config, resume
        self.data_meta, self.shards = prior_data.read_data(data, "train")
        self.val_meta, self.val_shards = prior_data.read_data(validation, "validation")
        self.data_dir, self.val_dir = Path(data), Path(validation)

    def run(self, progress: bool = True) -> dict:
        return locked_run(self.out, lambda: self._run(progress))

    def _run(self, progress: bool) -> dict:
        import torch
        from tqdm import tqdm

        from mjmultion.prior.net import PriorNet, PriorNetConfig, save_prior

        cfg = self.config
        torch.set_num_threads(cfg.threads)
        pairs, val = Pairs(self.shards), Pairs(self.val_shards, cfg.validation_pairs)
        if val.size != pairs.size:
            raise ValueError(f"the validation pairs are {val.size} x {val.size} cells, the training pairs "
                             f"{pairs.size} x {pairs.size}: make both with the same map size")
        n = len(pairs)
        torch.manual_seed(cfg.seed)
        per_epoch = max(1, n // cfg.batch)
        total = max(1, int(round(cfg.epochs * per_epoch)))
        net = PriorNet(PriorNetConfig(cfg.base, cfg.levels, cfg.convs))
        opt = torch.optim.Adam(net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
        sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda u: 0.5 * (1 + math.cos(math.pi * min(u, total) / total)))
        gen = torch.Generator().manual_seed(cfg.seed)
        state = {"update": 0, "seconds": 0.0, "best": math.inf, "best_update": 0, "best_state": None}
        if has_checkpoint(self.out):
            if not self.resume:
                raise RuntimeError(f"{self.out} holds a prior training already; resume it with --resume "
                                   "or give another --out")
            state = load_checkpoint(self.out, _recipe(self.config), net, opt, sched, gen)
        elif self.resume:
            raise RuntimeError(f"--resume: {self.out} holds no checkpoint to resume")
        log = self.out / "log.csv"
        if not log.exists():
            log.write_text("update,epoch,hours,loss,val_loss,val_object_bce,val_area_bce,val_object_mae\n")
        bar = tqdm(total=total, initial=state["update"], unit="upd", disable=not progress, dynamic_ncols=True)
        started, last_ckpt, losses = time.perf_counter(), time.perf_counter(), []
        base_seconds = state["seconds"]
        net.train()
        while state["update"] < total:
            epoch, pos = divmod(state["update"], per_epoch)
            order = np.random.default_rng([cfg.seed, epoch]).permutation(n)
            pick = np.sort(order[pos * cfg.batch:(pos + 1) * cfg.batch])
            x, y, m = augment([torch.from_numpy(a) for a in pairs.batch(pick)], gen)
            loss = masked_losses(net(x), y, m)[0]
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            sched.step()
            state["update"] += 1
            losses.append(loss.item())
            bar.update(1)
            hours = (base_seconds + time.perf_counter() - started) / 3600
            done = state["update"] >= total or hours >= cfg.hours
            if state["update"] % cfg.validate_every == 0 or done:
                v = evaluate(net, val)
                if v["loss"] < state["best"]:
                    state["best"], state["best_update"] = v["loss"], state["update"]
                    state["best_state"] = {k: t.detach().clone() for k, t in net.state_dict().items()}
                with log.open("a") as f:
                    f.write(f"{state['update']},{state['update'] / per_epoch:.3f},{hours:.4f},{np.mean(losses):.5f},"
                            f"{v['loss']},{v['object_bce']},{v['area_bce']},{v['object_mae']}\n")
                bar.set_postfix_str(f"loss {np.mean(losses):.4f} val {v['loss']:.4f}")
                losses = []
            if done or time.perf_counter() - last_ckpt >= 60 * cfg.checkpoint_minutes:
                state["seconds"] = base_seconds + time.perf_counter() - started
                save_checkpoint(self.out, _recipe(self.config), net, opt, sched, gen, state)
                last_ckpt = time.perf_counter()
            if hours >= cfg.hours:
                break
        bar.close()
        state["seconds"] = base_seconds + time.perf_counter() - started
        save_checkpoint(self.out, _recipe(self.config), net, opt, sched, gen, state)
        best = PriorNet(net.config)
        best.load_state_dict(state["best_state"] or net.state_dict())
        held_out = evaluate(best, val)
        # what knowing no map gives: each output's mean over (up to validation_pairs) training pairs
        sample = Pairs(self.shards, cfg.validation_pairs) if n > cfg.validation_pairs else pairs
        baseline = evaluate(constant_net(target_means(sample)), val)
        meta = {"data": {"train": str(self.data_dir), "train_pairs": int(n), "train_homes": len(self.shards),
                         "data_options": self.data_meta["config"], "validation": str(self.val_dir),
                         "validation_pairs": len(val), "validation_homes": len(self.val_shards),
                         "validation_options": self.val_meta["config"]},
                "recipe": _recipe(cfg), "updates": state["update"], "epochs": round(state["update"] / per_epoch, 3),
                "best_update": state["best_update"], "hours": round(state["seconds"] / 3600, 3),
                "inputs": list(INPUTS), "outputs": list(OUTPUTS), "validation": held_out,
                "constant_baseline": baseline}
        path = save_prior(self.out / "prior.pt", best, pairs.map_size, meta)
        (self.out / "prior.json").write_text(json.dumps(meta, indent=1) + "\n")
        (self.out / "held_out.md").write_text(f"Held out: {len(val)} pairs of {len(self.val_shards)} validation "
                                              f"homes ({self.val_dir}), best update {state['best_update']}.\n\n"
                                              + held_out_table(held_out, baseline))
        return {"prior": str(path), "val_loss": held_out["loss"], "val_object_mae": held_out["object_mae"],
                "updates": state["update"], "hours": meta["hours"]}


def _recipe(cfg: PriorTrainConfig) -> dict:
    d = asdict(cfg)
    d.pop("hours")  # a resumed run may be given more time
    d.pop("threads")  # or another machine
    return d
