"""mjmultion: Sequence-Agnostic Multi-Object Navigation on MuJoCo.

The GL backend must be chosen before `mujoco` is first imported (its renderer
reads ``MUJOCO_GL`` at import time), so it is configured here, first of all.
"""

from mjmultion.sim import gl as _gl

_gl.configure()

__version__ = "0.1.0"


def load(scene: str, k: int = 2, split: str = "test", episode=None, seed=None, **options):
    """A MultiON dm_env environment (see `mjmultion.task.multion.load`)."""
    from mjmultion.task.multion import load as _load

    return _load(scene, k=k, split=split, episode=episode, seed=seed, **options)


def iter_episodes(split: str, k: int, scenes=None):
    """The episodes of a split for k-ON, in file order (see `mjmultion.task.episodes`)."""
    from mjmultion.task.episodes import split_episodes

    yield from split_episodes(split, k, scenes)


try:  # gymnasium.make("MjMultiON-v0" / "MjMultiON-Decision-v0", ...) after `import mjmultion`
    import gymnasium as _gymnasium

    if "MjMultiON-v0" not in _gymnasium.registry:
        _gymnasium.register("MjMultiON-v0", entry_point="mjmultion.task.gym:MultiONGymEnv")
    if "MjMultiON-Decision-v0" not in _gymnasium.registry:  # one step = one long-term goal (agents.decision)
        _gymnasium.register("MjMultiON-Decision-v0", entry_point="mjmultion.agents.decision:DecisionEnv",
                            disable_env_checker=True)
except ImportError:  # gymnasium is a dependency; tolerate its absence for the non-gym parts
    pass
