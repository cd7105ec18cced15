"""The layers' boundaries and the rooms inside them.

``sandbox/`` imports neither ``agents`` nor ``experiments``, and ``agents/`` not
``experiments``; inside ``sandbox/`` the physics imports nothing of the sensing (the world
steps, the sensors read it); the science of ``experiments/`` (``experiments/analysis``) imports
nothing of the launching machinery; no folder holds more than 12 modules, and each sub-package
says what lives in it; tests and benchmarks import their helpers without editing ``sys.path``,
and no test module imports another; no file uses Hydra's private API; ``experiments/`` sees the
env only through its public surface (observations, infos, ``env.scene()``, ``env.layout()``),
and those views tell the truth."""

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

FORBIDDEN = {
    "sandbox": {"agents", "experiments", "hydra_plugins", "integrations"},
    "agents": {"experiments", "hydra_plugins", "integrations"},
    "sandbox/physics": {"sandbox.sensing", "sandbox.scenarios", "sandbox.drawing", "sandbox.env"},
    "sandbox/config": {"sandbox.physics", "sandbox.sensing", "sandbox.params", "sandbox.env"},
    "experiments/analysis": {
        "experiments.launching",
        "experiments.learning",
        *(f"experiments.{p.stem}" for p in EXPERIMENTS.glob("*.py") if p.stem != "__init__"),
        "hydra",
        "hydra_plugins",
    },
}
"""Each folder, and the modules (with everything below them) it must not import: a layer never
imports the ones above it; the physics never the sensing, nor the parts built on both; the
science never the machinery that launches it, nor an entry point."""


def imported(path: Path) -> set[str]:
    """The modules ``path`` imports, anywhere in it (inside functions too), as dotted names."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            names |= {f"{node.module}.{alias.name}" for alias in node.names} | {node.module}
    return names


def under(name: str, prefixes: set[str]) -> bool:
    """Whether module ``name`` is one of ``prefixes`` or inside one."""
    return any(name == p or name.startswith(f"{p}.") for p in prefixes)


@pytest.mark.parametrize("folder", sorted(FORBIDDEN))
def test_a_room_never_imports_what_it_must_not(folder):
    found = [
        f"{path.relative_to(ROOT)}: {name}"
        for path in sorted((ROOT / folder).rglob("*.py"))
        for name in imported(path)
        if under(name, FORBIDDEN[folder])
    ]
    assert not found, f"{folder}/ imports what it must not:\n" + "\n".join(found)


def test_the_room_check_sees_a_physics_module_reading_the_sonar():
    assert under("sandbox.sensing.sonar", FORBIDDEN["sandbox/physics"])
    assert not under("sandbox.params", FORBIDDEN["sandbox/physics"])
    assert under("experiments.sweep", FORBIDDEN["experiments/analysis"])
    assert not under("experiments.analysis.stats", FORBIDDEN["experiments/analysis"])


PACKAGES = ("sandbox", "experiments", "agents")


def rooms() -> list[Path]:
    """Every folder of the three layers that holds Python modules."""
    return sorted({p.parent for top in PACKAGES for p in (ROOT / top).rglob("*.py")})


@pytest.mark.parametrize("folder", rooms(), ids=lambda p: str(p.relative_to(ROOT)))
def test_a_room_holds_at_most_twelve_modules_and_says_what_lives_there(folder):
    modules = [p for p in folder.glob("*.py") if p.name != "__init__.py"]
    assert len(modules) <= 12, f"{folder.relative_to(ROOT)} holds {len(modules)} modules"
    init = folder / "__init__.py"
    assert init.is_file() and ast.get_docstring(ast.parse(init.read_text())), init


def test_tests_and_benchmarks_import_without_editing_the_path_and_no_test_imports_a_test():
    found = []
    for folder in ("tests", "benchmarks"):
        for path in sorted((ROOT / folder).rglob("*.py")):
            text = path.read_text()
            if re.search(r"\bsys\.path\.(insert|append|remove)\b", text):
                found.append(f"{path.relative_to(ROOT)}: edits sys.path")
            for name in imported(path):
                if re.match(r"(tests\.)?test_", name):
                    found.append(f"{path.relative_to(ROOT)}: imports {name}")
    assert not found, "\n".join(found)


def test_the_import_check_sees_what_a_module_imports_inside_a_function(tmp_path):
    module = tmp_path / "m.py"
    module.write_text(
        "def f():\n    from experiments.launching.pool import fork_map\n    import agents\n"
    )
    assert {"experiments.launching.pool", "agents"} <= imported(module)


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
        for path in sorted(EXPERIMENTS.rglob("*.py"))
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
