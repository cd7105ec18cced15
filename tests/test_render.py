"""Headless rendering of a world and saving episodes as animations."""

import os

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

import imageio.v3 as iio
import numpy as np
import pytest

from sandbox.drawing import render
from sandbox.drawing.record import record, save_animation
from sandbox.drawing.render import Renderer
from sandbox.params import robot_params
from sandbox.physics.motion import make_script
from sandbox.physics.shapes import Circle, Rect
from sandbox.physics.world import MoverSpec, RobotSpec, WorldSpec
from tests.helpers.worlds import Sensed, sensed

W, H = 640, 512


PILLAR, BOX = Circle(1.5, 1.0, 0.1), Rect(1.0, 0.4, 0.1, 0.05, 0.3)
ONE_ROBOT = (RobotSpec((0.5, 1.0), 0.0, (2.0, 1.0)),)
MOVER = MoverSpec((2.2, 0.5), make_script("line", 0.2, heading_deg=180), 0.155)


def tank(robots=ONE_ROBOT, obstacles=(PILLAR, BOX), movers=(MOVER,)) -> Sensed:
    """A 2.5 x 2 m tank, by default with one robot, a pillar, a tilted box and a mover."""
    return sensed(WorldSpec((0, 0, 2.5, 2.0), robots, obstacles, movers))


def draw(renderer: Renderer, world: Sensed, **options) -> np.ndarray:
    """``renderer``'s frame of ``world`` and its robots' sonar."""
    return renderer.frame(world.world, world.rig, **options)


def colour_mask(frame: np.ndarray, colour) -> np.ndarray:
    return np.all(frame == np.array(colour, dtype=np.uint8), axis=-1)


def to_screen(frame: np.ndarray, world: Sensed):
    """Where world points fall in ``frame``, found from the drawn walls, and pixels per metre."""
    rows, cols = np.nonzero(colour_mask(frame, render.WALL))
    left, right = cols.min() + render.WALL_PX, cols.max() + 1 - render.WALL_PX
    top, bottom = rows.min() + render.WALL_PX, rows.max() + 1 - render.WALL_PX
    xmin, ymin, xmax, ymax = world.spec.bounds
    scale = (right - left) / (xmax - xmin)
    assert (bottom - top) / (ymax - ymin) == pytest.approx(scale, rel=0.01)

    def px(xy: np.ndarray) -> np.ndarray:
        return np.array([left + (xy[0] - xmin) * scale, top + (ymax - xy[1]) * scale])

    return px, scale


def test_frame_has_the_configured_size_and_dtype():
    frame = draw(Renderer(width_px=320, height_px=200), tank())
    assert frame.shape == (200, 320, 3)
    assert frame.dtype == np.uint8


def test_frame_shows_water_walls_obstacles_and_robot():
    frame = draw(Renderer(W, H), tank())
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 20
    for colour in (render.WATER, render.WALL, render.OBSTACLE, render.MOVER, render.PALETTE[0]):
        assert colour_mask(frame, colour).sum() > 50, colour


def test_tank_keeps_its_aspect_ratio_in_a_wide_frame():
    frame = draw(Renderer(width_px=800, height_px=300), tank())
    rows, cols = np.nonzero(colour_mask(frame, render.WALL))
    width, height = cols.max() - cols.min(), rows.max() - rows.min()
    assert width / height == pytest.approx(2.5 / 2.0, rel=0.03)


def test_frame_changes_only_near_the_robot_when_it_moves():
    world = tank(obstacles=(), movers=())
    renderer = Renderer(W, H)
    before = draw(renderer, world)
    px, scale = to_screen(before, world)
    old = px(world.poses[0])
    for _ in range(30):
        world.step([robot_params().max_surge_n], [0.0])
    after = draw(renderer, world, caption="")
    new = px(world.poses[0])
    assert np.linalg.norm(new - old) > 10  # it moved visibly
    changed = np.any(before != after, axis=-1)
    changed[: render.HEADER_PX] = False  # the time line changes too
    rows, cols = np.nonzero(changed)
    assert len(rows) > 100
    # Every changed pixel lies within hull plus beam reach of the old or new centre.
    reach = (world.robot.radius_m + world.sonar.params.max_range_m) * scale + render.ECHO_DOT_PX
    points = np.stack([cols, rows], axis=1)
    near = np.minimum(np.linalg.norm(points - old, axis=1), np.linalg.norm(points - new, axis=1))
    assert near.max() < reach
    x, y = np.round(new).astype(int)
    assert tuple(after[y - 5, x]) == render.PALETTE[0]  # the hull is at its new centre


def test_world_y_points_up_on_the_screen():
    world = tank(robots=[RobotSpec((0.4, 1.6), 0.0, (2.0, 0.4))], obstacles=(), movers=())
    frame = draw(Renderer(W, H), world)
    px, _ = to_screen(frame, world)
    x, y = np.round(px((0.4, 1.6 + 0.05))).astype(int)  # above the centre, off the heading line
    assert y < H / 2
    assert tuple(frame[y, x]) == render.PALETTE[0]
    x, y = np.round(px((2.0, 0.4))).astype(int)  # the target's cross in the lower right
    assert tuple(frame[y, x]) == render.PALETTE[0]


def test_beam_with_an_echo_is_drawn_in_the_echo_colour():
    near_pillar = tank(obstacles=[Circle(0.5, 1.5, 0.1)], movers=())  # 0.5 m off the left beam L1
    clear = tank(obstacles=(), movers=())
    assert near_pillar.readings[0, 0] < near_pillar.sonar.params.max_range_m
    assert np.all(clear.readings[0] == clear.sonar.params.max_range_m)
    echo, quiet = draw(Renderer(W, H), near_pillar), draw(Renderer(W, H), clear)
    assert colour_mask(echo, render.BEAM_ECHO).sum() > 20
    assert colour_mask(quiet, render.BEAM_ECHO).sum() == 0
    assert colour_mask(quiet, render.BEAM_IDLE).sum() > 20


def test_finished_robots_are_drawn_faded():
    world = tank()
    frame = draw(Renderer(W, H), world, done={0})
    assert colour_mask(frame, render.PALETTE[0]).sum() == 0
    assert colour_mask(frame, render.faded(render.PALETTE[0])).sum() > 50


def test_twenty_robots_get_twenty_distinct_colours():
    colours = {render.robot_colour(i) for i in range(20)}
    assert len(colours) == 20
    robots = [
        RobotSpec((0.3 + 0.45 * (i % 5), 0.3 + 0.45 * (i // 5)), 0.0, (1.2, 1.0)) for i in range(20)
    ]
    frame = draw(Renderer(W, H), tank(robots=robots, obstacles=(), movers=()))
    for i in range(20):
        assert colour_mask(frame, render.robot_colour(i)).sum() > 20, i


def test_reset_clears_the_trails():
    world = tank(obstacles=(), movers=())
    renderer = Renderer(W, H)
    draw(renderer, world)
    for _ in range(30):
        world.step([robot_params().max_surge_n], [0.0])
        with_trail = draw(renderer, world)
    renderer.reset()
    without_trail = draw(renderer, world)
    trail = np.any(with_trail != without_trail, axis=-1)
    trail[: render.HEADER_PX] = False
    assert trail.sum() > 10
    assert np.array_equal(with_trail[trail], np.broadcast_to(render.PALETTE[0], (trail.sum(), 3)))


def test_gif_is_written_and_reads_back_with_every_frame(tmp_path):
    world, renderer = tank(), Renderer(160, 128)
    frames = []
    for _ in range(5):
        frames.append(draw(renderer, world))
        world.step([0.9], [0.1])
    path = save_animation(frames, tmp_path / "episode.gif", fps=5)
    back = iio.imread(path, index=None)
    assert back.shape[:3] == (5, 128, 160)


def test_mp4_is_written_when_imageio_ffmpeg_is_installed(tmp_path):
    pytest.importorskip("imageio_ffmpeg")
    world, renderer = tank(), Renderer(160, 128)  # multiples of 16: no resize by ffmpeg
    frames = []
    for _ in range(5):
        frames.append(draw(renderer, world))
        world.step([0.9], [0.1])
    path = save_animation(frames, tmp_path / "episode.mp4", fps=5)
    assert iio.imread(path, index=..., plugin="FFMPEG").shape[:3] == (5, 128, 160)


@pytest.mark.parametrize("name", ["episode.avi", "episode"])
def test_unknown_extension_gives_a_one_line_error(tmp_path, name):
    with pytest.raises(ValueError, match=r"not one of \['.gif', '.mp4'\]") as err:
        save_animation([np.zeros((8, 8, 3), np.uint8)], tmp_path / name)
    assert "\n" not in str(err.value)


def test_mp4_without_imageio_ffmpeg_names_the_extra(tmp_path, monkeypatch):
    monkeypatch.setattr("importlib.util.find_spec", lambda name: None)
    with pytest.raises(ImportError, match=r"pip install 'sur-sandbox\[video\]'") as err:
        save_animation([np.zeros((16, 16, 3), np.uint8)], tmp_path / "episode.mp4")
    assert "\n" not in str(err.value)


class FakeParallelEnv:
    """The slice of PettingZoo's ParallelEnv that ``record`` uses: two agents, one leaves."""

    def __init__(self, world: Sensed, lifetimes: dict[str, int]):
        self.world, self.lifetimes = world, lifetimes
        self.renderer = Renderer(96, 80)

    def reset(self, seed=None):
        self.t, self.agents = 0, list(self.lifetimes)
        self.renderer.reset()
        return {a: self.t for a in self.agents}, {a: {} for a in self.agents}

    def step(self, actions):
        assert set(actions) == set(self.agents)
        self.world.step([actions["sur_0"]], [0.0])
        self.t += 1
        self.agents = [a for a in self.agents if self.lifetimes[a] > self.t]
        obs = {a: self.t for a in self.agents}
        return obs, {}, {}, {}, {}

    def render(self):
        return draw(self.renderer, self.world, caption=f"step {self.t}")


def test_record_runs_until_every_agent_is_done(tmp_path):
    env = FakeParallelEnv(tank(), {"sur_0": 4, "sur_1": 2})
    seen = []

    def policy(agent, observation):
        seen.append((agent, observation))
        return 0.9

    path = record(env, policy, tmp_path / "run.gif", seed=3)
    assert iio.imread(path, index=None).shape[0] == 5  # the reset frame and four steps
    assert seen[:3] == [("sur_0", 0), ("sur_1", 0), ("sur_0", 1)]


def test_record_stops_at_max_steps(tmp_path):
    env = FakeParallelEnv(tank(), {"sur_0": 100})
    path = record(env, lambda agent, obs: 0.9, tmp_path / "run.gif", max_steps=3)
    assert iio.imread(path, index=None).shape[0] == 4


def test_long_episodes_are_thinned_to_a_bounded_number_of_frames_in_real_time():
    from sandbox.drawing.record import Frames

    frames = Frames(fps=10, max_frames=50)
    for k in range(1000):
        frames.append(np.full((2, 2, 3), k % 256, dtype=np.uint8))
    assert len(frames.frames) <= 50
    assert len(frames.frames) / frames.fps == pytest.approx(1000 / 10, rel=0.05)  # seconds
    assert frames.frames[1][0, 0, 0] == frames.stride % 256  # every stride-th frame kept


def test_sandbox_record_is_the_function_on_every_call(tmp_path):
    import sandbox

    env = sandbox.parallel_env(scenario="front", render_mode="rgb_array", render_size=(64, 48))
    for name in ("a.gif", "b.gif"):  # the second call once found the submodule of that name
        path = sandbox.record(env, lambda agent, obs: [1.0, 0.0], tmp_path / name, max_steps=3)
        assert path.is_file() and callable(sandbox.record)


def test_the_current_is_drawn_as_arrows_that_follow_the_tide_and_still_water_has_none():
    import sandbox

    def frame(current, steps):
        env = sandbox.parallel_env(
            scenario="multi", robots=2, current=current, render_mode="rgb_array"
        )
        env.reset(seed=0)
        for _ in range(steps):
            env.step({a: [0.0, 0.0] for a in env.agents})
        return env.render()

    still = frame(None, 1)
    assert colour_mask(still, render.CURRENT).sum() == 0
    tide = {"kind": "tidal", "speed_m_s": 0.05, "heading_deg": 0.0, "period_s": 4.0}
    flood, ebb = frame(tide, 5), frame(tide, 15)  # t = 0.5 s: flowing +x; t = 1.5 s: -x
    assert colour_mask(flood, render.CURRENT).sum() > 100
    assert not np.array_equal(colour_mask(flood, render.CURRENT), colour_mask(ebb, render.CURRENT))
