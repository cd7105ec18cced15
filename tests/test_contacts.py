"""Rigid contacts: no tunnelling, one record per touch, and clearance on hand-made layouts."""

import math

import pytest

from sandbox.params import robot_params
from sandbox.physics.motion import make_script
from sandbox.physics.shapes import Circle, Rect
from sandbox.physics.world import MoverSpec, RobotSpec, WorldSpec
from tests.helpers.worlds import lone_robot, sensed

P = robot_params()
R = P.radius_m
TANK = (0.0, 0.0, 2.5, 2.0)


def test_full_thrust_into_a_wall_never_passes_and_penetrates_under_5_mm():
    world = lone_robot(bounds=TANK, start=(1.5, 1.0))
    deepest = 0.0
    for _ in range(300):
        world.step([P.max_surge_n], [0.0])
        deepest = max(deepest, world.poses[0, 0] + R - 2.5)
    assert deepest < 0.005
    assert [c.other for c in world.contacts] == ["wall"]  # one touch, counted once


def test_full_thrust_into_an_obstacle_never_passes_it():
    for ob in (Circle(1.5, 1.0, 0.1), Rect(1.5, 1.0, 0.05, 0.3, 0.0)):
        world = lone_robot(bounds=TANK, start=(0.5, 1.0), obstacles=[ob])
        for _ in range(300):
            world.step([P.max_surge_n], [0.0])
            assert world.clearance[0] > -0.005
        assert world.poses[0, 0] < 1.5
        assert len(world.contacts) == 1 and world.contacts[0].other == "obstacle"
        assert world.contacts[0].impact_speed_m_s == pytest.approx(P.top_speed_m_s, rel=0.05)


def test_a_fast_moving_obstacle_pushes_the_robot_instead_of_passing_through():
    speed = 3 * P.top_speed_m_s
    mover = MoverSpec(
        (2.2, 1.0), make_script("line", speed, heading_deg=180, at_wall="stop"), 0.155
    )
    world = lone_robot(bounds=TANK, start=(1.2, 1.0), movers=(mover,))
    for _ in range(40):
        world.step([0.0], [0.0])
        gap = abs(world.mover_states()[0, 0] - world.poses[0, 0]) - 2 * R
        assert gap > -0.005
    assert world.mover_states()[0, 0] > world.poses[0, 0]  # still on its own side
    assert world.poses[0, 0] < 1.2 - 0.1  # pushed
    assert world.contacts[0].other == "mover"
    assert world.contacts[0].impact_speed_m_s == pytest.approx(speed, rel=0.05)


def test_each_new_touch_is_one_more_contact():
    world = lone_robot(bounds=TANK, start=(1.5, 1.0))
    for _ in range(3):
        for _ in range(150):
            world.step([P.max_surge_n], [0.0])
        for _ in range(60):
            world.step([-P.max_surge_n], [0.0])
    assert len(world.contacts) == 3


def test_robot_robot_contact_is_recorded_for_both():
    spec = WorldSpec(
        TANK, [RobotSpec((0.8, 1.0), 0.0, (2, 1)), RobotSpec((1.7, 1.0), math.pi, (0, 1))]
    )
    world = sensed(spec, P)
    for _ in range(60):
        world.step([P.max_surge_n] * 2, [0.0, 0.0])
    assert sorted((c.robot, c.other, c.other_index) for c in world.contacts) == [
        (0, "robot", 1),
        (1, "robot", 0),
    ]


def test_clearance_is_the_gap_to_the_nearest_surface():
    obstacles = [Circle(1.5, 1.0, 0.1), Rect(1.0, 0.35, 0.2, 0.05, 0.0)]
    world = lone_robot(bounds=TANK, start=(1.0, 1.0), obstacles=obstacles)
    assert world.clearance[0] == pytest.approx(0.5 - 0.1 - R)  # circle: 0.245 m
    world = lone_robot(bounds=TANK, start=(1.0, 0.75), obstacles=obstacles)
    assert world.clearance[0] == pytest.approx(0.75 - 0.4 - R)  # box top face: 0.195 m
    world = lone_robot(bounds=TANK, start=(0.3, 1.0), obstacles=obstacles)
    assert world.clearance[0] == pytest.approx(0.3 - R)  # left wall


def test_a_ctrl_c_during_a_contact_callback_is_raised_when_the_step_ends(capfd):
    # pymunk runs the contact callback inside its C step, where an exception is printed and
    # dropped: the world must hold a Ctrl-C caught there and raise it after the step.
    class Interrupting(list):
        def append(self, contact):
            raise KeyboardInterrupt

    world = lone_robot(bounds=TANK, start=(2.2, 1.0))
    world.world.contacts = Interrupting()
    with pytest.raises(KeyboardInterrupt):
        for _ in range(100):  # into the wall, 0.145 m away
            world.step([P.max_surge_n], [0.0])
    assert "Exception ignored" not in capfd.readouterr().err
    world.world.contacts = []
    world.step([0.0], [0.0])  # the interrupt is not raised twice
