"""The layers' boundaries: ``sandbox/`` imports neither ``agents`` nor ``experiments``, and
``agents/`` not ``experiments``; the science of ``experiments/`` (episodes, metrics, tables,
figures) imports nothing of the sweep's machinery; no file uses Hydra's private API;
``experiments/`` sees the env only through its public surface (observations, infos,
``env.scene()``, ``env.layout()``), and those views tell the truth."""

from __future__ import annotations

import ast
import math
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import sandbox
from sandbox.physics.world import MOVER, OBSTACLE, ROBOT

ROOT = Path(__file__).resolve().parent.parent
EXPERIMENTS = ROOT / "experiments"

SCIENCE = {
    "episode",
    "metrics",
    "stats",
    "tables",
    "figures",
    "figure_style",
    "trajectory_figure",
    "job",
    "formats",
    "progress",
}
"""The modules of ``experiments/`` that hold the study itself: plain functions the entry points
and launchers call. They import each other, ``sandbox``, ``agents`` and libraries only."""

BELOW = {"sandbox": {"agents", "experiments", "hydra_plugins"}, "agents": {"experiments"}}
"""Each layer, and the higher ones it must not import."""


def imported(path: Path) -> set[str]:
    """The modules ``path`` imports, anywhere in it (inside functions too), as dotted names."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            names |= {f"{node.module}.{alias.name}" for alias in node.names} | {node.module}
    return names


@pytest.mark.parametrize("layer", sorted(BELOW))
def test_a_layer_never_imports_the_ones_above_it(layer):
    found = [
        f"{path.relative_to(ROOT)}: {name}"
        for path in sorted((ROOT / layer).rglob("*.py"))
        for name in imported(path)
        if name.split(".")[0] in BELOW[layer]
    ]
    assert not found, f"{layer}/ imports a higher layer:\n" + "\n".join(found)


def machinery(module: str) -> bool:
    """Whether ``module`` is Hydra, a launcher, or a module of ``experiments/`` outside the
    science: the pool, the entry points, their checks and Ctrl-C handling."""
    top, _, rest = module.partition(".")
    if top in ("hydra", "hydra_plugins"):
        return True
    return top == "experiments" and bool(rest) and rest.split(".")[0] not in SCIENCE


def test_the_science_imports_nothing_of_the_sweeps_machinery():
    found = [
        f"{name}.py: {module}"
        for name in sorted(SCIENCE)
        for module in imported(EXPERIMENTS / f"{name}.py")
        if machinery(module)
    ]
    assert not found, "science modules import the scheduler:\n" + "\n".join(found)


def test_the_import_check_sees_what_a_module_imports_inside_a_function(tmp_path):
    module = tmp_path / "m.py"
    module.write_text("def f():\n    from experiments.pool import fork_map\n    import agents\n")
    assert {"experiments.pool", "agents"} <= imported(module)


def test_no_tracked_file_uses_hydras_private_api():
    private = "hydra." + "_internal"  # so that this file does not name it
    found = subprocess.run(
        ["git", "grep", "-n", "-F", private], cwd=ROOT, capture_output=True, text=True
    )
    if found.returncode > 1:
        pytest.skip(f"not a git checkout: {found.stderr.strip()}")
    assert found.returncode == 1, found.stdout  # 1: nothing found


def test_no_module_of_the_sweep_rebinds_a_global():
    found = [
        f"{path.relative_to(ROOT)}:{node.lineno}"
        for folder in ("experiments", "hydra_plugins")
        for path in sorted((ROOT / folder).rglob("*.py"))
        for node in ast.walk(ast.parse(path.read_text()))
        if isinstance(node, ast.Global)
    ]
    assert not found, "module state carried across jobs:\n" + "\n".join(found)


PRIVATE = re.compile(r"\.world\b|\bpymunk\b|\.shapes\b|\.bodies\b|\.sonar_params\b|\.spec\b")
"""What would reach past the env's public surface: its world, pymunk objects, the world's bodies
and spec, the env's sonar parameters."""


def test_experiments_never_reach_into_the_world():
    found = [
        f"{path.name}:{n}: {line.strip()}"
        for path in sorted(EXPERIMENTS.glob("*.py"))
        for n, line in enumerate(path.read_text().splitlines(), 1)
        if PRIVATE.search(line)
    ]
    assert not found, "experiments/ must read env.scene() / env.layout():\n" + "\n".join(found)


CAUGHT = (
    "world = env.world",
    "import pymunk",
    "next(iter(b.shapes)).radius",
    "env.world.bodies",
    "env.sonar_params.max_range_m",
    "env.world.spec.robots",
)


@pytest.mark.parametrize("line", CAUGHT)
def test_the_grep_would_catch_each_private_access(line):
    assert PRIVATE.search(line)


@pytest.fixture
def multi():
    env = sandbox.parallel_env(scenario="multi", robots=4)
    env.reset(seed=3)
    for _ in range(40):
        env.step({agent: [1.0, 0.3] for agent in env.agents})
    return env


def test_scene_clearances_agree_with_pymunks_own_point_queries(multi):
    scene, world = multi.scene(), multi.world
    hull = scene.robot_radius_m[0]
    for i, (x, y, _) in enumerate(scene.robot_poses):
        own = next(iter(world.bodies[i].shapes))
        gaps = [
            shape.point_query((x, y)).distance - hull
            for shape in world.space.shapes
            if shape.collision_type in (OBSTACLE, MOVER, ROBOT) and shape is not own
        ]
        assert scene.obstacle_clearance_m[i] == pytest.approx(min(gaps), abs=1e-9)
        xmin, ymin, xmax, ymax = scene.bounds
        wall = min(x - xmin, xmax - x, y - ymin, ymax - y) - hull
        assert scene.wall_clearance_m[i] == pytest.approx(wall, abs=1e-12)
        assert scene.wall_clearance_m[i] >= scene.clearance_m[i] - 1e-12  # walls are surfaces too


def test_layout_holds_the_episodes_fixed_facts(multi):
    layout, spec = multi.layout(), multi.world.spec
    assert layout.scenario == "multi" and layout.obstacles == len(spec.obstacles) == 6
    assert len(layout.circles) + len(layout.boxes) == 6
    for (x, y, r), box in zip(layout.circles, layout.boxes, strict=False):
        assert r > 0 and math.isfinite(x + y)
        assert box.shape == (4, 2)
    np.testing.assert_array_equal(layout.starts, [r.start for r in spec.robots])
    np.testing.assert_array_equal(layout.targets, [r.target for r in spec.robots])
    assert layout.mover_radius_m.tolist() == [0.155]  # conf/scenario/multi.yaml
    assert layout.obstacle_speed_m_s == multi.scenario["obstacle_speed"] > 0
    assert layout.sonar_range_m == 0.8 and layout.sonar_noise_std_m == 0.0  # conf/sonar/us1000
    with pytest.raises(ValueError):
        layout.starts[0, 0] = 0.0


def test_layout_reports_no_obstacle_speed_without_movers():
    env = sandbox.parallel_env(scenario="random", obstacles=3, sonar={"noise_std_m": 0.01})
    env.reset(seed=0)
    layout = env.layout()
    assert layout.obstacle_speed_m_s == 0.0 and len(layout.mover_radius_m) == 0
    assert layout.obstacles == 3 and layout.sonar_noise_std_m == 0.01
