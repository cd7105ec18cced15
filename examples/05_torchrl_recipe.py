"""The env in TorchRL: PettingZooWrapper with a mask, checked and rolled out with fuzzy robots.

TorchRL's ``PettingZooWrapper`` resets the whole episode when the first robot arrives unless it
is told otherwise (``done_on_any=True`` is its default for parallel envs). With
``use_mask=True, done_on_any=False`` the episode runs until the last robot has finished, and
``("sur", "mask")`` tells which robots are still running. Needs the rl extra.
"""

import warnings

import torch
from torchrl.envs.libs.pettingzoo import PettingZooWrapper
from torchrl.envs.utils import check_env_specs

import agents
import sandbox

warnings.filterwarnings("ignore", message="PettingZoo in TorchRL is tested")


def masked_env(**config) -> PettingZooWrapper:
    """The env as a TorchRL env, one group ``sur`` of all robots, with an arrival mask."""
    return PettingZooWrapper(
        sandbox.parallel_env(**config), use_mask=True, done_on_any=False, seed=0
    )


def fuzzy_policy(robots: int):
    """A TorchRL policy: the fuzzy planner for every robot, from ``("sur", "observation")``."""
    controllers = [agents.make("fuzzy") for _ in range(robots)]

    def policy(td):
        obs = td["sur", "observation"].numpy()
        actions = agents.act_all(controllers, obs)
        td["sur", "action"] = torch.as_tensor(actions) * td["sur", "mask"][:, None]
        return td

    return policy


def main() -> list[int]:
    """Check the specs, roll out one episode; the number of running robots at every step."""
    env = masked_env(scenario="multi", robots=4)
    check_env_specs(env)
    rollout = env.rollout(5000, policy=fuzzy_policy(4), break_when_any_done=True)
    running = rollout["next", "sur", "mask"].sum(-1).tolist()
    before = [4, *running]
    drops = [(step, count) for step, count in enumerate(running) if count != before[step]]
    print(f"{len(running)} steps; running robots fell at (step, count): {drops}")
    return running


if __name__ == "__main__":
    main()
