"""ORCA (van den Berg et al. 2011) through ``pyrvo``, the RVO2 library's bindings: a classical
multi-robot reference with privileged information.

Each control step, one RVO2 simulator is built from the env's public snapshot
(``env.scene()``): every robot as an ORCA agent at its position with its velocity, its hull
radius plus ``margin_m``, and a preferred velocity at ``cruise_speed`` of top speed straight at
its target (a finished, parked robot prefers to stay put); every moving obstacle as an agent
keeping its own velocity; the tank's walls as an obstacle polygon; and each sonar echo of the
robots as a small square obstacle, since static obstacles are known only through the sonar.
One ``do_step`` gives every robot its new velocity, and the pilot flies it: the heading change
to the new velocity's direction, and its speed as a fraction of the top speed.

What it knows that the other controllers do not: the other robots' and the movers' positions
and velocities, and the tank's walls. Results label it ``orca (privileged)``. ORCA shares the
avoidance between two agents; movers do not take their half, and the robots cannot move
sideways (surge and yaw only), which the margin covers in part.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from agents.base import valid_observation
from agents.guidance import CRUISE, GuidanceController
from sandbox.config.rules import ConfigError, Rule, checked
from sandbox.params import sonar_from

RULES = {
    "time_horizon_s": Rule(gt=0, le=1000, unit="s"),
    "obstacle_time_horizon_s": Rule(gt=0, le=1000, unit="s"),
    "neighbor_distance_m": Rule(gt=0, le=1000, unit="m"),
    "max_neighbors": Rule(int, ge=0, le=10_000),
    "margin_m": Rule(ge=0, le=10, unit="m"),
    "echo_size_m": Rule(gt=0, le=10, unit="m"),
    "cruise_speed": CRUISE,
}
"""What each of the ORCA parameters may be."""


class OrcaController(GuidanceController):
    """ORCA velocities from the env's scene, flown by the pilot (see the module docstring).

    Privileged: it reads every robot's and mover's true position and velocity from
    ``env.scene()``, which the entry points hand it with ``attach``.

    Args:
        pilot: the pilot's gains (``conf/pilot/default.yaml``).
        time_horizon_s: RVO2's time horizon for other agents (s).
        obstacle_time_horizon_s: RVO2's time horizon for obstacles (s).
        neighbor_distance_m: how far RVO2 looks for other agents (m).
        max_neighbors: how many other agents RVO2 considers.
        margin_m: added to the hull radius for RVO2 (m).
        echo_size_m: side of the square obstacle each sonar echo becomes (m).
        cruise_speed: preferred speed towards the target, a fraction of top speed.
        robot: the robot the pilot is tuned on (a config name or a dict of overrides).
        sonar: the sonar whose echoes become obstacles; it must have four beams.
        ignore_beyond_target: read an echo farther than the target as no echo.

    Raises:
        ConfigError: when the ``orca`` extra (``pyrvo``) is not installed.
    """

    def __init__(
        self,
        pilot: dict[str, Any],
        time_horizon_s: float,
        obstacle_time_horizon_s: float,
        neighbor_distance_m: float,
        max_neighbors: int,
        margin_m: float,
        echo_size_m: float,
        cruise_speed: float,
        robot: str | dict = "sur",
        sonar: str | dict = "us1000",
        ignore_beyond_target: bool = True,
    ):
        super().__init__(pilot, robot, sonar, ignore_beyond_target)
        try:
            import pyrvo  # noqa: F401
        except ImportError:
            raise ConfigError("agent=orca needs the orca extra: pip install -e '.[orca]'") from None
        self.mount_rad = np.radians(sonar_from(sonar).mount_deg)
        (
            self.horizon_s,
            self.obstacle_horizon_s,
            self.neighbor_m,
            self.max_neighbors,
            self.margin_m,
            self.echo_m,
            self.cruise_speed,
        ) = checked(
            RULES,
            "agent",
            time_horizon_s=time_horizon_s,
            obstacle_time_horizon_s=obstacle_time_horizon_s,
            neighbor_distance_m=neighbor_distance_m,
            max_neighbors=max_neighbors,
            margin_m=margin_m,
            echo_size_m=echo_size_m,
            cruise_speed=cruise_speed,
        )
        self.env, self.index = None, None

    def attach(self, env, index: int) -> None:
        """Read the scene of ``env`` (through ``env.scene()``) as robot ``index``."""
        self.env, self.index = env, index

    def act(self, observation: np.ndarray) -> np.ndarray:
        """The pilot's action flying this robot's ORCA velocity."""
        return self.act_many([self], valid_observation(observation)[None, :])[0]

    @classmethod
    def act_many(
        cls, controllers: Sequence[OrcaController], observations: np.ndarray
    ) -> np.ndarray:
        """Actions (n, 2) of robots in one env: one ORCA step for all of them."""
        first = controllers[0]
        if first.env is None or any(c.env is not first.env for c in controllers):
            raise ConfigError(
                "agent=orca reads the env's scene: call attach(env, robot index) after reset "
                "(experiments' episode loop does)"
            )
        scene = first.env.scene()
        velocities = first.orca_velocities(scene, controllers, observations)
        theta, speed = np.zeros(len(controllers)), np.zeros(len(controllers))
        for k, (c, v) in enumerate(zip(controllers, velocities, strict=True)):
            psi = float(scene.robot_poses[c.index, 2])
            theta[k] = math.remainder(math.atan2(v[1], v[0]) - psi, math.tau)
            speed[k] = math.hypot(v[0], v[1]) / first.top_speed_m_s
        return first.pilot.command_many(theta, speed, observations)

    def orca_velocities(self, scene, controllers, observations: np.ndarray) -> list[tuple]:
        """New world-frame velocities (m/s) of the robots of ``controllers``."""
        import pyrvo

        n = len(scene.robot_poses)
        sim = pyrvo.RVOSimulator(
            self.env.period_s,
            self.neighbor_m,
            self.max_neighbors,
            self.horizon_s,
            self.obstacle_horizon_s,
            float(scene.robot_radius_m[0]) + self.margin_m,
            self.top_speed_m_s,
        )
        for i in range(n):
            x, y, _ = scene.robot_poses[i]
            agent = sim.add_agent((float(x), float(y)))
            vx, vy, _ = scene.robot_velocities[i]
            sim.set_agent_velocity(agent, (float(vx), float(vy)))
            sim.set_agent_radius(agent, float(scene.robot_radius_m[i]) + self.margin_m)
            sim.set_agent_pref_velocity(agent, self._preferred(scene, i))
        for (x, y), (vx, vy), r in zip(
            scene.mover_positions, scene.mover_velocities, scene.mover_radius_m, strict=True
        ):
            agent = sim.add_agent((float(x), float(y)))
            sim.set_agent_radius(agent, float(r) + self.margin_m)
            sim.set_agent_velocity(agent, (float(vx), float(vy)))
            sim.set_agent_pref_velocity(agent, (float(vx), float(vy)))
        xmin, ymin, xmax, ymax = scene.bounds
        sim.add_obstacle([(xmin, ymin), (xmin, ymax), (xmax, ymax), (xmax, ymin)])  # inside free
        for c, obs in zip(controllers, observations, strict=True):
            for square in c._echoes(scene, obs):
                sim.add_obstacle(square)
        sim.process_obstacles()
        sim.do_step()
        return [sim.get_agent_velocity(c.index).to_tuple() for c in controllers]

    def _preferred(self, scene, i: int) -> tuple[float, float]:
        """Cruise speed straight at robot i's target; zero once parked."""
        if not scene.active[i]:
            return (0.0, 0.0)
        (x, y, _), (tx, ty) = scene.robot_poses[i], scene.targets[i]
        dx, dy = tx - x, ty - y
        distance = math.hypot(dx, dy)
        if distance == 0.0:
            return (0.0, 0.0)
        speed = self.cruise_speed * self.top_speed_m_s
        return (float(speed * dx / distance), float(speed * dy / distance))

    def _echoes(self, scene, obs: np.ndarray) -> list[list[tuple[float, float]]]:
        """A square of side ``echo_size_m`` (counter-clockwise) at every echo of this robot."""
        x, y, psi = scene.robot_poses[self.index]
        hull = float(scene.robot_radius_m[self.index])
        h = self.echo_m / 2
        squares = []
        for d, mount in zip(self.sonar(obs), self.mount_rad, strict=True):
            if d >= self.max_range:
                continue
            reach = hull + d + h  # the square's centre, half a side behind the surface
            ex, ey = x + reach * math.cos(psi + mount), y + reach * math.sin(psi + mount)
            squares.append([(ex - h, ey - h), (ex + h, ey - h), (ex + h, ey + h), (ex - h, ey + h)])
        return squares
