"""Read-only views of what is in the water, in the world frame: the public surface beyond the
robots' own sensors.

``SURParallelEnv.scene()`` returns a ``Scene``, the state now: robots, moving obstacles, each
robot's clearances and energy. ``SURParallelEnv.layout()`` returns a ``Layout``, what is fixed
for the episode: the tank, static obstacles, starts and targets, radii and the condition's own
facts (scenario, obstacle speed, sonar range and noise). They serve privileged baselines such as
ORCA (``agents/orca.py``), centralised critics, and the episode loop and tables of
``experiments/``, none of which reach into the pymunk world. Every array is a copy marked
read-only, so holding a view never changes, and is never changed by, the simulation.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from sandbox.physics.shapes import Circle
from sandbox.sensing import raycast


@dataclasses.dataclass(frozen=True)
class Scene:
    """Robots' and movers' state at ``time_s``; metres, m/s, rad and rad/s, world frame.

    ``robot_poses`` (n, 3) x, y, psi; ``robot_velocities`` (n, 3) vx, vy, r;
    ``robot_radius_m`` (n,) hull radii; ``targets`` (n, 2); ``active`` (n,) True while the
    robot's episode runs; ``clearance_m`` (n,) gap from each hull to the nearest surface;
    ``energy_j`` (n,) jets' work so far; ``mover_positions`` and ``mover_velocities`` (m, 2);
    ``mover_radius_m`` (m,); ``bounds`` the tank (xmin, ymin, xmax, ymax). The clearance apart:
    ``obstacle_clearance_m`` (n,) to the nearest static obstacle, mover or other robot (inf with
    none), ``wall_clearance_m`` (n,) to the nearest side of the tank.
    """

    time_s: float
    bounds: tuple[float, float, float, float]
    robot_poses: np.ndarray
    robot_velocities: np.ndarray
    robot_radius_m: np.ndarray
    targets: np.ndarray
    active: np.ndarray
    clearance_m: np.ndarray
    energy_j: np.ndarray
    mover_positions: np.ndarray
    mover_velocities: np.ndarray
    mover_radius_m: np.ndarray
    obstacle_clearance_m: np.ndarray
    wall_clearance_m: np.ndarray

    def __post_init__(self) -> None:
        _read_only(self)


@dataclasses.dataclass(frozen=True)
class Layout:
    """What stays fixed through an episode; metres and m/s, world frame.

    ``scenario`` its name; ``bounds`` the tank (xmin, ymin, xmax, ymax); ``circles`` (k, 3) the
    static discs' x, y, r; ``boxes`` (k, 4, 2) the static boxes' corners; ``starts`` and
    ``targets`` (n, 2); ``robot_radius_m`` the hull radius; ``mover_radius_m`` (m,);
    ``obstacle_speed_m_s`` the movers' speed as configured (0 without movers);
    ``sonar_range_m`` the sonar's max range; ``sonar_noise_std_m`` its range noise (1 sigma).
    """

    scenario: str
    bounds: tuple[float, float, float, float]
    circles: np.ndarray
    boxes: np.ndarray
    starts: np.ndarray
    targets: np.ndarray
    robot_radius_m: float
    mover_radius_m: np.ndarray
    obstacle_speed_m_s: float
    sonar_range_m: float
    sonar_noise_std_m: float

    def __post_init__(self) -> None:
        _read_only(self)

    @property
    def obstacles(self) -> int:
        """How many static obstacles (discs and boxes) the tank holds."""
        return len(self.circles) + len(self.boxes)


def _read_only(view) -> None:
    """Mark every array field of ``view`` read-only."""
    for value in vars(view).values():
        if isinstance(value, np.ndarray):
            value.flags.writeable = False


def snapshot(world, rig, targets: np.ndarray, active: np.ndarray) -> Scene:
    """The scene of ``world`` (a ``sandbox.physics.world.World``) now."""
    movers = world.mover_states()
    n = len(world.bodies)
    return Scene(
        time_s=world.time_s,
        bounds=tuple(map(float, world.spec.bounds)),
        robot_poses=world.poses.copy(),
        robot_velocities=world.velocities().copy(),
        robot_radius_m=np.full(n, world.robot.radius_m),
        targets=np.array(targets, dtype=float),
        active=np.array(active, dtype=bool),
        clearance_m=np.array(rig.clearance, dtype=float),
        energy_j=world.energy_j.copy(),
        mover_positions=movers[:, :2].copy(),
        mover_velocities=movers[:, 2:].copy(),
        mover_radius_m=np.array([m.radius_m for m in world.spec.movers], dtype=float),
        obstacle_clearance_m=raycast.clearance(
            world.poses[:, :2], world.robot.radius_m, world.circles, world.box_edges
        ),
        wall_clearance_m=wall_gaps(world.poses, world.spec.bounds, world.robot.radius_m),
    )


def wall_gaps(poses: np.ndarray, bounds, radius_m: float) -> np.ndarray:
    """Each robot's hull-to-wall gap (m): its distance to the nearest side of the tank."""
    xmin, ymin, xmax, ymax = bounds
    x, y = poses[:, 0], poses[:, 1]
    return np.minimum(np.minimum(x - xmin, xmax - x), np.minimum(y - ymin, ymax - y)) - radius_m


def layout(world, scenario: dict, sonar) -> Layout:
    """The layout of ``world`` (a ``sandbox.physics.world.World``) built from the scenario config
    ``scenario`` with the sonar ``sonar`` (``sandbox.params.SonarParams``)."""
    spec = world.spec
    circles = [(o.x, o.y, o.r) for o in spec.obstacles if isinstance(o, Circle)]
    boxes = [o.corners() for o in spec.obstacles if not isinstance(o, Circle)]
    speed = float(scenario.get("obstacle_speed") or 0.0) if spec.movers else 0.0
    return Layout(
        scenario=scenario["name"],
        bounds=tuple(float(b) for b in spec.bounds),
        circles=np.array(circles, dtype=float).reshape(-1, 3),
        boxes=np.array(boxes, dtype=float).reshape(-1, 4, 2),
        starts=np.array([r.start for r in spec.robots], dtype=float),
        targets=np.array([r.target for r in spec.robots], dtype=float),
        robot_radius_m=float(world.robot.radius_m),
        mover_radius_m=np.array([m.radius_m for m in spec.movers], dtype=float),
        obstacle_speed_m_s=speed,
        sonar_range_m=float(sonar.max_range_m),
        sonar_noise_std_m=float(sonar.noise_std_m),
    )
