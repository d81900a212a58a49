"""The segmentation network: a compact encoder-decoder from an RGB frame to per-pixel class scores.

Three stride-2 stages (1/2, 1/4, 1/8 of the frame) of 3x3 convolutions with batch norm and ReLU,
a decoder that upsamples (nearest) and fuses the 1/4 and 1/2 skips, and a 1x1 head giving
``NUM_OUTPUTS`` scores (0 = nothing, then the catalogue's classes) at half the frame's resolution;
`SegNet.predict` doubles them back to the frame's size. Built from scratch, no pretrained weights.

Why this and not torchvision's LRASPP-MobileNetV3: torchvision's builds that match this project's
torch here are CUDA wheels of several GB (and PyPI's fails to import beside the CPU torch); on a
laptop-class CPU this net's 160 x 120 forward pass takes a few milliseconds (`mjmultion bench`'s
``segmenter_ms``; docs/segmenter.md).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
import torch.nn as nn
import torch.nn.functional as F

from mjmultion import catalog

NUM_OUTPUTS = catalog.NUM_CLASSES + 1  # "nothing" and the catalogue's classes


@dataclass(frozen=True)
class SegNetConfig:
    """The network's widths (channels of the 1/2, 1/4 and 1/8 stages), the decoder's width and the
    number of extra 3x3 blocks at 1/8."""

    widths: tuple[int, int, int] = (16, 32, 64)
    decoder: int = 16
    blocks: int = 2

    def __post_init__(self) -> None:
        object.__setattr__(self, "widths", tuple(int(w) for w in self.widths))
        if len(self.widths) != 3 or min(self.widths) < 1 or self.decoder < 1 or self.blocks < 0:
            raise ValueError(f"SegNetConfig needs three positive widths, a positive decoder width and "
                             f"blocks >= 0, got {self}")

    def to_dict(self) -> dict:
        d = asdict(self)
        d["widths"] = list(self.widths)
        return d


def _cbr(cin: int, cout: int, stride: int = 1) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, 3, stride=stride, padding=1, bias=False), nn.BatchNorm2d(cout),
                         nn.ReLU(inplace=True))


class SegNet(nn.Module):
    """(B, 3, H, W) float in [0, 1] -> (B, NUM_OUTPUTS, H/2, W/2) scores (H, W multiples of 8)."""

    def __init__(self, config: SegNetConfig = SegNetConfig()):
        super().__init__()
        self.config = config
        a, b, c = config.widths
        self.e1 = _cbr(3, a, 2)
        self.e2 = nn.Sequential(_cbr(a, b, 2), _cbr(b, b))
        self.e3 = nn.Sequential(_cbr(b, c, 2), *[_cbr(c, c) for _ in range(config.blocks)])
        self.d2 = _cbr(c + b, b)
        self.d1 = _cbr(b + a, config.decoder)
        self.head = nn.Conv2d(config.decoder, NUM_OUTPUTS, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x1 = self.e1(x - 0.5)
        x2 = self.e2(x1)
        x3 = self.e3(x2)
        y = self.d2(torch.cat([F.interpolate(x3, size=x2.shape[-2:], mode="nearest"), x2], 1))
        y = self.d1(torch.cat([F.interpolate(y, size=x1.shape[-2:], mode="nearest"), x1], 1))
        return self.head(y)

    def fuse(self) -> SegNet:
        """Fold each batch norm into its convolution (for inference: the same outputs, fewer ops)."""
        for m in self.modules():
            if isinstance(m, nn.Sequential) and len(m) == 3 and isinstance(m[1], nn.BatchNorm2d):
                conv, bn = m[0], m[1]
                scale = bn.weight / torch.sqrt(bn.running_var + bn.eps)
                fused = nn.Conv2d(conv.in_channels, conv.out_channels, conv.kernel_size, conv.stride, conv.padding,
                                  bias=True)
                fused.weight.data = conv.weight.data * scale[:, None, None, None]
                fused.bias.data = (bn.bias - bn.running_mean * scale).detach()
                m[0], m[1] = fused, nn.Identity()
        return self


def frames_to_tensor(rgb) -> torch.Tensor:
    """(B, H, W, 3) or (H, W, 3) uint8 -> (B, 3, H, W) float32 in [0, 1]."""
    t = torch.as_tensor(rgb)
    if t.ndim == 3:
        t = t[None]
    return t.permute(0, 3, 1, 2).float().div_(255.0)


def upsample_labels(t: torch.Tensor, size: tuple[int, int]) -> torch.Tensor:
    """Scores or labels at half resolution -> the frame's size (nearest)."""
    return F.interpolate(t, size=size, mode="nearest")
