"""Where the semantic map's class labels come from: a `Segmenter` turns a frame into class ids.

The SAM paper (section III-B) labels pixels with a pretrained Mask R-CNN, as SemExp does; this
reimplementation defaults to the renderer's ground-truth labels (`GroundTruthSegmenter`), and a
learned segmenter can replace it by implementing the same call.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class Segmenter(Protocol):
    """rgb (H, W, 3) uint8 and the renderer's labels (or None) -> (H, W) uint8 catalogue class ids, 0 = nothing."""

    def __call__(self, rgb: np.ndarray, labels: np.ndarray | None) -> np.ndarray: ...


class GroundTruthSegmenter:
    """The renderer's labels, unchanged: perfect segmentation.

    The paper used a pretrained Mask R-CNN (He et al. 2017) on the RGB image, as SemExp does; this
    default replaces it by ground truth so that mapping errors come from geometry only.
    """

    def __call__(self, rgb: np.ndarray, labels: np.ndarray | None) -> np.ndarray:
        if labels is None:
            raise ValueError("GroundTruthSegmenter needs the renderer's labels, got None; "
                             "render the 'labels' pass or give SemanticMap a learned segmenter")
        return labels
