"""A Stable-Baselines3 ``VecEnv`` of several worlds, one slot per robot per world.

``sandbox.vec_env(n_envs, **cfg)`` makes ``n_envs`` copies of ``sandbox.parallel_env(**cfg)``,
each behind ``FixedAgents``, and lays their robots side by side: slot ``k * robots + i`` is robot
i of copy k, so a parameter-shared policy (SB3's PPO) sees ``n_envs * robots`` agents. What SB3
expects of a ``VecEnv`` holds slot by slot:

- ``done`` is True once per robot-episode, when the robot arrives or the time limit comes;
  ``infos[slot]["TimeLimit.truncated"]`` tells the time limit apart (SB3 bootstraps the value
  there), and ``infos[slot]["terminal_observation"]`` holds the robot's last observation.
- A world restarts when its last robot has finished; until then a finished robot's slot reads
  zeros with zero reward (``FixedAgents``).
- Each copy draws the seeds of its episodes from a stream of its own (``numpy``'s
  ``SeedSequence.spawn``), so the copies play different layouts; ``seed(s)`` restarts the
  streams, which is what ``PPO(seed=s)`` calls, so a run is repeatable.

With ``n_procs > 1`` the copies are split over that many worker processes (``forkserver``),
which step at the same time; the slots and the seeds are the same as in one process.
"""

from __future__ import annotations

import itertools
import multiprocessing
from collections.abc import Sequence
from typing import Any

import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvIndices

from sandbox.config.rules import ConfigError, Rule
from sandbox.env import SURParallelEnv
from sandbox.wrappers import FixedAgents


class Copies:
    """Some copies of the env, stepped one after another in this process."""

    def __init__(self, count: int, config: dict[str, Any]):
        self.envs = [FixedAgents(SURParallelEnv(**config)) for _ in range(count)]
        self.agents = list(self.envs[0].possible_agents)
        self.streams = [np.random.default_rng() for _ in self.envs]

    def seed(self, sequences: Sequence[np.random.SeedSequence]) -> None:
        """Restart each copy's stream of episode seeds."""
        self.streams = [np.random.default_rng(s) for s in sequences]

    def _reset(self, k: int) -> np.ndarray:
        observations, _ = self.envs[k].reset(seed=int(self.streams[k].integers(2**63)))
        return np.stack([observations[a] for a in self.agents])

    def reset(self) -> np.ndarray:
        """Start a new episode in every copy; observations (copies * robots, obs size)."""
        return np.concatenate([self._reset(k) for k in range(len(self.envs))])

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, list]:
        """One control step of every copy (actions (copies * robots, 2)); SB3's step result."""
        n = len(self.agents)
        obs, rewards, dones, infos = [], [], [], []
        for k, env in enumerate(self.envs):
            rows = actions[k * n : (k + 1) * n]
            step = env.step({a: rows[i] for i, a in enumerate(self.agents)})
            observations, reward, terminated, truncated, info = step
            copy_obs = np.stack([observations[a] for a in self.agents])
            copy_infos = [dict(info[a]) for a in self.agents]
            copy_dones = np.zeros(n, dtype=bool)
            for i, agent in enumerate(self.agents):
                term, trunc = terminated.get(agent, False), truncated.get(agent, False)
                copy_infos[i]["TimeLimit.truncated"] = trunc and not term  # as DummyVecEnv
                if term or trunc:
                    copy_dones[i] = True
                    copy_infos[i]["terminal_observation"] = copy_obs[i].copy()
            if not env.agents:
                copy_obs = self._reset(k)
            obs.append(copy_obs)
            rewards.append([reward[a] for a in self.agents])
            dones.append(copy_dones)
            infos += copy_infos
        return (
            np.concatenate(obs),
            np.asarray(rewards, dtype=np.float32).ravel(),
            np.concatenate(dones),
            infos,
        )

    def get_attr(self, name: str, copies: Sequence[int]) -> list:
        """Attribute ``name`` of the given copies' envs."""
        return [getattr(self.envs[k].unwrapped, name) for k in copies]

    def set_attr(self, name: str, value: Any, copies: Sequence[int]) -> None:
        """Set attribute ``name`` of the given copies' envs."""
        for k in copies:
            setattr(self.envs[k].unwrapped, name, value)

    def env_method(self, name: str, args: tuple, kwargs: dict, copies: Sequence[int]) -> list:
        """Call method ``name`` of the given copies' envs."""
        return [getattr(self.envs[k].unwrapped, name)(*args, **kwargs) for k in copies]

    def close(self) -> None:
        """Close every copy."""
        for env in self.envs:
            env.close()


def _work(connection, count: int, config: dict[str, Any]) -> None:
    """A worker process: run ``Copies`` commands sent as (method name, arguments) until close."""
    copies = Copies(count, config)
    connection.send(None)  # built
    while True:
        name, args = connection.recv()
        connection.send(getattr(copies, name)(*args))
        if name == "close":
            connection.close()
            return


class _Remote:
    """``Copies`` in a worker process: ``call`` sends a command, ``result`` waits for it."""

    def __init__(self, context, count: int, config: dict[str, Any]):
        self.connection, child = context.Pipe()
        self.process = context.Process(target=_work, args=(child, count, config), daemon=True)
        self.process.start()
        child.close()
        self.connection.recv()

    def call(self, name: str, *args: Any) -> None:
        self.connection.send((name, args))

    def result(self) -> Any:
        return self.connection.recv()


def check_counts(n_envs: int, n_procs: int) -> None:
    """A one-line ``ConfigError`` unless both are whole numbers >= 1 and ``n_procs <= n_envs``
    (a worker process steps at least one copy)."""
    for key, value in (("n_envs", n_envs), ("n_procs", n_procs)):
        Rule(int, ge=1).check(value, key)
    if n_procs > n_envs:
        raise ConfigError(f"n_procs={n_procs} must be at most n_envs={n_envs}")


class SURVecEnv(VecEnv):
    """``n_envs`` worlds of ``sandbox.parallel_env(**config)``, one slot per robot (see the
    module docstring for what each slot reports).

    Args:
        n_envs: the number of copies (worlds).
        n_procs: worker processes that step the copies at the same time; 1 steps them in this
            process. The slots and seeds are the same either way.
        **config: the env's keyword arguments, the same for every copy.

    Raises:
        ConfigError: for a count that is not a whole number >= 1, ``n_procs > n_envs``, or a
            bad value of ``config``.
    """

    def __init__(self, n_envs: int, n_procs: int = 1, **config: Any):
        check_counts(n_envs, n_procs)
        probe = SURParallelEnv(**config)
        self.robots = len(probe.possible_agents)
        observation_space = probe.observation_space(probe.possible_agents[0])
        action_space = probe.action_space(probe.possible_agents[0])
        probe.close()
        self.n_envs = n_envs
        sizes = [len(part) for part in np.array_split(np.arange(n_envs), n_procs)]
        self._first = np.cumsum([0, *sizes])  # first copy of each group
        if n_procs == 1:
            self._local: Copies | None = Copies(n_envs, config)
            self._groups: list[_Remote] = []
        else:
            self._local = None
            context = multiprocessing.get_context("forkserver")
            self._groups = [_Remote(context, size, config) for size in sizes]
        self.num_envs, self.closed = n_envs * self.robots, False  # get_attr needs them now
        super().__init__(self.num_envs, observation_space, action_space)
        self.seed(None)

    # -- running commands on every group ----------------------------------------------------
    def _each(self, name: str, per_group: Sequence[tuple]) -> list:
        """Call ``name`` on every group with its own arguments; the results in group order."""
        if self._local is not None:
            return [getattr(self._local, name)(*per_group[0])]
        for group, args in zip(self._groups, per_group, strict=True):
            group.call(name, *args)
        return [group.result() for group in self._groups]

    def _by_group(self, indices: VecEnvIndices) -> list[list[int]]:
        """Each group's local copy numbers holding the slots ``indices``."""
        slots = self._get_indices(indices)
        copies = sorted({slot // self.robots for slot in slots})
        groups: list[list[int]] = [[] for _ in range(len(self._first) - 1)]
        for copy in copies:
            g = int(np.searchsorted(self._first, copy, side="right")) - 1
            groups[g].append(copy - int(self._first[g]))
        return groups

    def _per_slot(self, indices: VecEnvIndices, per_copy: list) -> list:
        """Expand per-copy results (in copy order) to the slots ``indices``."""
        slots = list(self._get_indices(indices))
        copies = sorted({slot // self.robots for slot in slots})
        value = dict(zip(copies, per_copy, strict=True))
        return [value[slot // self.robots] for slot in slots]

    # -- VecEnv ------------------------------------------------------------------------------
    def seed(self, seed: int | None = None) -> list[int]:
        """Restart every copy's episode-seed stream from ``seed`` (None: fresh entropy); the
        first word of each copy's stream, per slot."""
        children = np.random.SeedSequence(seed).spawn(self.n_envs)
        groups = [children[a:b] for a, b in zip(self._first[:-1], self._first[1:], strict=True)]
        self._each("seed", [(group,) for group in groups])
        words = [int(child.generate_state(1)[0]) for child in children]
        return [words[slot // self.robots] for slot in range(self.num_envs)]

    def reset(self) -> np.ndarray:
        """A new episode in every world, seeds from the streams."""
        return np.concatenate(self._each("reset", [()] * len(self._first[:-1])))

    def step_async(self, actions: np.ndarray) -> None:
        actions = np.asarray(actions, dtype=np.float32).reshape(self.num_envs, -1)
        bounds = self._first * self.robots
        self._actions = [(actions[a:b],) for a, b in itertools.pairwise(bounds)]
        if self._local is None:
            for group, args in zip(self._groups, self._actions, strict=True):
                group.call("step", *args)

    def step_wait(self):
        if self._local is not None:
            results = [self._local.step(*self._actions[0])]
        else:
            results = [group.result() for group in self._groups]
        obs, rewards, dones, infos = zip(*results, strict=True)
        return (
            np.concatenate(obs),
            np.concatenate(rewards),
            np.concatenate(dones),
            [info for part in infos for info in part],
        )

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        """Attribute ``attr_name`` of the env holding each slot."""
        groups = self._by_group(indices)
        parts = self._each("get_attr", [(attr_name, copies) for copies in groups])
        return self._per_slot(indices, [value for part in parts for value in part])

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        """Set attribute ``attr_name`` of the envs holding the slots."""
        groups = self._by_group(indices)
        self._each("set_attr", [(attr_name, value, copies) for copies in groups])

    def env_method(
        self, method_name: str, *method_args, indices: VecEnvIndices = None, **method_kwargs
    ) -> list[Any]:
        """Call ``method_name`` on the env holding each slot (once per env)."""
        groups = self._by_group(indices)
        args = [(method_name, method_args, method_kwargs, copies) for copies in groups]
        parts = self._each("env_method", args)
        return self._per_slot(indices, [value for part in parts for value in part])

    def env_is_wrapped(self, wrapper_class: type, indices: VecEnvIndices = None) -> list[bool]:
        """No slot is a gymnasium env, so none is wrapped by a gymnasium wrapper."""
        return [False] * len(list(self._get_indices(indices)))

    def close(self) -> None:
        """Close every copy and end the worker processes."""
        if self.closed:
            return
        self._each("close", [()] * len(self._first[:-1]))
        for group in self._groups:
            group.process.join(timeout=5)
        self.closed = True
