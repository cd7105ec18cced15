"""SUR Sandbox: spherical underwater robots in a pymunk tank, as a PettingZoo environment."""

from __future__ import annotations

from typing import Any

from pettingzoo.utils import conversions

from sandbox.env import SURParallelEnv


def parallel_env(**config: Any) -> SURParallelEnv:
    """The parallel (all robots act at once) environment; see ``SURParallelEnv`` for the keys."""
    return SURParallelEnv(**config)


def env(**config: Any):
    """The same environment in PettingZoo's AEC (turn-by-turn) form."""
    return conversions.parallel_to_aec(parallel_env(**config))


def vec_env(n_envs: int, n_procs: int = 1, **config: Any):
    """``n_envs`` copies of ``parallel_env(**config)`` as one Stable-Baselines3 ``VecEnv`` with
    one slot per robot (``sandbox.vector``; needs the ``rl`` extra)."""
    from sandbox.vector import SURVecEnv

    return SURVecEnv(n_envs, n_procs, **config)


def record(env, policy, path, **kwargs):
    """Run one episode of ``env`` (made with ``render_mode="rgb_array"``) and save it as GIF/MP4;
    ``policy(agent, obs)`` returns the action of ``agent`` (e.g. ``"sur_0"``) for its
    observation ``obs``. See ``sandbox.record``."""
    from sandbox.record import record as _record

    return _record(env, policy, path, **kwargs)


__all__ = ["SURParallelEnv", "env", "parallel_env", "record", "vec_env"]
