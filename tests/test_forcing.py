"""The batched forcing against the Python reference, bit for bit, and pymunk.batch's I/O.

On a pymunk without ``pymunk.batch.get_body_layout`` (before 7.4) the batched path does not
exist: its tests are skipped, and the fallback to the Python path is tested instead.
"""

from importlib import metadata

import numpy as np
import pymunk
import pytest

from benchmarks.world_step import build
from sandbox.params import robot_params
from sandbox.physics import bodies, hydro
from sandbox.physics.bodies import BodyStates
from tests.helpers.worlds import Sensed

needs_batch = pytest.mark.skipif(
    not bodies.AVAILABLE, reason=f"pymunk {pymunk.version} has no pymunk.batch.get_body_layout"
)


@pytest.mark.parametrize(
    "overrides, current, varying",
    [
        ({}, (0.0, 0.0), False),
        ({}, (0.03, -0.02), False),
        (
            {"quadratic_damping_ns2_per_m2": 40.0, "quadratic_yaw_damping_nms2": 0.5},
            (0.01, 0.02),
            0,
        ),
        ({}, (0.03, -0.02), True),  # water that accelerates and turns, robot by robot
        ({"quadratic_damping_ns2_per_m2": 40.0, "quadratic_yaw_damping_nms2": 0.5}, (0, 0), True),
    ],
)
def test_kernel_gives_the_reference_forcing_to_the_last_bit(overrides, current, varying):
    model = hydro.Hydrodynamics(robot_params(**overrides), 0.02)
    rng = np.random.default_rng(3)
    n = 200
    states = np.column_stack(
        [
            rng.uniform(-3, 3, n),  # x
            rng.uniform(-3, 3, n),  # y
            rng.uniform(-10, 10, n),  # psi, unwrapped as pymunk keeps it
            rng.normal(0, 0.1, n),  # vx
            rng.normal(0, 0.1, n),  # vy
            rng.normal(0, 1.0, n),  # r
        ]
    )
    water = np.zeros((n, hydro.WATER))
    water[:, hydro.UX], water[:, hydro.UY] = current
    if varying:
        water += rng.normal(0, 0.02, (n, hydro.WATER))
    surge, yaw = rng.uniform(-1, 1, n), rng.uniform(-0.8, 0.8, n)
    out, energy = np.zeros((n, 3)), np.zeros(n)
    columns = np.arange(6)  # these records are already in COL_* order
    elapsed = 0.06 if varying else 0.0  # the water as sampled 3 sub-steps ago
    hydro.forcing_all(states, columns, surge, yaw, model.constants, water, elapsed, out, energy)
    xmax, nmax = model.constants[hydro.MAX_X], model.constants[hydro.MAX_N]
    assert (abs(surge) > xmax).any() and (abs(yaw) > nmax).any()  # some commands saturate
    for i in range(n):
        _, _, psi, vx, vy, r = states[i]
        jets = min(max(surge[i], -xmax), xmax), min(max(yaw[i], -nmax), nmax)
        fx, fy, torque, power = model.forcing(vx, vy, psi, r, *jets, water[i].tolist(), elapsed)
        assert (out[i, 0], out[i, 1], out[i, 2]) == (fx, fy, torque)
        assert energy[i] == power * model.dt


@needs_batch
@pytest.mark.parametrize("n_robots, n_obstacles", [(1, 30), (4, 30), (16, 0), (9, 200)])
def test_batched_world_follows_the_python_world_bit_for_bit(n_robots, n_obstacles):
    # Robots that circle among obstacles and touch each other: contacts act on top of the
    # forcing, so any difference in one bit would grow over the 200 steps.
    worlds = [Sensed(*build(n_robots, n_obstacles, forcing)) for forcing in ("batched", "python")]
    rng = np.random.default_rng(1)
    robot = worlds[0].robot
    for _ in range(200):
        surge = rng.uniform(-0.5, 1.0, n_robots) * robot.max_surge_n
        yaw = rng.uniform(-1.0, 1.0, n_robots) * robot.max_yaw_nm
        for world in worlds:
            world.step(surge, yaw)
    batched, python = worlds
    assert batched.contacts  # the test exercised contacts
    np.testing.assert_array_equal(batched.robot_states, python.robot_states)
    np.testing.assert_array_equal(batched.energy_j, python.energy_j)
    np.testing.assert_array_equal(batched.readings, python.readings)
    np.testing.assert_array_equal(batched.clearance, python.clearance)
    assert batched.contacts == python.contacts


def test_batched_is_the_default_and_bad_values_are_refused():
    assert build(1, 0)[0].forcing == ("batched" if bodies.AVAILABLE else "python")
    with pytest.raises(ValueError, match="forcing='auto' must be one of"):
        build(1, 0, forcing="auto")


def test_a_wrong_number_of_commands_is_refused():
    world = Sensed(*build(4, 0))
    with pytest.raises(ValueError, match="need 4 surge and yaw commands"):
        world.step([0.1] * 3, [0.0] * 3)


@needs_batch
def test_body_states_read_and_write_what_pymunk_holds():
    space = pymunk.Space()
    bodies = []
    for k in range(3):
        body = pymunk.Body(1.0 + k, 0.5)
        body.position, body.angle = (k, 2.0 * k), 0.3 * k
        body.velocity, body.angular_velocity = (0.1 * k, -0.2), 1.5 - k
        space.add(body, pymunk.Circle(body, 0.1))
        bodies.append(body)
    mover = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
    mover.velocity = (0.4, 0.0)
    space.add(mover, pymunk.Circle(mover, 0.1))
    space.add(pymunk.Segment(space.static_body, (-5, -5), (5, -5), 0.0))
    states = BodyStates(space, [*bodies, mover])
    records = states.read()
    cols = states.columns[[hydro.COL_X, hydro.COL_Y, hydro.COL_PSI]]
    vcols = states.columns[[hydro.COL_VX, hydro.COL_VY, hydro.COL_R]]
    for body, row in zip([*bodies, mover], records, strict=False):
        assert tuple(row[cols]) == (*body.position, body.angle)
        assert tuple(row[vcols]) == (*body.velocity, body.angular_velocity)
    states.forces[:3] = [[1.0, -2.0, 0.5], [0.0, 3.0, -1.0], [4.0, 4.0, 4.0]]
    states.write_forces()
    for body, (fx, fy, torque) in zip(bodies, states.forces, strict=False):
        assert tuple(body.force) == (fx, fy) and body.torque == torque
    states.step(0.01)  # the forces act: a = F / m over the step
    assert bodies[0].velocity.x == pytest.approx(1.0 / 1.0 * 0.01)
    assert bodies[1].velocity.y == pytest.approx(-0.2 + 3.0 / 2.0 * 0.01)
    assert tuple(mover.velocity) == (0.4, 0.0)  # kinematic: zero force, and none would act


@needs_batch
def test_body_states_step_is_space_step_and_leaves_pymunks_queues_to_it():
    def world() -> tuple[pymunk.Space, pymunk.Body, BodyStates]:
        space = pymunk.Space()
        ball, wall = pymunk.Body(1.0, 0.1), pymunk.Segment(space.static_body, (1, -1), (1, 1), 0)
        ball.velocity = (2.0, 0.3)
        space.add(ball, pymunk.Circle(ball, 0.2), wall)
        return space, ball, BodyStates(space, [ball])

    (space, ball, states), (twin_space, twin, _) = world(), world()
    for _ in range(50):  # the ball hits the wall and bounces off it
        states.step(0.01)
        twin_space.step(0.01)
    assert ball.velocity.x < 0 and tuple(ball.position) == tuple(twin.position)
    assert tuple(ball.velocity) == tuple(twin.velocity)
    bad = pymunk.Body(0.0, 1.0)  # a dynamic body without mass, which Space.step checks
    space.add(bad, pymunk.Circle(bad, 0.1))
    with pytest.raises(AssertionError, match="Dynamic bodies must have a mass > 0"):
        states.step(0.01)
    with pytest.raises(RuntimeError, match="holds 2 bodies, BodyStates was built for 1"):
        states.read()  # its arrays are sized for one body: Chipmunk would write past them


@needs_batch
@pytest.mark.parametrize("fast", [True, False])
def test_what_a_contact_callback_changes_is_done_as_space_step_does_it(fast):
    space = pymunk.Space()
    ball = pymunk.Body(1.0, 0.1)
    ball.velocity = (2.0, 0.0)
    shape = pymunk.Circle(ball, 0.2)
    shape.collision_type = 1
    space.add(ball, shape, pymunk.Segment(space.static_body, (1, -1), (1, 1), 0))
    states, ran, taken = BodyStates(space, [ball]), [], []

    def begin(arbiter, space, data):
        space.remove(shape)  # deferred: Chipmunk aborts on a removal inside its step
        space.add_post_step_callback(lambda space, key: ran.append(len(taken)), "after")

    space.on_collision(1, None, begin=begin)
    step_once = states.step if fast else space.step
    while not ran and len(taken) < 60:
        step_once(0.01)
        taken.append(0.01)
    assert ran == [len(taken) - 1] and shape not in space.shapes  # in the step of the contact
    step_once(0.01)
    assert not space._removed_shapes  # released by the next step, as Space.step does


@needs_batch
def test_body_states_refuse_a_space_whose_order_they_cannot_rely_on():
    space = pymunk.Space()
    a, b = pymunk.Body(1, 1), pymunk.Body(1, 1)
    space.add(a, pymunk.Circle(a, 0.1), b, pymunk.Circle(b, 0.1))
    with pytest.raises(RuntimeError, match="changed its body order"):
        BodyStates(space, [b, a])


def test_batched_forcing_runs_on_the_pymunk_versions_it_was_checked_with():
    version = tuple(int(v) for v in metadata.version("pymunk").split(".")[:2])
    assert (7, 1) <= version < (7, 5)  # as pyproject.toml pins it
    assert (version >= (7, 4)) == bodies.AVAILABLE


@pytest.mark.skipif(bodies.AVAILABLE, reason="this pymunk has pymunk.batch.get_body_layout")
def test_without_the_batch_api_batched_forcing_falls_back_to_the_python_path():
    with pytest.warns(UserWarning, match="runs the Python path"):
        world = Sensed(*build(4, 30))
    assert world.forcing == "python"
    world.step([0.1] * 4, [0.0] * 4)
    assert world.time_s > 0


def test_env_forcing_is_selectable_and_gives_the_same_episode():
    import sandbox
    from sandbox.config.rules import ConfigError

    runs = []
    for forcing in ("batched", "python"):
        env = sandbox.parallel_env(scenario="multi", robots=4, forcing=forcing, max_time_s=3.0)
        assert env.world.forcing == (forcing if bodies.AVAILABLE else "python")
        obs, _ = env.reset(seed=5)
        trace = [np.stack(list(obs.values()))]
        while env.agents:
            obs, *_ = env.step({a: np.array([1.0, 0.3], np.float32) for a in env.agents})
            trace.append(np.stack(list(obs.values())))
        runs.append(np.concatenate(trace))
    np.testing.assert_array_equal(*runs)
    with pytest.raises(ConfigError, match="forcing='gpu' must be one of"):
        sandbox.parallel_env(scenario="multi", forcing="gpu")
