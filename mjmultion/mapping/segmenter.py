"""Where the semantic map's class labels come from: ground truth, or a segmenter learned from pixels.

The SAM paper (section III-B) labels pixels with a pretrained Mask R-CNN, as SemExp does. Here an
agent maps either with the renderer's ground-truth labels (``semantics="gt"``, the default: mapping
errors then come from geometry only) or with a `Segmenter` (``semantics="predicted"``): a network
trained from scratch on rendered frames of the training apartments (`mapping.segnet`,
``mjmultion train-segmenter``), shipped as ``assets/policies/segmenter.pt``.

A `Segmenter` is called on an RGB frame (H, W, 3) uint8 and returns ``(ids, confidence)``, each
(H, W): the most likely catalogue class id per pixel (0 = nothing) and its probability. The mapper
keeps a pixel's class only where the confidence reaches the segmenter's ``threshold`` (SemExp keeps
Mask R-CNN detections of score 0.9 and above; ours is chosen on validation frames and stored in the
file) and still needs ``category_threshold`` points per cell.

`load_segmenter(path=None)` reads a segmenter file (None: the shipped one) and refuses, naming the
file and what is wrong, one that is missing, not a segmenter, damaged, or made for other classes
or another frame size.
"""

from __future__ import annotations

from pathlib import Path
from typing import Protocol, runtime_checkable

import numpy as np

from mjmultion import catalog, paths
from mjmultion.camera import DEFAULT_CAMERA

SEGMENTER_FORMAT = "mjmultion-segmenter"
SEGMENTER_VERSION = 1
SHIPPED_SEGMENTER = paths.POLICIES_DIR / "segmenter.pt"
SEMANTICS = ("gt", "predicted")
HOW_TO_GET = ("the shipped one is assets/policies/segmenter.pt (reinstall the package if it is missing), or train "
              "one as docs/segmenter.md says (mjmultion segmenter-frames, then mjmultion train-segmenter)")


class SegmenterError(ValueError):
    """A segmenter file that cannot be used, or a semantics option that does not exist."""


@runtime_checkable
class Segmenter(Protocol):
    """rgb (H, W, 3) uint8 -> (ids (H, W) uint8 catalogue class ids, 0 = nothing; confidence (H, W) float32).

    ``threshold``: the confidence from which the mapper keeps a pixel's class."""

    threshold: float

    def __call__(self, rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray]: ...


def check_semantics(semantics: str) -> str:
    if semantics not in SEMANTICS:
        raise SegmenterError(f"unknown semantics {semantics!r}; semantics are {', '.join(SEMANTICS)} "
                             "(gt: the renderer's labels, predicted: the learned segmenter's)")
    return semantics


class LearnedSegmenter:
    """A trained `segnet.SegNet` (batch norms folded) on the CPU, one torch thread (it runs beside
    the evaluation's other workers, as the learned policies do)."""

    def __init__(self, payload: dict, path: Path | None, threshold: float | None = None):
        import torch

        from mjmultion.mapping.segnet import SegNet, SegNetConfig

        torch.set_num_threads(1)
        self.path = path
        self.sha = paths.file_sha(path) if path is not None else None
        self.frame = tuple(int(v) for v in payload["frame"])  # (H, W)
        self.meta = dict(payload.get("meta", {}))
        self.threshold = float(payload["threshold"] if threshold is None else threshold)
        if not 0.0 <= self.threshold <= 1.0:
            raise SegmenterError(f"a confidence threshold lies in [0, 1], got {self.threshold!r}")
        arch = dict(payload["arch"])
        net = SegNet(SegNetConfig(**arch))
        net.load_state_dict(payload["state_dict"])
        self.net = net.eval().fuse()

    def __call__(self, rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        import torch

        from mjmultion.mapping.segnet import frames_to_tensor

        h, w = self.frame
        if not isinstance(rgb, np.ndarray) or rgb.shape != (h, w, 3) or rgb.dtype != np.uint8:
            got = f"shape {rgb.shape} dtype {rgb.dtype}" if isinstance(rgb, np.ndarray) else type(rgb).__name__
            raise ValueError(f"the segmenter {self.path} takes ({h}, {w}, 3) uint8 RGB frames, got {got}")
        with torch.inference_mode():
            prob = self.net(frames_to_tensor(rgb)).softmax(1)[0]
            conf, ids = prob.max(0)
        ids = ids.numpy().astype(np.uint8).repeat(2, 0).repeat(2, 1)
        conf = conf.numpy().astype(np.float32).repeat(2, 0).repeat(2, 1)
        return ids, conf


def read_segmenter_file(path: Path) -> dict:
    """The checked payload of a segmenter file (SegmenterError naming the file and what is wrong)."""
    import torch

    if not path.is_file():
        what = "is a directory" if path.is_dir() else "does not exist"
        raise SegmenterError(f"segmenter file {path} {what}; {HOW_TO_GET}")
    import zipfile

    if not zipfile.is_zipfile(path):
        raise SegmenterError(f"{path} is not a segmenter file (not a torch archive: cut short, or another kind "
                             "of file)")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # noqa: BLE001 - torch raises many kinds for a damaged file
        first = (str(err).strip().splitlines() or [""])[0]
        raise SegmenterError(f"segmenter file {path} cannot be read (damaged, or not a segmenter file): "
                             f"{type(err).__name__}: {first}") from None
    if not isinstance(payload, dict) or payload.get("format") != SEGMENTER_FORMAT:
        kind = payload.get("format") if isinstance(payload, dict) else type(payload).__name__
        raise SegmenterError(f"{path} is not a {SEGMENTER_FORMAT} file (it holds {kind!r}; a training "
                             "checkpoint? use the run's segmenter.pt)")
    if payload.get("version") != SEGMENTER_VERSION:
        raise SegmenterError(f"{path} is a version {payload.get('version')} segmenter file; "
                             f"this code reads version {SEGMENTER_VERSION}")
    classes = [c.name for c in catalog.CLASSES]
    if payload.get("classes") != classes:
        raise SegmenterError(f"{path} was trained for the classes {payload.get('classes')}, not this "
                             f"catalogue's {classes}")
    frame = [DEFAULT_CAMERA.height, DEFAULT_CAMERA.width]
    if list(payload.get("frame", ())) != frame:
        raise SegmenterError(f"{path} was trained on {payload.get('frame')} (height, width) frames; the robot's "
                             f"camera makes {frame}")
    return payload


def load_segmenter(path=None, threshold: float | None = None) -> LearnedSegmenter:
    """The segmenter of a file (None: the shipped ``assets/policies/segmenter.pt``), checked.

    threshold: the mapper's confidence threshold (None: the one stored in the file)."""
    path = SHIPPED_SEGMENTER if path is None else Path(path).expanduser()
    payload = read_segmenter_file(path)
    try:
        return LearnedSegmenter(payload, path, threshold)
    except SegmenterError:
        raise
    except (KeyError, TypeError, RuntimeError, ValueError, AttributeError) as err:
        raise SegmenterError(f"segmenter file {path} is damaged: {type(err).__name__}: {err}") from None


def save_segmenter(path, net, threshold: float, meta: dict | None = None) -> Path:
    """Write a trained `segnet.SegNet` (unfused) as a segmenter file, atomically."""
    import json
    import os

    import torch

    meta = json.loads(json.dumps(meta or {}, default=lambda v: v.item()))  # numpy scalars -> plain numbers
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    payload = {"format": SEGMENTER_FORMAT, "version": SEGMENTER_VERSION,
               "classes": [c.name for c in catalog.CLASSES],
               "frame": [DEFAULT_CAMERA.height, DEFAULT_CAMERA.width], "input": "rgb",
               "arch": net.config.to_dict(), "threshold": float(threshold),
               "state_dict": {k: v.detach().cpu() for k, v in net.state_dict().items()}, "meta": meta}
    tmp = path.with_name(path.name + ".tmp")
    torch.save(payload, tmp)
    os.replace(tmp, path)
    return path


_CACHE: dict = {}  # (path, mtime, threshold) -> LearnedSegmenter: evaluation builds an agent per episode


def segmenter_for(semantics: str, path=None, threshold: float | None = None) -> LearnedSegmenter | None:
    """The segmenter a ``semantics`` option asks for: None for "gt", the (cached) file's for "predicted".

    A path given with "gt" is refused: it would be silently unused."""
    check_semantics(semantics)
    if semantics == "gt":
        if path is not None:
            raise SegmenterError(f"a segmenter file ({path}) was given with semantics 'gt', which maps the "
                                 "renderer's labels: ask for semantics 'predicted' to use it")
        return None
    p = SHIPPED_SEGMENTER if path is None else Path(path).expanduser()
    if not p.is_file():
        where = "the shipped segmenter" if path is None else "segmenter file"
        raise SegmenterError(f"semantics 'predicted' needs a segmenter, but {where} {p} does not exist; "
                             f"{HOW_TO_GET}, or give one with --segmenter PATH")
    key = (str(p.resolve()), p.stat().st_mtime_ns, threshold)
    if key not in _CACHE:
        _CACHE[key] = load_segmenter(p, threshold)
    return _CACHE[key]
