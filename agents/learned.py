"""A policy trained by ``python -m experiments.train``, driving one robot through the protocol.

The checkpoint is a folder in the data-only format of ``agents.checkpoint``: the actor's
weights (``policy.pt``, loaded with ``torch.load(weights_only=True)``), the running observation
statistics (``normalization.npz``) and ``checkpoint.json`` (the network, the observation size
and the physical scales the env divided by, with ``normalize_obs``). Loading one never runs
code from it. The controller sees the env's plain observation, as every controller does, and
repeats the training pipeline on it: divide by the scales and clip to [-1, 1], standardise with
the statistics and clip, then take the actor's mean action (deterministic). A checkpoint is
refused, with a one-line error, when it is missing, carries anything but data, or when its
observation size or scales do not fit the condition's robot and sonar (a policy trained on a
0.8 m sonar has never seen a 1.2 m reading). The tank diagonal that scaled the target distance
is the training arena's, kept as trained. A policy trained with extra sensors (``conf/sensor``)
reads their fields after index 8: the env must carry them in the same order; fields beyond the
policy's are left out.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from agents import checkpoint as checkpoint_format
from agents.base import Controller, valid_observation
from agents.torch_threads import set_torch_threads
from sandbox import contract
from sandbox.config.rules import ConfigError
from sandbox.params import robot_from, sonar_from
from sandbox.sensing.sonar import require_four_beams


@functools.lru_cache(maxsize=8)
def load(folder: str) -> tuple[Any, dict[str, np.ndarray], dict[str, Any]]:
    """The actor, the observation statistics and the metadata of a checkpoint folder (cached:
    every robot's controller shares one); see ``agents.checkpoint.load``."""
    try:
        import torch  # noqa: F401
    except ImportError as error:
        raise ConfigError(
            f"agent=learned needs the rl extra ({error.name} is missing): pip install -e '.[rl]'"
        ) from None
    return checkpoint_format.load(folder)


class LearnedController(Controller):
    """Acts with a trained policy (see the module docstring).

    Args:
        checkpoint: the checkpoint folder (``agents.checkpoint``), e.g. ``checkpoints/ppo_solo``.
        robot: the condition's robot (a ``conf/robot`` name or dict), checked against the
            checkpoint's speed scales.
        sonar: the condition's sonar, checked against the checkpoint's range scale.
        torch_threads: torch's threads; None: one, or torch's own when ``OMP_NUM_THREADS``
            is set (``agents.torch_threads``).

    Raises:
        ConfigError: no checkpoint, one that is not data or does not fit this observation.
    """

    def __init__(
        self,
        checkpoint: str | None,
        robot: str | dict = "sur",
        sonar: str | dict = "us1000",
        torch_threads: int | None = None,
    ):
        if not checkpoint:
            raise ConfigError(
                "agent=learned needs checkpoint=<folder of python -m experiments.train>, "
                "e.g. checkpoint=checkpoints/ppo_solo"
            )
        self.checkpoint = str(checkpoint)
        self.actor, self.stats, meta = load(self.checkpoint)
        set_torch_threads(torch_threads, "agent.torch_threads")
        sonar_params = sonar_from(sonar)
        require_four_beams(sonar_params, type(self).__name__)
        self._check(meta, robot_from(robot), sonar_params)
        self.obs_size = int(meta["obs_size"])
        scale = np.asarray(meta["obs_scale"], dtype=np.float32)
        self.scale = scale if meta["normalize_obs"] else None
        norm = meta["normalization"]
        self.clip_obs, epsilon = float(norm["clip_obs"]), float(norm["epsilon"])
        self.mean, self.std = self.stats["mean"], np.sqrt(self.stats["var"] + epsilon)

    def _check(self, meta: dict[str, Any], robot, sonar) -> None:
        """One-line errors for a checkpoint that does not fit this observation."""
        where = f"checkpoint={self.checkpoint!r}"
        size, policy = int(meta["obs_size"]), meta["policy"]
        if int(policy["obs_size"]) != size or size < contract.OBS_SIZE:
            raise ConfigError(
                f"{where}: its policy takes observations of size {policy['obs_size']} and its "
                f"checkpoint.json says {size}: they must agree, and be at least "
                f"{contract.OBS_SIZE}"
            )
        if int(policy["action_size"]) != contract.ACT_SIZE:
            raise ConfigError(
                f"{where}: its policy gives {policy['action_size']} actions; the env takes "
                f"{contract.ACT_SIZE} (surge, yaw)"
            )
        if not meta["normalize_obs"]:
            return
        scale = meta["obs_scale"]
        expected = {
            "sonar range (m)": (contract.L1, sonar.max_range_m),
            "top speed (m/s)": (contract.U, robot.top_speed_m_s),
            "top yaw rate (rad/s)": (contract.R, robot.top_yaw_rate_rad_s),
        }
        for name, (index, value) in expected.items():
            if not math.isclose(scale[index], value, rel_tol=1e-5):
                raise ConfigError(
                    f"{where}: trained with a {name} of {scale[index]:.6g}, this condition has "
                    f"{value:.6g}: its normalisation does not fit"
                )

    def act(self, observation: np.ndarray) -> np.ndarray:
        """The policy's action for one robot's observation."""
        return self.act_many([self], valid_observation(observation)[None, :])[0]

    @classmethod
    def act_many(
        cls, controllers: Sequence[LearnedController], observations: np.ndarray
    ) -> np.ndarray:
        """Actions (n, 2): one policy call per checkpoint among ``controllers``."""
        actions = np.zeros((len(controllers), contract.ACT_SIZE), dtype=np.float32)
        groups: dict[str, list[int]] = {}
        for i, c in enumerate(controllers):
            groups.setdefault(c.checkpoint, []).append(i)
        for idx in groups.values():
            actions[idx] = controllers[idx[0]].decide(observations[idx])
        return actions

    def decide(self, observations: np.ndarray) -> np.ndarray:
        """Actions (n, 2) of this controller's policy for observations (n, its size or more)."""
        obs = np.asarray(observations, dtype=np.float32)
        if obs.shape[1] < self.obs_size:
            raise ConfigError(
                f"checkpoint={self.checkpoint!r} takes observations of size {self.obs_size}, "
                f"the env gives {obs.shape[1]}: carry the sensors it was trained with (sensor=)"
            )
        obs = obs[:, : self.obs_size]
        if self.scale is not None:
            obs = np.clip(obs / self.scale, -1.0, 1.0)
        obs = np.clip((obs - self.mean) / self.std, -self.clip_obs, self.clip_obs)
        import torch

        with torch.no_grad():
            actions = self.actor(torch.as_tensor(obs.astype(np.float32))).numpy()
        return np.clip(actions, -1.0, 1.0).astype(np.float32)
