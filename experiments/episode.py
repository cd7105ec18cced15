"""One episode from reset to the last robot's end: the loop every entry point shares.

It steps a PettingZoo env with one controller per robot, records each robot's trajectory until
that robot's own end (arrival, or the time limit), and turns each into a metric row
(``experiments.metrics``). Controller seeds derive from the episode seed, so a row depends on
nothing but the config and the seed.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from agents.base import act_all
from experiments.metrics import Trajectory, episode_metrics


@dataclasses.dataclass
class Scene:
    """The episode's geometry, for drawing it: tank (xmin, ymin, xmax, ymax), circles (k, 3:
    x, y, r), box corners (k, 4, 2), starts and targets (n, 2), mover tracks (m, T, 2), m."""

    bounds: np.ndarray
    circles: np.ndarray
    boxes: np.ndarray
    starts: np.ndarray
    targets: np.ndarray
    movers: np.ndarray
    mover_radius: np.ndarray


@dataclasses.dataclass
class Episode:
    """What one episode leaves: a metric row and a trajectory per robot, and its scene."""

    rows: list[dict[str, Any]]
    trajectories: list[Trajectory]
    scene: Scene


def _scene(world, mover_tracks: np.ndarray) -> Scene:
    from sandbox.shapes import Circle

    obstacles = world.spec.obstacles
    circles = [(o.x, o.y, o.r) for o in obstacles if isinstance(o, Circle)]
    boxes = [o.corners() for o in obstacles if not isinstance(o, Circle)]
    radii = [next(iter(b.shapes)).radius for b in world.movers]
    return Scene(
        bounds=np.array(world.spec.bounds, dtype=float),
        circles=np.array(circles, dtype=float).reshape(-1, 3),
        boxes=np.array(boxes, dtype=float).reshape(-1, 4, 2),
        starts=np.array([r.start for r in world.spec.robots], dtype=float),
        targets=np.array([r.target for r in world.spec.robots], dtype=float),
        movers=np.asarray(mover_tracks, dtype=float),
        mover_radius=np.array(radii, dtype=float),
    )


def controller_seed(seed: int, robot: int) -> int:
    """The seed of robot ``robot``'s controller in episode ``seed``."""
    return seed * 1009 + robot


def run_episode(env, controllers: Sequence, seed: int, frames: list | None = None) -> Episode:
    """Run one episode of ``env`` with ``controllers[i]`` driving robot i.

    With ``frames`` (a list, or a ``sandbox.record.Frames``) and an env made with
    ``render_mode="rgb_array"``, every frame is appended to it.
    """
    obs, infos = env.reset(seed=seed)
    for i, controller in enumerate(controllers):
        controller.reset(controller_seed(seed, i))
        if hasattr(controller, "attach"):  # a privileged controller reads env.scene()
            controller.attach(env, i)
    agents = list(env.possible_agents)
    world = env.world
    samples: list[list[tuple]] = [[] for _ in agents]
    min_clearance = np.full(len(agents), np.inf)
    last_info = dict(infos)

    def record(i: int) -> None:
        x, y, psi, _, _, r = world.robot_states[i]
        samples[i].append((world.time_s, x, y, psi, r))
        min_clearance[i] = min(min_clearance[i], world.clearance[i])

    movers = [world.mover_states()[:, :2].copy()]
    for i in range(len(agents)):
        record(i)
    if frames is not None:
        frames.append(env.render())
    while env.agents:
        active = list(env.agents)
        index = [agents.index(a) for a in active]
        actions = act_all([controllers[i] for i in index], np.stack([obs[a] for a in active]))
        obs, _, _, _, infos = env.step(dict(zip(active, actions, strict=True)))
        for agent, i in zip(active, index, strict=True):
            record(i)
            last_info[agent] = infos[agent]
        movers.append(world.mover_states()[:, :2].copy())
        if frames is not None:
            frames.append(env.render())

    rows, trajectories = [], []
    for i, agent in enumerate(agents):
        t, x, y, psi, r = (np.array(v) for v in zip(*samples[i], strict=True))
        traj = Trajectory(t, x, y, psi, r)
        spec = world.spec.robots[i]
        info = last_info[agent]
        row = episode_metrics(
            traj,
            spec.start,
            spec.target,
            reached=info["reached"],
            collisions=info["contacts"],
            min_clearance_m=float(min_clearance[i]),
            energy_j=float(world.energy_j[i]),
            max_time_s=env.max_time_s,
        )
        rows.append({"seed": seed, "robot": i, **row})
        trajectories.append(traj)
    return Episode(rows, trajectories, _scene(world, np.stack(movers, axis=1)))


def save_episodes(path: Path, keys: Sequence[str], episodes: Sequence[Episode]) -> None:
    """Write episodes' trajectories and scenes to one ``.npz`` file. Episode ``keys[k]`` (e.g.
    ``"fuzzy/3"``) holds arrays ``<key>/scene/<field>`` and ``<key>/<robot>/<field>``."""
    arrays = {}
    for key, episode in zip(keys, episodes, strict=True):
        for field in dataclasses.fields(Scene):
            arrays[f"{key}/scene/{field.name}"] = getattr(episode.scene, field.name)
        for robot, traj in enumerate(episode.trajectories):
            for field in dataclasses.fields(Trajectory):
                arrays[f"{key}/{robot}/{field.name}"] = getattr(traj, field.name)
    with open(path, "wb") as f:
        np.savez_compressed(f, **arrays)


def load_episodes(path: Path) -> dict[str, tuple[Scene, list[Trajectory]]]:
    """Read back what ``save_episodes`` wrote: key -> (scene, trajectories by robot)."""
    out: dict[str, tuple[Scene, list[Trajectory]]] = {}
    with np.load(path) as data:
        groups: dict[str, dict[str, dict[str, np.ndarray]]] = {}
        for name in data.files:
            key, part, field = name.rsplit("/", 2)
            groups.setdefault(key, {}).setdefault(part, {})[field] = data[name]
    for key, parts in groups.items():
        scene = Scene(**parts.pop("scene"))
        robots = sorted(parts, key=int)
        out[key] = (scene, [Trajectory(**parts[r]) for r in robots])
    return out
