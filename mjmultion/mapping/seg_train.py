"""Training the segmenter on rendered frames, and measuring one: IoU, precision, recall, confusion.

`train_segmenter(out, frames, validation, config)` trains a `segnet.SegNet` from scratch with
class-weighted cross-entropy on half-resolution targets (the net's output size), AdamW and a cosine
learning rate over the planned updates, random horizontal flips and brightness / contrast jitter.
The run directory holds ``checkpoint.pt`` (written atomically every ``checkpoint_minutes``; the
previous one kept as ``checkpoint.prev.pt``), ``log.csv`` (one line per validation) and, at the end,
``segmenter.pt``: the weights of the best validation mean IoU over the six goal classes, with the
confidence threshold that maximises it on the validation frames (pixels below it count as nothing,
as in the mapper), and ``segmenter.json`` (its frames, updates, hours and IoU table). A stopped run
resumes where its checkpoint left it (`--resume`); one training per directory (an OS lock).

`confusion(segmenter, shards)` counts (truth, prediction) pixel pairs at the frame's full size;
`scores(matrix)` gives per-class IoU, precision and recall and the means over the goal classes and
over the classes present.
"""

from __future__ import annotations

import json
import math
import os
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from mjmultion import catalog
from mjmultion.checkpoints import has_checkpoint, load_checkpoint, locked_run, save_checkpoint
from mjmultion.mapping.segnet import NUM_OUTPUTS

THRESHOLDS = tuple(round(0.05 * i, 2) for i in range(20))  # the confidence thresholds tried
GOAL_IDS = tuple(catalog.class_id(c) for c in catalog.GOAL_CLASSES)


@dataclass(frozen=True)
class SegTrainConfig:
    """The segmenter's training recipe (the defaults are the shipped segmenter's)."""

    widths: tuple[int, int, int] = (16, 32, 64)
    decoder: int = 16
    blocks: int = 2
    batch: int = 32
    lr: float = 2e-3
    weight_decay: float = 1e-4
    epochs: float = 6.0  # passes over the training frames; the cosine schedule spans them
    hours: float = 3.0  # stop (and keep the best so far) after this much training time
    validate_every: int = 500  # updates
    checkpoint_minutes: float = 10.0
    validation_frames: int = 1200  # at most, drawn evenly from the validation shards
    seed: int = 0

    def __post_init__(self) -> None:
        object.__setattr__(self, "widths", tuple(int(w) for w in self.widths))
        for name in ("batch", "validate_every", "validation_frames"):
            if int(getattr(self, name)) < 1:
                raise ValueError(f"{name} must be a positive integer, got {getattr(self, name)!r}")
        for name in ("lr", "epochs", "hours", "checkpoint_minutes"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be a positive number, got {v!r}")


# ---- data ---------------------------------------------------------------------------------------------
def load_shards(shards, limit: int | None = None) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """(rgb (N, H, W, 3) uint8, labels (N, H, W) uint8, the home of each frame), limit: evenly drawn."""
    rgbs, labels, homes = [], [], []
    for path in shards:
        with np.load(path) as d:
            rgbs.append(d["rgb"])
            labels.append(d["labels"])
            homes += [Path(path).stem] * len(d["rgb"])
    rgb, lab = np.concatenate(rgbs), np.concatenate(labels)
    if limit is not None and len(rgb) > limit:
        pick = np.linspace(0, len(rgb) - 1, limit).round().astype(int)
        rgb, lab, homes = rgb[pick], lab[pick], [homes[i] for i in pick]
    return rgb, lab, homes


def class_weights(labels: np.ndarray) -> np.ndarray:
    """Inverse square root of each output's pixel frequency, normalised to mean 1 over the present ones
    (absent classes: weight 1)."""
    counts = np.bincount(labels[:, ::2, ::2].ravel(), minlength=NUM_OUTPUTS).astype(np.float64)
    w = np.ones(NUM_OUTPUTS)
    present = counts > 0
    w[present] = 1.0 / np.sqrt(counts[present] / counts[present].sum())
    w[present] /= w[present].mean()
    return w.astype(np.float32)


def augment(rgb, labels, gen):
    """Random horizontal flips and brightness / contrast jitter (torch tensors, B x 3 x H x W in [0, 1])."""
    import torch

    flip = torch.rand(rgb.shape[0], generator=gen) < 0.5
    rgb = torch.where(flip[:, None, None, None], rgb.flip(-1), rgb)
    labels = torch.where(flip[:, None, None], labels.flip(-1), labels)
    gain = 1.0 + 0.25 * (2 * torch.rand(rgb.shape[0], 1, 1, 1, generator=gen) - 1)
    bias = 0.08 * (2 * torch.rand(rgb.shape[0], 1, 1, 1, generator=gen) - 1)
    mean = rgb.mean(dim=(1, 2, 3), keepdim=True)
    return ((rgb - mean) * gain + mean + bias).clamp_(0, 1), labels


# ---- measuring ----------------------------------------------------------------------------------------
def predict_batches(net, rgb: np.ndarray, batch: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """(ids, confidence) at the frames' full size for an unfused or fused net."""
    import torch

    from mjmultion.mapping.segnet import frames_to_tensor

    ids, conf = [], []
    was = net.training
    net.eval()
    with torch.inference_mode():
        for i in range(0, len(rgb), batch):
            p = net(frames_to_tensor(rgb[i:i + batch])).softmax(1)
            c, k = p.max(1)
            ids.append(k.numpy().astype(np.uint8).repeat(2, 1).repeat(2, 2))
            conf.append(c.numpy().astype(np.float16).repeat(2, 1).repeat(2, 2))
    net.train(was)
    return np.concatenate(ids), np.concatenate(conf)


def confusion_of(truth: np.ndarray, pred: np.ndarray) -> np.ndarray:
    """(NUM_OUTPUTS, NUM_OUTPUTS) int64 counts: row = true class, column = predicted class."""
    key = truth.astype(np.int64).ravel() * NUM_OUTPUTS + pred.astype(np.int64).ravel()
    return np.bincount(key, minlength=NUM_OUTPUTS ** 2).reshape(NUM_OUTPUTS, NUM_OUTPUTS)


def thresholded(ids: np.ndarray, conf: np.ndarray, threshold: float) -> np.ndarray:
    return np.where(conf >= threshold, ids, 0).astype(np.uint8)


def scores(matrix: np.ndarray) -> dict:
    """Per class (catalogue names, and "nothing"): IoU, precision, recall, true pixels; the mean IoU
    over the goal classes and over the object classes that appear in the truth."""
    m = matrix.astype(np.float64)
    tp = np.diag(m)
    true, predicted = m.sum(1), m.sum(0)
    union = true + predicted - tp
    per = {}
    for i in range(NUM_OUTPUTS):
        name = "nothing" if i == 0 else catalog.class_name(i)
        per[name] = {"iou": _ratio(tp[i], union[i]), "precision": _ratio(tp[i], predicted[i]),
                     "recall": _ratio(tp[i], true[i]), "pixels": int(true[i])}
    goal = [per[c]["iou"] for c in catalog.GOAL_CLASSES if per[c]["pixels"] > 0]
    objects = [per[catalog.class_name(i)]["iou"] for i in range(1, NUM_OUTPUTS) if true[i] > 0]
    return {"classes": per, "goal_miou": _mean(goal), "object_miou": _mean(objects),
            "goal_classes_seen": len(goal), "object_classes_seen": len(objects), "pixels": int(m.sum())}


def _ratio(a: float, b: float) -> float | None:
    return round(float(a / b), 4) if b > 0 else None


def _mean(values) -> float | None:
    values = [v for v in values if v is not None]
    return round(float(np.mean(values)), 4) if values else None


def best_threshold(truth: np.ndarray, ids: np.ndarray, conf: np.ndarray) -> tuple[float, list]:
    """The confidence threshold (of THRESHOLDS) with the highest goal-class mean IoU, and the curve."""
    curve = []
    for t in THRESHOLDS:
        s = scores(confusion_of(truth, thresholded(ids, conf, t)))
        curve.append([t, s["goal_miou"], s["object_miou"]])
    best = max(curve, key=lambda row: (row[1] or 0.0, -row[0]))
    return float(best[0]), curve


# ---- training -----------------------------------------------------------------------------------------
class SegTrainer:
    """One training run in a directory (see the module docstring)."""

    def __init__(self, out, frames, validation, config: SegTrainConfig, resume: bool = False):
        from mjmultion.mapping import seg_data

        self.out, self.config = Path(out), config
        self.frames_meta, self.shards = seg_data.read_frames(frames, "train")
        self.val_meta, self.val_shards = seg_data.read_frames(validation, "validation")
        self.frames_dir, self.val_dir, self.resume = Path(frames), Path(validation), resume

    def run(self, progress: bool = True) -> dict:
        return locked_run(self.out, lambda: self._run(progress))

    def _run(self, progress: bool) -> dict:
        import torch
        import torch.nn.functional as F
        from tqdm import tqdm

        from mjmultion.mapping.segmenter import save_segmenter
        from mjmultion.mapping.segnet import SegNet, SegNetConfig, frames_to_tensor

        cfg = self.config
        torch.set_num_threads(max(1, os.cpu_count() or 1))
        rgb, labels, _ = load_shards(self.shards)
        val_rgb, val_labels, _ = load_shards(self.val_shards, cfg.validation_frames)
        weights = torch.as_tensor(class_weights(labels))
        n = len(rgb)
        torch.manual_seed(cfg.seed)
        per_epoch = max(1, n // cfg.batch)
        total = max(1, int(round(cfg.epochs * per_epoch)))
        net = SegNet(SegNetConfig(cfg.widths, cfg.decoder, cfg.blocks))
        opt = torch.optim.AdamW(net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
        sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda u: 0.5 * (1 + math.cos(math.pi * min(u, total) / total)))
        gen = torch.Generator().manual_seed(cfg.seed)
        state = {"update": 0, "seconds": 0.0, "best": -1.0, "best_update": 0, "best_state": None}
        if has_checkpoint(self.out):
            if not self.resume:
                raise RuntimeError(f"{self.out} holds a segmenter training already; resume it with --resume "
                                   "or give another --out")
            state = load_checkpoint(self.out, _recipe(self.config), net, opt, sched, gen)
        elif self.resume:
            raise RuntimeError(f"--resume: {self.out} holds no checkpoint to resume")
        log = self.out / "log.csv"
        if not log.exists():
            log.write_text("update,epoch,hours,loss,val_goal_miou,val_object_miou\n")
        bar = tqdm(total=total, initial=state["update"], unit="upd", disable=not progress, dynamic_ncols=True)
        started, last_ckpt, losses = time.perf_counter(), time.perf_counter(), []
        base_seconds = state["seconds"]
        net.train()
        while state["update"] < total:
            epoch, pos = divmod(state["update"], per_epoch)
            order = np.random.default_rng([cfg.seed, epoch]).permutation(n)
            pick = np.sort(order[pos * cfg.batch:(pos + 1) * cfg.batch])
            x, y = augment(frames_to_tensor(rgb[pick]), torch.as_tensor(labels[pick][:, ::2, ::2]).long(), gen)
            loss = F.cross_entropy(net(x), y, weight=weights)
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
                s = scores(confusion_of(val_labels, predict_batches(net, val_rgb)[0]))
                goal = s["goal_miou"] or 0.0
                if goal > state["best"]:
                    state["best"], state["best_update"] = goal, state["update"]
                    state["best_state"] = {k: v.detach().clone() for k, v in net.state_dict().items()}
                with log.open("a") as f:
                    f.write(f"{state['update']},{state['update'] / per_epoch:.3f},{hours:.4f},"
                            f"{np.mean(losses):.4f},{s['goal_miou']},{s['object_miou']}\n")
                bar.set_postfix_str(f"loss {np.mean(losses):.3f} val goal mIoU {goal:.3f}")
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
        best = SegNet(net.config)
        best.load_state_dict(state["best_state"] or net.state_dict())
        ids, conf = predict_batches(best, val_rgb)
        threshold, curve = best_threshold(val_labels, ids, conf)
        val = scores(confusion_of(val_labels, thresholded(ids, conf, threshold)))
        meta = {"frames": {"train": str(self.frames_dir), "train_frames": int(n), "train_homes": len(self.shards),
                           "frame_options": self.frames_meta["config"], "validation": str(self.val_dir),
                           "validation_frames": int(len(val_rgb)), "validation_homes": len(self.val_shards)},
                "recipe": _recipe(cfg), "updates": state["update"], "epochs": round(state["update"] / per_epoch, 3),
                "best_update": state["best_update"], "hours": round(state["seconds"] / 3600, 3),
                "threshold_curve": curve, "validation": val}
        path = save_segmenter(self.out / "segmenter.pt", best, threshold, meta)
        (self.out / "segmenter.json").write_text(json.dumps(meta, indent=1) + "\n")
        return {"segmenter": str(path), "threshold": threshold, "val_goal_miou": val["goal_miou"],
                "updates": state["update"], "hours": meta["hours"]}


def _recipe(cfg: SegTrainConfig) -> dict:
    d = asdict(cfg)
    d["widths"] = list(cfg.widths)
    d.pop("hours")  # a resumed run may be given more time
    return d


def evaluate_segmenter(segmenter, frames_dir, batch: int = 64) -> dict:
    """Scores (`scores`) of a loaded segmenter on a frames directory, thresholded as the mapper does,
    with the confusion matrix; per home kind as well (shipped and procedural)."""
    from mjmultion.mapping import seg_data

    meta, shards = seg_data.read_frames(frames_dir)
    total = np.zeros((NUM_OUTPUTS, NUM_OUTPUTS), dtype=np.int64)
    by_home = {}
    for path in shards:
        rgb, labels, _ = load_shards([path])
        ids, conf = predict_batches(segmenter.net, rgb, batch)
        m = confusion_of(labels, thresholded(ids, conf, segmenter.threshold))
        by_home[path.stem] = scores(m)["goal_miou"]
        total += m
    out = scores(total)
    out.update({"confusion": total.tolist(), "homes": by_home, "frames": str(frames_dir),
                "purpose": meta["config"]["purpose"], "threshold": segmenter.threshold})
    return out



def mesh_scores(segmenter, frames_dir, held_out, batch: int = 64) -> dict:
    """Per goal class with a held-out mesh: the IoU on the random views whose visible instances of the
    class are all that mesh, beside the IoU on those where none is (thresholded as the mapper does).

    Views from the robot's camera (explorer frames) carry no instance ids and are left out."""
    from mjmultion.assets import load_index
    from mjmultion.mapping import seg_data

    _, shards = seg_data.read_frames(frames_dir)
    held = {load_index()[m].cls: m for m in held_out}
    counts = {c: {"held_out": np.zeros(3, np.int64), "seen": np.zeros(3, np.int64), "frames_held_out": 0,
                  "frames_seen": 0} for c in held}
    for path in shards:
        with np.load(path) as d:
            keep = d["kind"] == 0
            rgb, labels, inst, names = d["rgb"][keep], d["labels"][keep], d["instances"][keep], d["instance_assets"]
        if not len(rgb):
            continue
        ids, conf = predict_batches(segmenter.net, rgb, batch)
        pred = thresholded(ids, conf, segmenter.threshold)
        for i in range(len(rgb)):
            for cls, mesh in held.items():
                cid = catalog.class_id(cls)
                truth = labels[i] == cid
                if not truth.any():
                    continue
                meshes = {str(names[j]) for j in np.unique(inst[i][truth]) if 0 <= j < len(names)}
                group = "held_out" if meshes == {mesh} else "seen" if mesh not in meshes else None
                if group is None:
                    continue
                guess = pred[i] == cid
                counts[cls][group] += [int((truth & guess).sum()), int((~truth & guess).sum()),
                                       int((truth & ~guess).sum())]
                counts[cls][f"frames_{group}"] += 1
    out = {}
    for cls, c in counts.items():
        row = {"mesh": held[cls], "frames_held_out": c["frames_held_out"], "frames_seen": c["frames_seen"]}
        for group in ("held_out", "seen"):
            tp, fp, fn = c[group]
            row[f"iou_{group}"] = _ratio(tp, tp + fp + fn)
            row[f"recall_{group}"] = _ratio(tp, tp + fn)
        out[cls] = row
    out["mean"] = {g: _mean([r[f"iou_{g}"] for r in out.values()]) for g in ("held_out", "seen")}
    return out
