"""A read-only snapshot of what is in the water: robots and moving obstacles, in the world frame.

``SURParallelEnv.scene()`` returns one. It is the public surface for code that may see more than
a robot's own sensors: privileged baselines such as ORCA (``agents/orca.py``), centralised
critics, and analyses that must not reach into the pymunk world. Every array is a copy marked
read-only, so holding a snapshot never changes, and is never changed by, the simulation.
"""

from __future__ import annotations

import dataclasses

import numpy as np


@dataclasses.dataclass(frozen=True)
class Scene:
    """Robots' and movers' state at ``time_s``; metres, m/s, rad and rad/s, world frame.

    ``robot_poses`` (n, 3) x, y, psi; ``robot_velocities`` (n, 3) vx, vy, r;
    ``robot_radius_m`` (n,) hull radii; ``targets`` (n, 2); ``active`` (n,) True while the
    robot's episode runs; ``clearance_m`` (n,) gap from each hull to the nearest surface;
    ``energy_j`` (n,) jets' work so far; ``mover_positions`` and ``mover_velocities`` (m, 2);
    ``mover_radius_m`` (m,); ``bounds`` the tank (xmin, ymin, xmax, ymax).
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

    def __post_init__(self) -> None:
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if isinstance(value, np.ndarray):
                value.flags.writeable = False


def snapshot(world, targets: np.ndarray, active: np.ndarray) -> Scene:
    """The scene of ``world`` (a ``sandbox.world.World``) now."""
    movers = world.mover_states()
    n = len(world.bodies)
    return Scene(
        time_s=world.time_s,
        bounds=tuple(float(b) for b in world.spec.bounds),
        robot_poses=world.poses.copy(),
        robot_velocities=world.velocities().copy(),
        robot_radius_m=np.full(n, world.robot.radius_m),
        targets=np.array(targets, dtype=float),
        active=np.array(active, dtype=bool),
        clearance_m=np.array(world.clearance, dtype=float),
        energy_j=world.energy_j.copy(),
        mover_positions=movers[:, :2].copy(),
        mover_velocities=movers[:, 2:].copy(),
        mover_radius_m=np.array([m.radius_m for m in world.spec.movers], dtype=float),
    )
