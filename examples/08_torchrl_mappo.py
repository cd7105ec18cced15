"""MAPPO in TorchRL, after TorchRL's multi-agent PPO tutorial, with the global state as critic.

``PettingZooWrapper(..., use_mask=True, done_on_any=False, return_state=True)`` gives one group
``sur`` of every robot, a ``("sur", "mask")`` of the robots still running (the episode runs to
the last arrival), and ``"state"`` (``SURParallelEnv.state()``: every robot's pose, velocity
and target, every mover's position and velocity). The actor is one shared network over each
robot's own observation; the critic reads ``"state"`` and gives a value per robot. A finished
robot's rows (zero reward, done) stay in the batch: ``ClipPPOLoss`` has no mask. Needs the rl
extra. Run: ``python examples/08_torchrl_mappo.py [frames]``.
"""

from __future__ import annotations

import sys
import warnings

import torch
from tensordict.nn import NormalParamExtractor, TensorDictModule
from torch import nn
from torchrl.collectors import SyncDataCollector
from torchrl.data import LazyTensorStorage, ReplayBuffer, SamplerWithoutReplacement
from torchrl.envs import PettingZooWrapper, RewardSum, TransformedEnv
from torchrl.modules import MLP, MultiAgentMLP, ProbabilisticActor, TanhNormal
from torchrl.objectives import ClipPPOLoss, ValueEstimators

import sandbox

warnings.filterwarnings("ignore", message="PettingZoo in TorchRL is tested")
MULTI = {"scenario": "multi", "robots": 4, "normalize_obs": True}
GROUP = "sur"


def make_env(**config) -> TransformedEnv:
    """The env in TorchRL, with each robot's episode return summed under ``episode_reward``."""
    env = PettingZooWrapper(
        sandbox.parallel_env(**config),
        use_mask=True,
        done_on_any=False,
        return_state=True,
        seed=0,
    )
    summed = RewardSum(in_keys=[env.reward_key], out_keys=[(GROUP, "episode_reward")])
    return TransformedEnv(env, summed)


def make_actor_critic(env) -> tuple[ProbabilisticActor, TensorDictModule]:
    """A shared Gaussian actor on each robot's observation, a critic on the global state."""
    robots = len(env.group_map[GROUP])
    obs = env.observation_spec[GROUP, "observation"].shape[-1]
    action_spec = env.full_action_spec_unbatched[env.action_key]
    net = MultiAgentMLP(
        obs,
        2 * action_spec.shape[-1],
        robots,
        centralised=False,
        share_params=True,
        depth=2,
        num_cells=64,
        activation_class=nn.Tanh,
    )
    loc_scale = TensorDictModule(
        nn.Sequential(net, NormalParamExtractor()),
        in_keys=[(GROUP, "observation")],
        out_keys=[(GROUP, "loc"), (GROUP, "scale")],
    )
    actor = ProbabilisticActor(
        loc_scale,
        spec=action_spec,
        in_keys=[(GROUP, "loc"), (GROUP, "scale")],
        out_keys=[env.action_key],
        distribution_class=TanhNormal,
        distribution_kwargs={"low": action_spec.space.low, "high": action_spec.space.high},
        return_log_prob=True,
    )
    state = env.observation_spec["state"].shape[-1]
    critic = TensorDictModule(
        nn.Sequential(
            MLP(
                in_features=state,
                out_features=robots,
                depth=2,
                num_cells=64,
                activation_class=nn.Tanh,
            ),
            nn.Unflatten(-1, (robots, 1)),
        ),
        in_keys=["state"],
        out_keys=[(GROUP, "state_value")],
    )
    return actor, critic


def train(
    frames: int, frames_per_batch: int = 1000, epochs: int = 4, minibatch: int = 250, **config
) -> list[dict[str, float]]:
    """MAPPO for ``frames`` env steps; per batch: its losses, robot-episodes ended, successes."""
    torch.set_num_threads(1)  # small networks: one thread is faster (docs/learning/libraries.md)
    torch.manual_seed(0)
    env = make_env(**config)
    actor, critic = make_actor_critic(env)
    collector = SyncDataCollector(
        env, actor, frames_per_batch=frames_per_batch, total_frames=frames
    )
    buffer = ReplayBuffer(
        storage=LazyTensorStorage(frames_per_batch),
        sampler=SamplerWithoutReplacement(),
        batch_size=minibatch,
    )
    loss = ClipPPOLoss(actor_network=actor, critic_network=critic, entropy_coeff=1e-3)
    loss.set_keys(
        reward=env.reward_key,
        action=env.action_key,
        value=(GROUP, "state_value"),
        done=(GROUP, "done"),
        terminated=(GROUP, "terminated"),
    )
    loss.make_value_estimator(ValueEstimators.GAE, gamma=0.99, lmbda=0.95)
    optimiser = torch.optim.Adam(loss.parameters(), 3e-4)
    log = []
    for batch in collector:
        with torch.no_grad():
            loss.value_estimator(
                batch,
                params=loss.critic_network_params,
                target_params=loss.target_critic_network_params,
            )
        buffer.extend(batch.reshape(-1))
        for _ in range(epochs * frames_per_batch // minibatch):
            parts = loss(buffer.sample())
            total = parts["loss_objective"] + parts["loss_critic"] + parts["loss_entropy"]
            total.backward()
            nn.utils.clip_grad_norm_(loss.parameters(), 1.0)
            optimiser.step()
            optimiser.zero_grad()
        collector.update_policy_weights_()
        log.append(summary(batch, parts))
    collector.shutdown()
    return log


def summary(batch, parts) -> dict[str, float]:
    """The last minibatch's losses, and the robot-episodes that ended in ``batch``: a robot
    ends where it was running (mask) and its next step is done."""
    ended = batch[GROUP, "mask"] & batch["next", GROUP, "done"].squeeze(-1)
    success = batch["next", GROUP, "info", "success"].bool() & ended
    losses = {k: v.item() for k, v in parts.items() if k.startswith("loss")}
    return {**losses, "episodes": int(ended.sum()), "successes": int(success.sum())}


def main(frames: int = 100_000) -> None:
    for i, line in enumerate(train(frames, frames_per_batch=4000, **MULTI)):
        print(f"batch {i}: {line}")


if __name__ == "__main__":
    main(*map(int, sys.argv[1:]))
