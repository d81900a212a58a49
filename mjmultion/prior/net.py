"""The map prior: a compact U-Net from the pooled map (`features.INPUTS`) to PONI's potentials
(`features.OUTPUTS`), and prior files.

`PriorNet` is PONI's U-Net (Ramakrishnan et al. 2022: 32 base filters, 4 down / 4 up stages) made
cheap enough for the 15 ms budget of one forward pass on the 170 x 170 input with two threads
(docs/prior.md). Departures, each for speed: a stride-2 stem (the U-Net runs at 0.4 m cells; a 1x1
head over the upsampled features and the input itself gives the 0.2 m output), skips added through a
1x1 projection (FPN style) instead of concatenated, and ``convs`` (default 1) 3x3 conv + batch norm +
ReLU per stage. Widths double from ``base`` at each of ``levels`` max-pool stages. The input is
padded inside the net to a multiple of its stride (2 ** (levels + 1)) and the output cropped back,
so any map size works. The outputs are logits; `Prior` applies the sigmoid.

A prior file (`save_prior`, `load_prior`) is a torch archive holding the format name and version,
the inputs, outputs and catalogue classes it was trained for, the map size M and the factor, the
architecture and the weights, and the training's record (``meta``). `load_prior` refuses, naming
the file and what is wrong, one that is missing, not a prior file, damaged, of another version,
another class set or another map size.
"""

from __future__ import annotations

import json
import os
import zipfile
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from mjmultion import paths
from mjmultion.mapping.semantic_map import NUM_CHANNELS, MapConfig
from mjmultion.prior.features import CLASS_NAMES, FACTOR, INPUTS, OUTPUTS, coarse_size, prior_input

PRIOR_FORMAT = "mjmultion-prior"
PRIOR_VERSION = 1
SHIPPED_PRIOR = paths.POLICIES_DIR / "prior.pt"
DEFAULT_MAP_SIZE = MapConfig().size  # M = 680
HOW_TO_GET = ("the shipped one is assets/policies/prior.pt, or train one as docs/prior.md says "
              "(mjmultion prior-data, then mjmultion train-prior)")


class PriorError(ValueError):
    """A prior file that cannot be used (missing, foreign, damaged, or made for other maps or classes)."""


@dataclass(frozen=True)
class PriorNetConfig:
    base: int = 16  # filters of the first stage (PONI: 32)
    levels: int = 4  # down stages (PONI: 4)
    convs: int = 1  # 3x3 conv + BN + ReLU per stage (PONI: 2)

    def __post_init__(self) -> None:
        for name in ("base", "levels", "convs"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"PriorNetConfig.{name} must be a positive integer, got {v!r}")

    def to_dict(self) -> dict:
        return asdict(self)


def _torch_net():
    import torch
    from torch import nn
    from torch.nn import functional as F

    def stage(cin: int, cout: int, n: int, stride: int = 1) -> nn.Sequential:
        layers = []
        for i in range(n):
            layers += [nn.Conv2d(cin if i == 0 else cout, cout, 3, stride=stride if i == 0 else 1, padding=1,
                                 bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True)]
        return nn.Sequential(*layers)

    class PriorNet(nn.Module):
        """(B, len(INPUTS), H, W) float in {0, 1} -> (B, len(OUTPUTS), H, W) logits (see the module docstring)."""

        def __init__(self, config: PriorNetConfig = PriorNetConfig()):
            super().__init__()
            self.config = config
            widths = [config.base * 2 ** i for i in range(config.levels + 1)]
            self.stride = 2 ** (config.levels + 1)
            self.stem = stage(len(INPUTS), widths[0], config.convs, stride=2)
            self.down = nn.ModuleList([stage(widths[i], widths[i + 1], config.convs) for i in range(config.levels)])
            self.lateral = nn.ModuleList([nn.Conv2d(widths[i + 1], widths[i], 1) for i in range(config.levels)])
            self.up = nn.ModuleList([stage(widths[i], widths[i], config.convs) for i in range(config.levels)])
            self.head = nn.Conv2d(widths[0] + len(INPUTS), len(OUTPUTS), 1)

        def forward(self, x: torch.Tensor) -> torch.Tensor:
            h, w = x.shape[-2:]
            s = self.stride
            x = F.pad(x, (0, -w % s, 0, -h % s))
            skips = [self.stem(x)]
            for block in self.down:
                skips.append(block(F.max_pool2d(skips[-1], 2)))
            y = skips.pop()
            for i in reversed(range(len(self.up))):
                skip = skips.pop()
                y = self.up[i](skip + self.lateral[i](F.interpolate(y, size=skip.shape[-2:], mode="bilinear",
                                                                    align_corners=False)))
            y = F.interpolate(y, size=x.shape[-2:], mode="bilinear", align_corners=False)
            return self.head(torch.cat([y, x], dim=1))[..., :h, :w]

    return PriorNet


_NET_CLASS = None


def PriorNet(config: PriorNetConfig = PriorNetConfig()):  # noqa: N802 - a class, built once torch is imported
    """A new `PriorNet` (torch is imported only when one is made)."""
    global _NET_CLASS
    if _NET_CLASS is None:
        _NET_CLASS = _torch_net()
    return _NET_CLASS(config)


class Prior:
    """A trained prior on the CPU with one torch thread (it runs beside the evaluation's other workers,
    as `agents.learned.Policy` does). Called on the navigator's map (NUM_CHANNELS, M, M), uint8 or
    float, it returns the potentials (len(OUTPUTS), M / factor, M / factor) float32 in [0, 1]."""

    def __init__(self, payload: dict, path: Path | None):
        import torch

        torch.set_num_threads(1)
        self.path = path
        self.sha = paths.file_sha(path) if path is not None else None
        self.factor = int(payload["factor"])
        self.map_size = int(payload["map_size"])
        self.inputs, self.outputs = tuple(payload["inputs"]), tuple(payload["outputs"])
        self.meta = dict(payload.get("meta", {}))
        net = PriorNet(PriorNetConfig(**dict(payload["arch"])))
        net.load_state_dict(payload["state_dict"])
        self.net = net.eval()

    def __call__(self, channels: np.ndarray) -> np.ndarray:
        import torch

        m = self.map_size
        if not isinstance(channels, np.ndarray) or channels.shape != (NUM_CHANNELS, m, m):
            got = f"shape {channels.shape}" if isinstance(channels, np.ndarray) else type(channels).__name__
            raise PriorError(f"the prior {self.path} takes a navigator's map ({NUM_CHANNELS}, {m}, {m}), got {got}")
        x = torch.from_numpy(prior_input(channels))[None]
        with torch.inference_mode():
            return torch.sigmoid(self.net(x))[0].numpy()


def read_prior_file(path: Path, map_size: int | None = None) -> dict:
    """The checked payload of a prior file (PriorError naming the file and what is wrong)."""
    import torch

    if not path.is_file():
        what = "is a directory" if path.is_dir() else "does not exist"
        raise PriorError(f"prior file {path} {what}; {HOW_TO_GET}")
    if not zipfile.is_zipfile(path):
        raise PriorError(f"{path} is not a prior file (not a torch archive: cut short, or another kind of file)")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # noqa: BLE001 - torch raises many kinds for a damaged file
        first = (str(err).strip().splitlines() or [""])[0]
        raise PriorError(f"prior file {path} cannot be read (damaged, or not a prior file): "
                         f"{type(err).__name__}: {first}") from None
    if not isinstance(payload, dict) or payload.get("format") != PRIOR_FORMAT:
        kind = payload.get("format") if isinstance(payload, dict) else type(payload).__name__
        raise PriorError(f"{path} is not a {PRIOR_FORMAT} file (it holds {kind!r}; a training checkpoint? "
                         "use the run's prior.pt)")
    if payload.get("version") != PRIOR_VERSION:
        raise PriorError(f"{path} is a version {payload.get('version')} prior file; this code reads version "
                         f"{PRIOR_VERSION} (train a new one: docs/prior.md)")
    for key, want in (("inputs", INPUTS), ("outputs", OUTPUTS), ("classes", CLASS_NAMES)):
        if tuple(payload.get(key) or ()) != want:
            raise PriorError(f"{path} was made for the {key} {payload.get(key)}, not this code's {list(want)} "
                             "(another class set: train a new prior)")
    if payload.get("factor") != FACTOR:
        raise PriorError(f"{path} pools {payload.get('factor')} x {payload.get('factor')} map cells; this code "
                         f"pools {FACTOR} x {FACTOR}")
    size = payload.get("map_size")
    want_size = DEFAULT_MAP_SIZE if map_size is None else map_size
    if size != want_size:
        raise PriorError(f"{path} was trained on {size} x {size} maps; the navigator's map is "
                         f"{want_size} x {want_size} (MapConfig.size): train a prior for that size")
    return payload


def load_prior(path=None, map_size: int | None = None) -> Prior:
    """The prior of a file (None: the shipped ``assets/policies/prior.pt``), checked against the
    navigator's map size (``map_size``, default `MapConfig`'s 680)."""
    path = SHIPPED_PRIOR if path is None else Path(path).expanduser()
    payload = read_prior_file(path, map_size)
    try:
        return Prior(payload, path)
    except PriorError:
        raise
    except (KeyError, TypeError, RuntimeError, ValueError, AttributeError) as err:
        raise PriorError(f"prior file {path} is damaged: {type(err).__name__}: {err}") from None


def save_prior(path, net, map_size: int = DEFAULT_MAP_SIZE, meta: dict | None = None) -> Path:
    """Write a trained `PriorNet` as a prior file, atomically."""
    import torch

    coarse_size(map_size)
    meta = json.loads(json.dumps(meta or {}, default=lambda v: v.item()))  # numpy scalars -> plain numbers
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    payload = {"format": PRIOR_FORMAT, "version": PRIOR_VERSION, "inputs": list(INPUTS), "outputs": list(OUTPUTS),
               "classes": list(CLASS_NAMES), "factor": FACTOR, "map_size": int(map_size),
               "arch": net.config.to_dict(),
               "state_dict": {k: v.detach().cpu() for k, v in net.state_dict().items()}, "meta": meta}
    tmp = path.with_name(path.name + ".tmp")
    torch.save(payload, tmp)
    os.replace(tmp, path)
    return path
