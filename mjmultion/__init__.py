"""mjmultion: Sequence-Agnostic Multi-Object Navigation on MuJoCo.

The GL backend must be chosen before `mujoco` is first imported (its renderer
reads ``MUJOCO_GL`` at import time), so it is configured here, first of all.
"""

from mjmultion.sim import gl as _gl

_gl.configure()

__version__ = "0.1.0"
