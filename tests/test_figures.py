"""The sweep's figures from a few short real episodes: written, readable, skipped, deterministic."""

import math

import matplotlib as mpl
import matplotlib.image as mpimg
import numpy as np
import pandas as pd
import pytest
from matplotlib.figure import Figure

import agents
import sandbox
from experiments.analysis import figure_style, figures, tables, trajectory_figure
from experiments.analysis.episode import run_episode

SEEDS = (0, 1, 2)
AGENTS = ("fuzzy", "basic")
SPEED_SWEEP = {  # the paper's fixed layout, at two mover speeds
    "obstacle_speed=0.1,scenario=front": {"scenario": "front", "obstacle_speed": 0.1},
    "obstacle_speed=0.2,scenario=front": {"scenario": "front", "obstacle_speed": 0.2},
}
OBSTACLE_SWEEP = {  # a layout drawn anew every seed, at two obstacle counts
    "obstacles=2,scenario=front": {"scenario": "front", "obstacles": 2},
    "obstacles=4,scenario=front": {"scenario": "front", "obstacles": 4},
}


def run_sweep(jobs: dict[str, dict]) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """Episodes (10 s each), their summary and the scenes and trajectories, keyed as the
    sweep keys them: "<job>/<agent>/<seed>"."""
    rows, data = [], {}
    for job, config in jobs.items():
        for label in AGENTS:
            for seed in SEEDS:
                env = sandbox.parallel_env(**config, max_time_s=10.0)
                ep = run_episode(env, [agents.make(label) for _ in env.possible_agents], seed)
                rows += [{**config, "job": job, "agent": label, **row} for row in ep.rows]
                data[f"{job}/{label}/{seed}"] = (ep.scene, ep.trajectories)
    episodes = pd.DataFrame(rows)
    return episodes, tables.summary(episodes, n_resamples=200), data


@pytest.fixture(scope="module")
def speed_sweep():
    return run_sweep(SPEED_SWEEP)


@pytest.fixture(scope="module")
def obstacle_sweep():
    return run_sweep(OBSTACLE_SWEEP)


@pytest.fixture(scope="module")
def written(tmp_path_factory, speed_sweep):
    folder = tmp_path_factory.mktemp("speed")
    return folder, figures.make_figures(folder, *speed_sweep)


def test_every_figure_is_written_as_a_readable_png_and_a_pdf(written):
    folder, paths = written
    names = {path.name for path in paths}
    stems = ["path_time", "cross_track", "sweep_obstacle_speed"]
    stems += [f"trajectories_front_{v}_m_s" for v in ("0p1", "0p2")]
    assert names == {f"{stem}.{ext}" for stem in stems for ext in ("png", "pdf")}
    for path in paths:
        assert path.parent == folder / "figures" and path.exists()
        if path.suffix == ".png":
            image = mpimg.imread(path)
            assert min(image.shape[:2]) > 500  # 300 dpi at paper size
            assert image[..., :3].std() > 0.05  # more than a blank page
        else:
            assert path.read_bytes().startswith(b"%PDF")


def test_sweep_figure_only_for_a_key_with_two_values(speed_sweep, obstacle_sweep):
    _, speed_summary, _ = speed_sweep
    _, obstacle_summary, _ = obstacle_sweep
    assert figures.sweep_figure(speed_summary, "obstacle_speed") is not None
    assert figures.sweep_figure(speed_summary, "obstacles") is None  # not a key of the sweep
    one_speed = speed_summary[speed_summary["obstacle_speed"] == 0.1]
    assert figures.sweep_figure(one_speed, "obstacle_speed") is None
    assert figures.sweep_figure(obstacle_summary, "obstacles") is not None
    one_count = obstacle_summary[obstacle_summary["obstacles"] == 2]
    assert figures.sweep_figure(one_count, "obstacles") is None


def paths_drawn(fig) -> list:
    """The robot paths on a trajectory figure: lines in an agent's colour."""
    (ax,) = fig.axes
    colours = set(figure_style.AGENT_COLOURS.values())
    return [line for line in ax.lines if line.get_color() in colours and len(line.get_xdata()) > 1]


def test_fixed_layout_overlays_every_seed_faintly(speed_sweep):
    episodes, _, data = speed_sweep
    runs = figures.episode_runs(episodes)
    condition = runs[runs["obstacle_speed"] == 0.1]
    assert trajectory_figure.same_layout(
        [data[key][0] for key in condition["key"]]
    )  # start jitter only
    fig = trajectory_figure.trajectory_figure("front", condition, data)
    lines = paths_drawn(fig)
    assert len(lines) == len(AGENTS) * len(SEEDS)
    assert {line.get_alpha() for line in lines} == {trajectory_figure.OVERLAY_ALPHA}
    assert "3 seeds overlaid" in fig.axes[0].get_title()


def test_layout_drawn_per_seed_shows_the_first_seed_of_every_agent(obstacle_sweep):
    episodes, _, data = obstacle_sweep
    runs = figures.episode_runs(episodes)
    condition = runs[runs["obstacles"] == 4]
    assert not trajectory_figure.same_layout([data[key][0] for key in condition["key"]])
    fig = trajectory_figure.trajectory_figure("front, 4 obstacles", condition, data)
    lines = paths_drawn(fig)
    assert len(lines) == len(AGENTS)
    first = data[f"obstacles=4,scenario=front/basic/{SEEDS[0]}"][1][0]
    assert any(np.array_equal(line.get_xdata(), first.x_m) for line in lines)
    assert fig.axes[0].get_title().endswith("seed 0")


def test_episode_runs_key_each_episode_as_the_sweep_does(speed_sweep):
    episodes, _, data = speed_sweep
    runs = figures.episode_runs(episodes)
    assert len(runs) == len(SPEED_SWEEP) * len(AGENTS) * len(SEEDS)
    assert set(runs["key"]) == set(data)
    with pytest.raises(KeyError, match="job"):
        figures.episode_runs(episodes.drop(columns="job"))


def test_same_inputs_give_byte_identical_files(written, speed_sweep, tmp_path):
    _, paths = written
    again = figures.make_figures(tmp_path, *speed_sweep)
    assert [p.name for p in again] == [p.name for p in paths]
    for first, second in zip(paths, again, strict=True):
        assert first.read_bytes() == second.read_bytes(), first.name


def test_cross_track_band_holds_an_arrived_robots_last_value():
    t_long, t_short = np.arange(0.0, 2.05, 0.1), np.arange(5.0, 6.05, 0.1)  # starts at 5 s
    series = [(t_long, np.full(t_long.size, 0.2)), (t_short, np.linspace(0.0, 0.1, t_short.size))]
    grid, mean, low, high = figures.cross_track_band(series)
    assert grid[0] == 0.0 and math.isclose(grid[-1], 2.0) and len(grid) == 21
    assert math.isclose(mean[-1], (0.2 + 0.1) / 2)  # the short one holds its last 0.1 m
    assert np.all(low <= mean) and np.all(mean <= high)


def test_a_shuttle_track_is_one_segment_drawn_once():
    a, b = np.array([0.5, 0.3]), np.array([1.2, 1.3])
    leg = np.linspace(0.0, 1.0, 11)[:, None]
    halt = np.repeat(a[None], 4, axis=0)
    track = np.concatenate([halt, a + leg * (b - a), b + leg[1:] * (a - b), a + leg[1:5] * (b - a)])
    ((start, end),) = trajectory_figure.track_segments(track)
    assert np.allclose(start, a) and np.allclose(end, b)
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0], [1, 0]], dtype=float)
    assert len(trajectory_figure.track_segments(square)) == 4


def test_no_text_of_any_figure_falls_outside_it(speed_sweep):
    episodes, summary, data = speed_sweep
    runs = figures.episode_runs(episodes)
    condition = runs[runs["obstacle_speed"] == 0.1]
    long_label = "front, 0 obstacles, 0.03 m/s, noise=0.005, reading=paper, variant=x"
    with mpl.rc_context(figure_style.STYLE):
        made = {
            "trajectories": trajectory_figure.trajectory_figure(long_label, condition, data),
            "path_time": figures.path_time_figure(summary),
            "cross_track": figures.cross_track_figure(runs, data),
            "sweep": figures.sweep_figure(summary, "obstacle_speed"),
        }
        for name, fig in made.items():
            assert figure_style.texts_outside(fig) == [], name
    # the check sees a text that sticks out
    fig = Figure(figsize=(2, 2))
    fig.text(0.9, 0.5, "a caption far too long for this figure")
    assert figure_style.texts_outside(fig) == ["a caption far too long for this figure"]


def test_the_cross_track_legend_names_the_central_line(speed_sweep):
    episodes, _, data = speed_sweep
    fig = figures.cross_track_figure(figures.episode_runs(episodes), data)
    labels = [t.get_text() for legend in fig.legends for t in legend.get_texts()]
    assert "fuzzy: mean" in labels and "10-90 % of robots" in labels


def test_a_sweep_of_one_numeric_override_gets_its_key_as_a_number_and_others_do_not():
    swept_variant = figures.swept_variant
    one = pd.DataFrame({"variant": ["current.speed_m_s=0", "current.speed_m_s=0.02"], "n": [1, 2]})
    key, frame = swept_variant(one)
    assert key == "current.speed_m_s" and frame[key].tolist() == [0.0, 0.02]
    assert "variant" not in frame.columns
    two_keys = pd.DataFrame({"variant": ["a=1", "b=2"]})
    words = pd.DataFrame({"variant": ["sonar.ping=same", "sonar.ping=slots"]})
    pair = pd.DataFrame({"variant": ["a=1,b=2", "a=2,b=2"]})
    single = pd.DataFrame({"variant": ["a=1", "a=1"]})
    assert all(swept_variant(f) is None for f in (two_keys, words, pair, single))
