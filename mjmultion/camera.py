"""The robot's RGB-D camera, defined once: the renderer, the robot, the task and the mapper read it here.

Pinhole from the horizontal FOV, ``f = (W / 2) / tan(hfov / 2)``, principal point at the image
centre, square pixels; depth is metric distance along the optical axis, valid within
``depth_range`` (0 = no reading). The defaults are SemExp's sensor settings, which the SAM paper
uses: 79 deg horizontal FOV, 0.88 m above the floor, depth 0.5-5.0 m, 160 x 120 frames.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


def intrinsics(width: int, height: int, hfov_deg: float) -> tuple[float, float, float, float]:
    """(fx, fy, cx, cy) of the pinhole camera: f = (W/2)/tan(hfov/2), centre of the image."""
    f = (width / 2.0) / math.tan(math.radians(hfov_deg) / 2.0)
    return f, f, width / 2.0, height / 2.0


def vertical_fov_deg(width: int, height: int, hfov_deg: float) -> float:
    """Vertical FOV that square pixels imply for a horizontal FOV and an image size."""
    return math.degrees(2.0 * math.atan(math.tan(math.radians(hfov_deg) / 2.0) * height / width))


@dataclass(frozen=True)
class CameraSpec:
    """What a consumer of the robot's frames must know about the camera that made them."""

    hfov_deg: float = 79.0  # SemExp / the SAM paper
    camera_height: float = 0.88  # metres above the floor, at the base centre, pitch 0
    depth_range: tuple[float, float] = (0.5, 5.0)  # metres along the optical axis (SemExp's min / max depth)
    width: int = 160  # pixels (SemExp maps at 160 x 120)
    height: int = 120

    def __post_init__(self) -> None:
        if not 0.0 < float(self.hfov_deg) < 180.0:
            raise ValueError(f"CameraSpec.hfov_deg must be in (0, 180), got {self.hfov_deg!r}")
        if not (math.isfinite(float(self.camera_height)) and self.camera_height > 0):
            raise ValueError(f"CameraSpec.camera_height must be positive metres, got {self.camera_height!r}")
        lo, hi = (float(v) for v in self.depth_range)
        if not 0.0 < lo < hi:
            raise ValueError(f"CameraSpec.depth_range must be (near, far), 0 < near < far: {self.depth_range!r}")
        for name in ("width", "height"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ValueError(f"CameraSpec.{name} must be a positive integer, got {value!r}")

    def intrinsics(self) -> tuple[float, float, float, float]:
        """(fx, fy, cx, cy) for this camera's frame size."""
        return intrinsics(self.width, self.height, self.hfov_deg)


DEFAULT_CAMERA = CameraSpec()
