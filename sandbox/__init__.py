"""SUR Sandbox: spherical underwater robots in a pymunk tank, as a PettingZoo environment.

The package's top holds the env API: the PettingZoo env (``env``), its wrappers and views
(``wrappers``, ``scene``), the observation contract (``contract``), the SB3 adapter (``sb3``)
and the parameters (``params``). Below it, one room per kind: ``physics`` (the world steps the
bodies), ``sensing`` (the sensors read it), ``scenarios`` (layouts), ``drawing`` (frames and
animations) and ``config`` (the rules and the YAML loader).
"""

from __future__ import annotations

from typing import Any

from pettingzoo.utils import conversions

from sandbox import moved
from sandbox.config.rules import ConfigError
from sandbox.env import SURParallelEnv

moved.install()


def parallel_env(**config: Any) -> SURParallelEnv:
    """The environment in PettingZoo's parallel form: every robot acts at once.

    Args:
        **config: the scenario, its overrides, the robot, the sonar, the sensors and the
            episode keys; ``SURParallelEnv`` lists them.

    Returns:
        A new ``SURParallelEnv``.

    Raises:
        ConfigError: for a bad value, in one line naming the key, the value and what is
            allowed.
    """
    return SURParallelEnv(**config)


def env(**config: Any):
    """The same environment in PettingZoo's AEC (turn-by-turn) form.

    Args:
        **config: as for ``parallel_env``.

    Returns:
        pettingzoo.AECEnv: ``parallel_env(**config)`` converted by PettingZoo's
            ``parallel_to_aec``.
    """
    return conversions.parallel_to_aec(parallel_env(**config))


def vec_env(n_envs: int, n_procs: int = 1, **config: Any):
    """``n_envs`` copies of ``parallel_env(**config)`` as one Stable-Baselines3 ``VecEnv``.

    Slot ``k * robots + i`` is robot i of copy k, so a parameter-shared policy sees every robot
    as an agent of its own (``sandbox.sb3``). Needs the ``rl`` extra.

    Args:
        n_envs: the number of copies (worlds).
        n_procs: worker processes that step the copies; 1 steps them in this process.
        **config: as for ``parallel_env``.

    Returns:
        sandbox.sb3.SURVecEnv: ``n_envs * robots`` slots.

    Raises:
        ConfigError: for a count that is not a whole number >= 1, ``n_procs > n_envs``, or a
            bad value of ``config``.
    """
    from sandbox.sb3 import SURVecEnv

    return SURVecEnv(n_envs, n_procs, **config)


def record(env, policy, path, **kwargs):
    """Run one episode of ``env`` and save it as an animation (``sandbox.drawing.record``).

    Args:
        env: an env made with ``render_mode="rgb_array"``.
        policy: ``policy(agent, obs)`` returns the action of ``agent`` (e.g. ``"sur_0"``) for
            its observation ``obs``.
        path: the file to write: ``.gif``, or ``.mp4`` with the ``video`` extra.
        **kwargs: ``seed`` (of the reset), ``max_steps`` (steps at most) and ``fps``.

    Returns:
        pathlib.Path: the path written.
    """
    from sandbox.drawing.record import record as _record

    return _record(env, policy, path, **kwargs)


__all__ = ["ConfigError", "SURParallelEnv", "env", "parallel_env", "record", "vec_env"]
