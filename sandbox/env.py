"""The PettingZoo environment: one agent per SUR robot in a scenario's world."""

from __future__ import annotations

import copy
import dataclasses
import math
from collections.abc import Mapping
from typing import Any, ClassVar

import gymnasium
import numpy as np
from gymnasium.error import ResetNeeded
from gymnasium.utils import seeding
from pettingzoo import ParallelEnv

from sandbox import contract
from sandbox.config.rules import ConfigError, Rule, show
from sandbox.params import MAX_TIME_S, EpisodeSettings, episode_settings, robot_from, sonar_from
from sandbox.physics import currents
from sandbox.physics.current_config import check_covers, current_from
from sandbox.physics.world import FORCING, World
from sandbox.scenarios import builders as scenarios
from sandbox.scene import Layout, Scene, layout, snapshot
from sandbox.sensing.observe import columns, observe
from sandbox.sensing.rig import Rig
from sandbox.sensing.sensors import Choice, configure, observation_fields

EPISODE_KEYS = tuple(field.name for field in dataclasses.fields(EpisodeSettings))
"""The episode's keyword arguments (``conf/env/default.yaml``)."""
OUTCOME_KEYS = ("contacts", "reached", "success", "time_s")  # what a robot's episode came to
SPEED_BOUND_M_S = 1.0  # observation bound on u, v: ten times the robot's top speed
YAW_RATE_BOUND_RAD_S = 10.0


class SURParallelEnv(ParallelEnv):
    """Spherical underwater robots finding their way to targets among unknown obstacles.

    ## Description
    Each agent is one SUR (Guo, Li, Guo 2020) in a pymunk tank with static and moving obstacles.
    It senses the world only through four ultrasonic rangers and knows where its target lies;
    it acts with its water jets. Moving obstacles follow scripts and are not agents.

    ## Action Space
    ``Box(-1, 1, (2,), float32)``: index 0 is the surge force X and index 1 the yaw moment N, as
    fractions of the jets' limits (forward and counter-clockwise positive). Out-of-range actions
    are clipped.

    ## Observation Space
    ``Box(float32, (9,))`` per agent with the default sensors (the sonar alone):

    | Num | Observation                                   | Unit  | Min   | Max        |
    |-----|-----------------------------------------------|-------|-------|------------|
    | 0   | sonar L1, left (+90 deg)                      | m     | 0     | max range  |
    | 1   | sonar L2, front-left (+30 deg)                | m     | 0     | max range  |
    | 2   | sonar R1, front-right (-30 deg)               | m     | 0     | max range  |
    | 3   | sonar R2, right (-90 deg)                     | m     | 0     | max range  |
    | 4   | target bearing alpha, CCW positive (left > 0) | rad   | -pi   | pi         |
    | 5   | distance to the target                        | m     | 0     | tank diag. |
    | 6   | surge velocity u (body frame, over ground)    | m/s   | -1    | 1          |
    | 7   | sway velocity v (body frame, left > 0)        | m/s   | -1    | 1          |
    | 8   | yaw rate r (CCW positive)                     | rad/s | -10   | 10         |

    A sonar reading equal to the max range (0.8 m by default) means no echo. Velocities are
    clipped to the bounds. Ground truth (pose, clearance, contacts, ``reached``, ``success``)
    is in ``infos``, never in the observation. Other sensors (``sensors``,
    ``sandbox.sensing.sensors``) add their fields after index 8, in the order they are listed:
    ``sensors=["sonar", "compass"]`` gives ``Box(float32, (11,))``, the heading's cosine and sine at
    9 and 10. A sonar of other than four beams reads one field per beam at the front, and the rest
    follow them (``sandbox.sensing.sonar``). ``observation_fields`` names every index. Beyond
    the robots' sensors, ``scene()`` and ``layout()`` (``sandbox.scene``) are the public,
    read-only views of the state now and of the episode's fixed facts.

    With ``normalize_obs=True`` each index is divided by its physical bound ``obs_scale``:
    sonar ranges by the sonar's max range, alpha by pi, the target distance by the tank's
    diagonal, u and v by the robot's top speed, r by its top yaw rate; values are then clipped
    to [-1, 1] (a robot pushed faster than its top speed reads 1).

    ## Rewards
    Per step: ``progress_per_m`` times the approach to the target, ``contact`` per contact that
    began, ``arrival`` once on arrival, ``time_per_s`` times the step length,
    ``in_contact_per_s`` times the step length while the robot touches anything (its clearance
    is under ``collision_slop_m``), and ``clearance_per_s`` times the step length times
    ``1 - clearance / clearance_margin_m`` while the clearance is inside that margin.

    ## Starting State
    Drawn by the scenario from the seed: obstacle layout, start and target (where random), small
    jitter of the paper scenarios' starts, mover timing, sonar noise.

    ## Episode End
    1. Termination: the robot's centre is within ``arrival_tolerance_m`` of its target, or, with
       ``terminate_on_collision=True``, it touched anything.
    2. Truncation: ``max_time_s`` of simulated time have passed (``max_cycles`` steps if given);
       the default is the scenario's own ``max_time_s`` (every ``conf/scenario`` file has one).
       Every robot still running at that step is truncated, also one that arrives on it (it
       reads terminated and truncated), so the last step truncates every robot in it: RLlib
       ends the episode on ``all(truncateds)``.
    A finished robot leaves ``agents`` but stays in the water, parked with its jets off, so it is
    still an obstacle to the others.

    ## Input contract
    Every argument is checked before anything is built (``sandbox.params``: type, finiteness
    and range of each value; the scenario's layout), so a bad one raises a one-line
    ``ConfigError`` and nothing reaches pymunk. ``step`` raises ``ValueError`` naming the agent
    and the expected shape for a live agent's action that is not two finite numbers, for an
    unknown agent, and when a live agent has no action; it raises gymnasium's ``ResetNeeded``
    before the first ``reset`` and once every agent has finished (no phantom steps). As
    PettingZoo's own ``aec_to_parallel`` does, an action for an agent that has already
    finished is ignored, whatever it holds (``None``, the AEC API's action for a finished
    agent, NaN, or anything else).

    ## Infos
    Each robot's ground truth: ``position_m``, ``heading_rad``, ``target_m``, ``clearance_m``
    (m), and its outcome so far (``OUTCOME_KEYS``): ``contacts`` (contacts begun),
    ``reached``, ``success`` (reached without a contact) and ``time_s``. ``reset`` gives the
    same keys as ``step`` (TorchRL builds its specs from them); ``sandbox.wrappers.FixedAgents``
    leaves the outcome out of its reset infos, for SuperSuit, which merges them over the final
    step's.

    ## Copies and pickles
    ``pickle``, ``cloudpickle`` and ``copy.deepcopy`` copy the env by its constructor's
    arguments: the copy builds its own world, and a copy taken during an episode replays that
    episode's actions to stand where the original stands, to the last bit. The copy's next
    unseeded ``reset`` draws from fresh entropy, so copies (as SuperSuit's vector envs make
    them) play different layouts; ``reset(seed=s)`` gives the copy and the original the same
    episode. Attributes set on the env after construction and an open window are not copied.

    ## Arguments
    ``scenario`` (front, side, random, multi, any ``conf/scenario`` name, or a scenario config
    as a dict with its ``builder``), ``obstacles``,
    ``obstacle_speed`` (m/s), ``robots``, ``target`` and ``start`` ([x, y] m) override the
    scenario; ``robot`` and ``sonar`` are config names or dicts of overrides (a dict may name
    its base with ``name``); ``sensors``, the ``conf/sensor`` names of what the robots carry
    (the sonar always; dicts of overrides allowed, see ``sandbox.sensing.sensors.Choice``);
    ``current``, a water current that varies (a ``conf/current`` name, a dict with ``kind``,
    or a list of them, which add up; ``sandbox.physics.current_config``; None: the scenario's
    own uniform current); the episode keys of ``conf/env/default.yaml``; ``render_mode``
    (``"rgb_array"`` or ``"human"``) and ``render_size`` (pixels).

    ## Example
    >>> import sandbox
    >>> env = sandbox.parallel_env(scenario="front")
    >>> obs, infos = env.reset(seed=1)
    >>> obs["sur_0"].shape
    (9,)
    >>> obs, rewards, terms, truncs, infos = env.step({"sur_0": [1.0, 0.0]})
    """

    metadata: ClassVar[dict[str, Any]] = {
        "name": "sur_sandbox_v0",
        "render_modes": ["human", "rgb_array"],
        "render_fps": 10,
        "is_parallelizable": True,
    }

    def __init__(
        self,
        scenario: str | dict[str, Any] = "front",
        *,
        obstacles: int | list | None = None,
        obstacle_speed: float | None = None,
        robots: int | None = None,
        target: tuple[float, float] | None = None,
        start: tuple[float, float] | None = None,
        robot: str | dict | None = None,
        sonar: str | dict | None = None,
        sensors: Choice | None = None,
        current: Any = None,
        render_mode: str | None = None,
        render_size: tuple[int, int] = (640, 512),
        max_cycles: int | None = None,
        **episode: Any,
    ):
        # What a copy is rebuilt from (see "Copies and pickles"), taken before anything is used.
        self._config = copy.deepcopy(
            {
                "scenario": scenario,
                "obstacles": obstacles,
                "obstacle_speed": obstacle_speed,
                "robots": robots,
                "target": target,
                "start": start,
                "robot": robot,
                "sonar": sonar,
                "sensors": sensors,
                "current": current,
                "render_mode": render_mode,
                "render_size": render_size,
                "max_cycles": max_cycles,
                **episode,
            }
        )
        unknown = sorted(map(str, set(episode) - set(EPISODE_KEYS)))
        if unknown:
            allowed = sorted(set(self._config) - set(episode) | set(EPISODE_KEYS))
            raise ConfigError(f"unknown argument(s) {unknown}; allowed: {allowed}")
        self.scenario = scenarios.scenario_config(
            scenario,
            obstacles=obstacles,
            obstacle_speed=obstacle_speed,
            robots=robots,
            target=target,
            start=start,
        )
        if episode.get("max_time_s") is None:  # not given or null: the arena's own limit
            episode["max_time_s"] = self.scenario.get("max_time_s")
        settings = episode_settings(**episode)
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ConfigError(
                f"render_mode={render_mode!r} must be one of "
                f"{self.metadata['render_modes']} or None"
            )
        self.render_mode = render_mode
        self.render_size = Rule(int, ge=16, le=8192, unit="pixels", length=2).check(
            render_size, "render_size"
        )
        self.period_s, self.substeps = settings.control_period_s, settings.substeps
        self._slop_m, self._iterations = settings.collision_slop_m, settings.solver_iterations
        self._forcing = settings.forcing
        if self._forcing not in FORCING:
            raise ConfigError(f"forcing={show(self._forcing)} must be one of {list(FORCING)}")
        self.max_time_s = settings.max_time_s
        if max_cycles is not None:
            most = int(MAX_TIME_S / self.period_s + 1e-9)  # the longest episode, in steps
            self.max_time_s = (
                Rule(int, ge=1, le=most).check(max_cycles, "max_cycles") * self.period_s
            )
        self.tolerance_m = settings.arrival_tolerance_m
        self.terminate_on_collision = settings.terminate_on_collision
        self.normalize_obs = settings.normalize_obs
        self.weights = dict(settings.reward)
        self.robot = robot_from(robot)
        self._max_surge_n, self._max_yaw_nm = self.robot.max_surge_n, self.robot.max_yaw_nm
        self.sonar_params = sonar_from(sonar)
        self._mounts = configure(sensors)  # the sensors besides the sonar
        # The current given, else the scenario's own that varies (its flow), else None: the
        # scenario's uniform current.
        self._current = current_from(current if current is not None else self.scenario.get("flow"))
        # A trial layout checks the config now and tells how many robots there are.
        self._make_world(np.random.default_rng(0))
        self._check_layout(self.world.spec)
        if self._current is not None:
            check_covers(self._current, self.world.spec.bounds)
        # Every observation index's field (sandbox.contract.Field), in order.
        self.observation_fields = observation_fields(self.rig.sensors)
        n = len(self.world.bodies)
        self.possible_agents = [f"sur_{i}" for i in range(n)]
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        self.agents: list[str] = []
        self._has_reset = False
        self._obs_space = self._observation_space()
        self._act_space = gymnasium.spaces.Box(-1.0, 1.0, (contract.ACT_SIZE,), np.float32)
        self.observation_spaces = dict.fromkeys(self.possible_agents, self._obs_space)
        self.action_spaces = dict.fromkeys(self.possible_agents, self._act_space)
        self.state_space = self._state_space()
        self.np_random, _ = seeding.np_random(None)
        # The generator as it was before reset drew the episode, and every step's (X, N) of each
        # live robot in turn, flat (plain floats: nothing for the garbage collector to scan).
        self._episode: tuple[np.random.Generator, list[float]] | None = None
        self._renderer = None
        self._window = None

    # -- spaces ------------------------------------------------------------------------------
    def observation_space(self, agent: str) -> gymnasium.spaces.Box:
        """The same Box for every robot (see the class docstring)."""
        return self._obs_space

    def action_space(self, agent: str) -> gymnasium.spaces.Box:
        """The same Box(-1, 1, (2,)) for every robot."""
        return self._act_space

    def _observation_space(self) -> gymnasium.spaces.Box:
        xmin, ymin, xmax, ymax = self.world.spec.bounds
        quantities = {  # what contract.OBSERVATION's bounds and scales name
            "max_range": self.sonar_params.max_range_m,
            "diagonal": math.hypot(xmax - xmin, ymax - ymin),
            "speed_bound": SPEED_BOUND_M_S,
            "yaw_rate_bound": YAW_RATE_BOUND_RAD_S,
            "top_speed": self.robot.top_speed_m_s,
            "top_yaw_rate": self.robot.top_yaw_rate_rad_s,
        }
        fields = self.observation_fields
        low, high, scale = (np.array(c, np.float64) for c in contract.bounds(quantities, fields))
        index = {field.name: k for k, field in enumerate(fields)}
        self._columns = columns(index, [field.name for field in self.rig.sonar.fields])
        self._distance_column = index["DISTANCE"]
        self._obs_shape = (len(self.possible_agents), len(fields))
        self._extra = []  # the other sensors' columns, each a slice
        start = len(self.rig.sonar.fields) + len(contract.NAVIGATION)
        for sensor in self.rig.sensors[1:]:
            self._extra.append(slice(start, start + len(sensor.fields)))
            start += len(sensor.fields)
        self.obs_scale = scale.astype(np.float32)  # the physical bound of each index
        if self.normalize_obs:  # clip at the bounds in physical units, then divide
            low, high = np.maximum(low, -scale), np.minimum(high, scale)
            self._space_low = (low / scale).astype(np.float32)
            self._space_high = (high / scale).astype(np.float32)
            self._obs_inverse_scale = (1.0 / scale).astype(np.float32)
        else:
            self._space_low, self._space_high = low.astype(np.float32), high.astype(np.float32)
        self._obs_low, self._obs_high = low.astype(np.float32), high.astype(np.float32)
        return gymnasium.spaces.Box(self._space_low, self._space_high, dtype=np.float32)

    def _state_space(self) -> gymnasium.spaces.Box:
        """Every robot's (x, y, psi, vx, vy, r, target x, target y), then every mover's
        (x, y, vx, vy); positions in metres, psi wrapped to [-pi, pi]."""
        xmin, ymin, xmax, ymax = self.world.spec.bounds
        s, w = SPEED_BOUND_M_S, YAW_RATE_BOUND_RAD_S
        robot_low = [xmin, ymin, -math.pi, -s, -s, -w, xmin, ymin]
        robot_high = [xmax, ymax, math.pi, s, s, w, xmax, ymax]
        n, m = len(self.world.bodies), len(self.world.movers)
        low = np.array(robot_low * n + [xmin, ymin, -s, -s] * m, np.float32)
        high = np.array(robot_high * n + [xmax, ymax, s, s] * m, np.float32)
        self._state_low, self._state_high = low, high
        return gymnasium.spaces.Box(low, high, dtype=np.float32)

    # -- episode -----------------------------------------------------------------------------
    def _make_world(self, rng: np.random.Generator) -> None:
        """A new layout drawn from ``rng``: the world, and the rig its robots carry, read once."""
        spec = scenarios.build(self.scenario, rng, self.robot.radius_m)
        if self._current is not None:
            spec = dataclasses.replace(spec, current=currents.combine(self._current, spec.bounds))
        seed = int(rng.integers(2**63))
        self.world = World(
            spec,
            self.robot,
            control_period_s=self.period_s,
            substeps=self.substeps,
            collision_slop_m=self._slop_m,
            solver_iterations=self._iterations,
            forcing=self._forcing,
        )
        self.rig = Rig(self.sonar_params, self.robot, self._mounts, seed)
        self.rig.refresh(self.world)

    def _check_layout(self, spec) -> None:
        """Reject what the scenario's own checks cannot know: an arrival tolerance wider than
        the tank, and a robot that starts where it would arrive at once."""
        xmin, ymin, xmax, ymax = spec.bounds
        diagonal = math.hypot(xmax - xmin, ymax - ymin)
        if self.tolerance_m > diagonal:
            raise ConfigError(
                f"arrival_tolerance_m={self.tolerance_m:g} must be in [0.005, {diagonal:.3g}] "
                "(m): at most the tank's diagonal"
            )
        for i, r in enumerate(spec.robots):
            gap = math.dist(r.start, r.target)
            if gap <= self.tolerance_m:
                raise ConfigError(
                    f"robot {i} starts {gap:.3g} m from its target {show(list(r.target))}, "
                    f"within arrival_tolerance_m={self.tolerance_m:g}: start and target must "
                    "be apart, or it arrives at once"
                )

    def reset(self, seed: int | None = None, options: dict | None = None):
        """A new episode; with ``seed`` it is the same episode, to the last bit, every time.

        Args:
            seed: seeds the episode's layout, jitter and sonar noise; ``None`` continues the
                env's random stream.
            options: accepted for the PettingZoo API; unused.

        Returns:
            tuple[dict, dict]: ``(observations, infos)``, keyed by agent.
        """
        if seed is not None:
            self.np_random, _ = seeding.np_random(seed)
        self._episode = (copy.deepcopy(self.np_random), [])
        self._make_world(self.np_random)
        self.agents = list(self.possible_agents)
        self._has_reset = True
        self._targets = np.array([r.target for r in self.world.spec.robots], dtype=float)
        self._target_points = [tuple(t) for t in self._targets.tolist()]
        self._contacts_seen = 0
        self._contact_counts = [0] * len(self.possible_agents)
        self._reached = [False] * len(self.possible_agents)
        obs, self._distance = self._observe()
        if self._renderer is not None:
            self._renderer.reset()
        return (
            {a: obs[i] for i, a in enumerate(self.agents)},
            {a: self._info(i) for i, a in enumerate(self.agents)},
        )

    def step(self, actions: dict[str, Any]):
        """Advance one control period; finished robots leave ``agents`` (see Episode End).

        Args:
            actions: an action for every live agent; see "Input contract" in the class
                docstring for what is accepted.

        Returns:
            tuple[dict, dict, dict, dict, dict]: ``(observations, rewards, terminations,
                truncations, infos)``, keyed by the agents that were live at this step.

        Raises:
            ValueError: for a malformed action, an unknown agent, or a live agent without an
                action.
            gymnasium.error.ResetNeeded: before the first ``reset`` or once every agent has
                finished.
        """
        if not self._has_reset:
            raise ResetNeeded("step() before reset(): call reset() first")
        if not self.agents:
            raise ResetNeeded("step() with no live agents: the episode has ended; call reset()")
        if not isinstance(actions, Mapping):
            raise ValueError(
                f"actions={show(actions)} must be a dict {{agent: action}} for agents {self.agents}"
            )
        commands = {}
        for agent, action in actions.items():
            if agent not in self._index:
                raise ValueError(
                    f"step(): unknown agent {show(agent)}; the agents are {self.possible_agents}"
                )
            if agent in self.agents:  # a finished robot's action is ignored, whatever it holds
                commands[agent] = _action(agent, action)
        missing = [a for a in self.agents if a not in commands]
        if missing:
            raise ValueError(f"step(): no action for live agent(s) {missing}")
        result = self._advance(commands)
        if self.render_mode == "human":
            self.render()
        return result

    def _advance(self, commands: dict[str, tuple[float, float]]):
        """One control period with the live robots' checked (X, N) fractions; ``step``'s result.
        A finished robot stays parked, its jets off."""
        surge, yaw = [0.0] * len(self.possible_agents), [0.0] * len(self.possible_agents)
        xmax, nmax = self._max_surge_n, self._max_yaw_nm
        record = self._episode[1]
        for agent in self.agents:
            x, n = command = commands[agent]
            record += command
            i = self._index[agent]
            surge[i] = min(max(x, -1.0), 1.0) * xmax
            yaw[i] = min(max(n, -1.0), 1.0) * nmax
        world, rig = self.world, self.rig
        world.step(surge, yaw)
        rig.refresh(world)
        obs, distance = self._observe()
        new_contacts = self._count_new_contacts()
        w = self.weights
        per_step = w["time_per_s"] * self.period_s
        touching = (rig.clearance < self._slop_m).tolist()
        shaping = w["clearance_per_s"] * self.period_s
        margin = w["clearance_margin_m"]
        timed_out = world.time_s >= self.max_time_s - 1e-9
        observations, rewards, terminations, truncations, infos = {}, {}, {}, {}, {}
        for agent in self.agents:
            i = self._index[agent]
            arrived = distance[i] <= self.tolerance_m
            self._reached[i] |= arrived
            touched = new_contacts[i] if new_contacts else 0
            reward = w["progress_per_m"] * (self._distance[i] - distance[i]) + per_step
            reward += w["contact"] * touched + w["arrival"] * arrived
            reward += w["in_contact_per_s"] * self.period_s * touching[i]
            if shaping:
                reward += shaping * max(0.0, 1.0 - float(rig.clearance[i]) / margin)
            observations[agent] = obs[i]
            rewards[agent] = reward
            terminations[agent] = arrived or (self.terminate_on_collision and touched > 0)
            truncations[agent] = timed_out
            infos[agent] = self._info(i)
        self._distance = distance
        self.agents = [a for a in self.agents if not (terminations[a] or truncations[a])]
        return observations, rewards, terminations, truncations, infos

    def _count_new_contacts(self) -> list[int] | None:
        """Contacts begun per robot since the last call, or None when there were none."""
        contacts = self.world.contacts
        if len(contacts) == self._contacts_seen:
            return None
        counts = [0] * len(self.possible_agents)
        for contact in contacts[self._contacts_seen :]:
            counts[contact.robot] += 1
            self._contact_counts[contact.robot] += 1
        self._contacts_seen = len(contacts)
        return counts

    def _observe(self) -> tuple[np.ndarray, list[float]]:
        """Every robot's observation row, and its distance to its target (m), taken before
        ``normalize_obs`` scales it: arrival and the progress reward are in metres."""
        world = self.world
        out = np.empty(self._obs_shape, np.float32)
        low, high = self._obs_low, self._obs_high
        observe(world.robot_states, self._targets, self.rig.readings, low, high, self._columns, out)
        if self._extra:
            for sensor, cols in zip(self.rig.sensors[1:], self._extra, strict=True):
                np.clip(sensor.values, low[cols], high[cols], out=out[:, cols])
        distance = out[:, self._distance_column].tolist()
        if self.normalize_obs:
            out *= self._obs_inverse_scale
            np.clip(out, self._space_low, self._space_high, out=out)
        return out, distance

    def _info(self, i: int) -> dict[str, Any]:
        x, y, psi = self.world.poses[i].tolist()
        return {
            "position_m": (x, y),
            "heading_rad": psi,
            "target_m": self._target_points[i],
            "clearance_m": float(self.rig.clearance[i]),
            "current_m_s": (float(self.world.water[i, 0]), float(self.world.water[i, 1])),
            "contacts": self._contact_counts[i],
            "reached": self._reached[i],
            "success": self._reached[i] and self._contact_counts[i] == 0,
            "time_s": self.world.time_s,
        }

    def scene(self) -> Scene:
        """A read-only snapshot of every robot and moving obstacle (``sandbox.scene.Scene``):
        the privileged view, beyond any robot's own sensors."""
        active = [a in self.agents for a in self.possible_agents]
        return snapshot(self.world, self.rig, self._targets, active)

    def layout(self) -> Layout:
        """What is fixed through the current episode (``sandbox.scene.Layout``): the tank, the
        static obstacles, starts and targets, radii, and the condition's facts."""
        return layout(self.world, self.scenario, self.sonar_params)

    def state(self) -> np.ndarray:
        """The global state, float32, laid out as ``state_space`` says."""
        world = self.world
        robots = world.robot_states.copy()
        robots[:, 2] = np.angle(np.exp(1j * robots[:, 2]))
        parts = [np.column_stack([robots, self._targets]).ravel(), world.mover_states().ravel()]
        state = np.concatenate(parts).astype(np.float32)
        return np.clip(state, self._state_low, self._state_high, out=state)

    # -- copies ------------------------------------------------------------------------------
    def __getstate__(self) -> dict[str, Any]:
        """The constructor's arguments and the current episode's start and commands: pymunk's
        space holds C pointers, so a copy builds its own world (see "Copies and pickles")."""
        return {"config": self._config, "episode": self._episode}

    def __setstate__(self, state: dict[str, Any]) -> None:
        SURParallelEnv.__init__(self, **state["config"])
        if state["episode"] is not None:
            self.np_random, record = state["episode"]
            self.reset()
            commands = zip(record[0::2], record[1::2], strict=True)
            remaining = len(record) // 2
            while remaining:  # the episode's steps again, each live robot's command in turn
                step = {agent: next(commands) for agent in self.agents}
                remaining -= len(step)
                self._advance(step)
        self.np_random, _ = seeding.np_random(None)  # its own episodes, unless seeded

    # -- rendering ---------------------------------------------------------------------------
    def render(self, mode: str | None = None) -> np.ndarray | None:
        """The current frame (``rgb_array``), or draw it in a window (``human``).

        Args:
            mode: ignored; ``render_mode``, given to the constructor, decides (RLlib passes
                it here again).
        """
        if self.render_mode is None:
            gymnasium.logger.warn("render() called without a render_mode")
            return None
        if self.render_mode == "human" and self._window is None:
            import pygame

            # Open the window before the renderer, which falls back to SDL's dummy driver.
            pygame.display.init()
            self._window = pygame.display.set_mode(self.render_size)
        from sandbox.drawing.render import Renderer

        if self._renderer is None:
            self._renderer = Renderer(*self.render_size)
        done = {i for a, i in self._index.items() if a not in self.agents}
        frame = self._renderer.frame(self.world, self.rig, done=done)
        if self.render_mode == "rgb_array":
            return frame
        self._show(frame)
        return None

    def _show(self, frame: np.ndarray) -> None:
        """Blit a frame to the window (a no-op window under SDL_VIDEODRIVER=dummy)."""
        import pygame

        pygame.surfarray.blit_array(self._window, frame.swapaxes(0, 1))
        pygame.event.pump()
        pygame.display.flip()

    def close(self) -> None:
        """Release the renderer and close the window, if any."""
        self._renderer = None
        if self._window is not None:
            import pygame

            pygame.display.quit()
            self._window = None


def _action(agent: str, action: Any) -> tuple[float, float]:
    """An agent's action as (X, N) fractions, or a ``ValueError`` naming the agent and the
    expected shape: it must be two finite numbers (an array, list or tuple)."""
    if type(action) is np.ndarray and action.shape == (2,) and action.dtype.kind == "f":
        x, n = action.tolist()  # the common case, without a copy
    else:
        try:
            array = np.asarray(action)
        except (TypeError, ValueError):
            array = None
        if array is None or array.shape != (2,) or array.dtype.kind not in "iuf":
            raise ValueError(
                f"action of {agent}={show(action)} must be 2 numbers [X, N] "
                f"(Box(-1, 1, (2,), float32)), got {_kind(action)}"
            )
        x, n = array.astype(float).tolist()
    if not (math.isfinite(x) and math.isfinite(n)):
        raise ValueError(f"action of {agent}=[{x:g}, {n:g}] must be finite (Box(-1, 1, (2,)))")
    return x, n


def _kind(action: Any) -> str:
    """What an action was, for an error message: its type, and its shape if it has one."""
    try:
        shape = np.shape(action)
    except ValueError:  # a ragged sequence
        shape = None
    return f"{type(action).__name__} of shape {shape}" if shape else type(action).__name__
