"""The physical world: a pymunk space with a tank, SUR robots, static and moving obstacles.

One call to ``World.step`` advances one control period (0.1 s, the sonar interval, by default)
in ``substeps`` physics steps. In each sub-step every robot gets the force and torque that
integrate its hydrodynamics exactly (``sandbox.physics.hydro``), moving obstacles follow their
scripts as kinematic bodies, and pymunk resolves the rigid contacts. The world holds what the
sensors read (poses, velocities, the circles and segments of every surface) but senses nothing
itself: the robots' sensors (``sandbox.sensing.rig``) read it after each period.

``forcing="batched"`` (the default) reads every body's state in one call, computes all
robots' forces in one kernel, writes them back in one call and steps Chipmunk, each straight
through pymunk's C layer (``sandbox.physics.bodies``), so its cost per sub-step hardly grows
with the number of robots. ``"python"`` does the same robot by robot through pymunk's Python API:
the reference the tests compare against. Both give the same bits. A pymunk older than 7.4 has no
``pymunk.batch.get_body_layout``; there ``"batched"`` runs the Python path (``forcing`` then
reads ``"python"``), with a warning once.
"""

from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Sequence
from importlib import metadata

import numpy as np
import pymunk

from sandbox.params import RobotParams
from sandbox.physics import bodies, currents
from sandbox.physics.currents import Current
from sandbox.physics.hydro import (
    COL_PSI,
    COL_R,
    COL_VX,
    COL_VY,
    COL_X,
    COL_Y,
    WATER,
    Hydrodynamics,
    forcing_all,
)
from sandbox.physics.motion import Script
from sandbox.physics.shapes import Circle, Obstacle, Rect

ROBOT, WALL, OBSTACLE, MOVER = 1, 2, 3, 4
KIND = {ROBOT: "robot", WALL: "wall", OBSTACLE: "obstacle", MOVER: "mover"}
FORCING = ("batched", "python")
STATE_COLUMNS = [COL_X, COL_Y, COL_PSI, COL_VX, COL_VY, COL_R]  # robot_states' order
# The property setters themselves: pymunk's own __setattr__ wrapper costs as much as the
# physics sub-step in the hot loop, and only serves type checkers.
_set_force = pymunk.Body.force.fset
_set_torque = pymunk.Body.torque.fset


@dataclasses.dataclass(frozen=True)
class RobotSpec:
    """Where a robot starts (m, rad) and where it must go (m)."""

    start: tuple[float, float]
    heading_rad: float
    target: tuple[float, float]


@dataclasses.dataclass
class MoverSpec:
    """A moving obstacle: a disc of ``radius_m`` following ``script``, carried by the water
    besides when it ``drift``s."""

    start: tuple[float, float]
    script: Script
    radius_m: float
    drift: bool = False


@dataclasses.dataclass
class WorldSpec:
    """Everything a scenario lays out; bounds are (xmin, ymin, xmax, ymax) in metres."""

    bounds: tuple[float, float, float, float]
    robots: Sequence[RobotSpec]
    obstacles: Sequence[Obstacle] = ()
    movers: Sequence[MoverSpec] = ()
    current_m_s: tuple[float, float] = (0.0, 0.0)  # uniform water current, world frame
    current: Current | None = None  # a current that varies (sandbox.physics.currents), if any


@dataclasses.dataclass(frozen=True)
class Contact:
    """A touch that began: when, which robot, what it hit, and the normal closing speed."""

    time_s: float
    robot: int
    other: str  # "wall" | "obstacle" | "mover" | "robot"
    other_index: int
    impact_speed_m_s: float


class World:
    """The tank and everything in it; advance it with ``step``."""

    def __init__(
        self,
        spec: WorldSpec,
        robot: RobotParams,
        control_period_s: float = 0.1,
        substeps: int = 5,
        collision_slop_m: float = 0.001,
        solver_iterations: int = 20,
        forcing: str = "batched",
    ):
        if forcing not in FORCING:
            raise ValueError(f"forcing={forcing!r} must be one of {FORCING}")
        if forcing == "batched" and not bodies.AVAILABLE:
            warnings.warn(
                f"pymunk {metadata.version('pymunk')} has no pymunk.batch.get_body_layout (7.4+): "
                "forcing='batched' runs the Python path, with the same results, slower",
                stacklevel=2,
            )
            forcing = "python"
        self.forcing = forcing
        self.spec = spec
        self.robot = robot
        self.period = control_period_s
        self.substeps = substeps
        self.dt = control_period_s / substeps
        self._ticks = 0  # sub-steps taken; time is derived from it so it never drifts
        self.hydro = Hydrodynamics(robot, self.dt)
        self.current = spec.current or currents.uniform(spec.current_m_s, spec.bounds)
        self._varying = not self.current.steady_uniform
        # The water at each robot's centre now, sampled after every control period (once, for
        # water that moves the same everywhere at all times): what the next period's forcing
        # starts from, the DVL reads and the infos report.
        self.water = np.zeros((len(spec.robots), WATER))
        if not self._varying:
            rows, grid = self.current.rows, self.current.grid
            currents.flow_all(rows, *grid, np.zeros((len(spec.robots), 2)), 0.0, self.water)
        self._drifting = [j for j, m in enumerate(spec.movers) if m.drift]
        self.space = pymunk.Space()
        # A world in metres (defaults as in conf/env/default.yaml): 1 mm of allowed overlap, not
        # pymunk's 10 cm default.
        self.space.collision_slop = collision_slop_m
        self.space.iterations = solver_iterations
        self._labels: dict[pymunk.Shape, tuple[int, int]] = {}
        walls = self._add_tank(spec.bounds)
        edges = self._add_obstacles(spec.obstacles)
        self.box_edges = np.array(edges, dtype=float).reshape(-1, 4)  # boxes' edges, no walls
        self.bodies = [self._add_robot(i, r) for i, r in enumerate(spec.robots)]
        self.movers = [self._add_mover(j, m) for j, m in enumerate(spec.movers)]
        self._scripts = [m.script for m in spec.movers]
        self._mover_radii = [m.radius_m for m in spec.movers]
        self.segments = np.array(walls + edges, dtype=float).reshape(-1, 4)
        static = [(o.x, o.y, o.r, -1.0) for o in spec.obstacles if isinstance(o, Circle)]
        self._n_static = len(static)
        mover_rows = [(*m.start, m.radius_m, -1.0) for m in spec.movers]
        robot_rows = [(*r.start, robot.radius_m, float(i)) for i, r in enumerate(spec.robots)]
        self.circles = np.array(static + mover_rows + robot_rows, dtype=float).reshape(-1, 4)
        self.contacts: list[Contact] = []
        self._interrupted = False
        self.energy_j = np.zeros(len(self.bodies))
        self.space.on_collision(ROBOT, None, begin=self._on_begin)
        if forcing == "batched":
            self._states = bodies.BodyStates(self.space, self.bodies + self.movers)
            self._columns = self._states.columns[STATE_COLUMNS]
        self._sync()

    # -- construction ---------------------------------------------------------------------
    def _add_tank(self, bounds) -> list[tuple[float, float, float, float]]:
        xmin, ymin, xmax, ymax = bounds
        corners = [(xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax)]
        walls = [(*corners[i], *corners[(i + 1) % 4]) for i in range(4)]
        for k, (ax, ay, bx, by) in enumerate(walls):
            self._static(pymunk.Segment(self.space.static_body, (ax, ay), (bx, by), 0.0), WALL, k)
        return walls

    def _add_obstacles(self, obstacles) -> list[tuple[float, float, float, float]]:
        segments = []
        for k, ob in enumerate(obstacles):
            if isinstance(ob, Circle):
                shape = pymunk.Circle(self.space.static_body, ob.r, (ob.x, ob.y))
            elif isinstance(ob, Rect):
                shape = pymunk.Poly(self.space.static_body, ob.corners())
                segments += ob.segments()
            else:
                raise TypeError(f"unknown obstacle {ob!r}")
            self._static(shape, OBSTACLE, k)
        return segments

    def _static(self, shape: pymunk.Shape, kind: int, index: int) -> None:
        shape.friction, shape.elasticity = self.robot.friction, self.robot.elasticity
        shape.collision_type = kind
        self._labels[shape] = (kind, index)
        self.space.add(shape)

    def _add_robot(self, index: int, spec: RobotSpec) -> pymunk.Body:
        p = self.robot
        body = pymunk.Body(p.surge_mass_kg, p.yaw_inertia_kgm2)
        body.position = spec.start
        body.angle = spec.heading_rad
        shape = pymunk.Circle(body, p.radius_m)
        shape.friction, shape.elasticity = p.friction, p.elasticity
        shape.collision_type = ROBOT
        self._labels[shape] = (ROBOT, index)
        self.space.add(body, shape)
        return body

    def _add_mover(self, index: int, spec: MoverSpec) -> pymunk.Body:
        body = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        body.position = spec.start
        shape = pymunk.Circle(body, spec.radius_m)
        shape.friction, shape.elasticity = self.robot.friction, self.robot.elasticity
        shape.collision_type = MOVER
        self._labels[shape] = (MOVER, index)
        self.space.add(body, shape)
        return body

    # -- contacts ---------------------------------------------------------------------------
    def _on_begin(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data) -> None:
        # pymunk calls this wildcard handler once per robot shape in the pair, with that robot
        # first: a robot-robot touch therefore yields one record for each of the two robots.
        # It runs inside pymunk's C step, which no exception can cross: a Ctrl-C arriving here
        # would be printed and lost, so it is held and raised when the control step ends.
        try:
            a, b = arbiter.shapes
            (_, robot), (kind, other) = self._labels[a], self._labels[b]
            closing = abs((a.body.velocity - b.body.velocity).dot(arbiter.normal))
            self.contacts.append(Contact(self.time_s, robot, KIND[kind], other, closing))
        except KeyboardInterrupt:
            self._interrupted = True

    # -- stepping ---------------------------------------------------------------------------
    def step(self, surge_n: Sequence[float], yaw_nm: Sequence[float]) -> None:
        """Advance one control period with each robot's jet command (saturated at its limits)."""
        n = len(self.bodies)
        if len(surge_n) != n or len(yaw_nm) != n:
            raise ValueError(f"need {n} surge and yaw commands, got {len(surge_n)}, {len(yaw_nm)}")
        if self.forcing == "batched":  # the kernel saturates them as below
            run = self._run_batched
            surge, yaw = np.asarray(surge_n, dtype=float), np.asarray(yaw_nm, dtype=float)
        else:
            run = self._run_python
            xmax, nmax = self.robot.max_surge_n, self.robot.max_yaw_nm
            surge = [min(max(float(x), -xmax), xmax) for x in surge_n]
            yaw = [min(max(float(n), -nmax), nmax) for n in yaw_nm]
        for body, script, r in zip(self.movers, self._scripts, self._mover_radii, strict=True):
            x, y = body.position
            body.velocity = script.velocity(self.time_s, x, y, r, self.spec.bounds, self.period)
        self._drift_movers()
        run(surge, yaw)
        self._sync()
        if self._interrupted:  # a Ctrl-C that landed in a contact callback (_on_begin)
            self._interrupted = False
            raise KeyboardInterrupt

    def _drift_movers(self) -> None:
        """Add the water's velocity at their centres to the movers that drift."""
        if not self._drifting:
            return
        points = np.array([tuple(self.movers[j].position) for j in self._drifting])
        here = np.zeros((len(points), WATER))
        currents.flow_all(self.current.rows, *self.current.grid, points, self.time_s, here)
        for j, (ux, uy, *_) in zip(self._drifting, here.tolist(), strict=True):
            vx, vy = self.movers[j].velocity
            self.movers[j].velocity = (vx + ux, vy + uy)

    def _run_batched(self, surge: np.ndarray, yaw: np.ndarray) -> None:
        """The physics sub-steps, every robot's forcing in one kernel call each."""
        s, k, energy, dt, water = (
            self._states,
            self.hydro.constants,
            self.energy_j,
            self.dt,
            self.water,
        )
        for j in range(self.substeps):
            forcing_all(s.read(), s.columns, surge, yaw, k, water, j * dt, s.forces, energy)
            s.write_forces()
            self._ticks += 1
            s.step(dt)

    def _run_python(self, surge: list[float], yaw: list[float]) -> None:
        """The physics sub-steps, robot by robot (the reference)."""
        forcing, dt, energy = self.hydro.forcing, self.dt, self.energy_j
        water = self.water.tolist()
        for j in range(self.substeps):
            for i, body in enumerate(self.bodies):
                vx, vy = body.velocity
                fx, fy, torque, power = forcing(
                    vx, vy, body.angle, body.angular_velocity, surge[i], yaw[i], water[i], j * dt
                )
                _set_force(body, (fx, fy))
                _set_torque(body, torque)
                energy[i] += power * dt
            self._ticks += 1
            self.space.step(dt)

    def _read_states(self) -> tuple[np.ndarray, np.ndarray]:
        """Robots' (x, y, psi, vx, vy, r), (n, 6), and movers' (x, y), (m, 2): in one batched
        read, or body by body through pymunk's properties on the Python path (the reference)."""
        n, m = len(self.bodies), len(self.movers)
        if self.forcing == "batched":
            states = self._states.read()[: n + m, self._columns]
            return states[:n], states[n:, :2]
        rows = [(*b.position, b.angle, *b.velocity, b.angular_velocity) for b in self.bodies]
        movers = [tuple(b.position) for b in self.movers]
        return np.array(rows).reshape(n, 6), np.array(movers).reshape(m, 2)

    def _sync(self) -> None:
        """Refresh the state arrays and the surfaces' positions after a change of state."""
        self.robot_states, movers = self._read_states()  # robot_states: x, y, psi, vx, vy, r
        self.poses = self.robot_states[:, :3]
        m0, m = self._n_static, len(self.movers)
        self.circles[m0 : m0 + m, :2] = movers
        self.circles[m0 + m :, :2] = self.poses[:, :2]
        if self._varying:
            rows, grid = self.current.rows, self.current.grid
            currents.flow_all(rows, *grid, self.poses, self.time_s, self.water)

    # -- views ------------------------------------------------------------------------------
    @property
    def time_s(self) -> float:
        """Simulated time since the start (s)."""
        return self._ticks * self.dt

    def velocities(self) -> np.ndarray:
        """World-frame velocities (vx, vy, r) of every robot, (n_robots, 3)."""
        return self.robot_states[:, 3:]

    def body_velocities(self) -> np.ndarray:
        """Body-frame velocities over ground (u surge, v sway, r yaw rate), (n_robots, 3)."""
        w = self.velocities()
        c, s = np.cos(self.poses[:, 2]), np.sin(self.poses[:, 2])
        return np.stack([c * w[:, 0] + s * w[:, 1], -s * w[:, 0] + c * w[:, 1], w[:, 2]], axis=1)

    def mover_states(self) -> np.ndarray:
        """Moving obstacles' (x, y, vx, vy), (n_movers, 4)."""
        return np.array([(*b.position, *b.velocity) for b in self.movers]).reshape(-1, 4)
