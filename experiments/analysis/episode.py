"""One episode from reset to the last robot's end: the loop every entry point shares.

It steps a PettingZoo env with one controller per robot, records each robot's trajectory until
that robot's own end (arrival, or the time limit), and turns each into a metric row
(``experiments.analysis.metrics``). Controller seeds derive from the episode seed, so a row depends
on nothing but the config and the seed.

The loop sees the world only through the env's public views (``sandbox.scene``): ``env.scene()``
after every control step gives poses, the clearances to obstacles (static ones, movers, other
robots) and to the tank walls apart, energy and the movers' positions; ``env.layout()`` gives
the episode's fixed geometry. ``pass_side`` is read from the recorded tracks after the episode.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from agents.base import act_all, attach
from experiments.analysis.metrics import Trajectory, episode_metrics, pass_side


@dataclasses.dataclass
class Geometry:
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
    scene: Geometry


def _geometry(layout, mover_tracks: np.ndarray) -> Geometry:
    """The episode's geometry from the env's ``layout()`` and the movers' tracks."""
    return Geometry(
        bounds=np.array(layout.bounds, dtype=float),
        circles=np.array(layout.circles),
        boxes=np.array(layout.boxes),
        starts=np.array(layout.starts),
        targets=np.array(layout.targets),
        movers=np.asarray(mover_tracks, dtype=float),
        mover_radius=np.array(layout.mover_radius_m),
    )


def obstacle_tracks(
    scene: Geometry, samples: list[list[tuple]], robot: int, hull_radius_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """Centres (K, T, 2) and radii (K,) of everything robot ``robot`` could meet, per step:
    static circles, boxes (their circumscribed circle), movers and the other robots (each
    holding its last position once its episode ended)."""
    steps = scene.movers.shape[1]  # one sample per control step, as every robot's
    centres, radii = [], []
    for x, y, r in scene.circles:
        centres.append(np.tile([x, y], (steps, 1)))
        radii.append(r)
    for corners in scene.boxes:
        centre = corners.mean(axis=0)
        centres.append(np.tile(centre, (steps, 1)))
        radii.append(float(np.hypot(*(corners - centre).T).max()))
    for track, r in zip(scene.movers, scene.mover_radius, strict=True):
        centres.append(track)
        radii.append(r)
    for j, other in enumerate(samples):
        if j != robot:
            xy = np.array([(x, y) for _, x, y, _, _ in other])
            centres.append(np.vstack([xy, np.repeat(xy[-1:], steps - len(xy), axis=0)]))
            radii.append(hull_radius_m)
    return np.array(centres, dtype=float).reshape(-1, steps, 2), np.array(radii, dtype=float)


def controller_seed(seed: int, robot: int) -> int:
    """The seed of robot ``robot``'s controller in episode ``seed``."""
    return seed * 1009 + robot


Watch = Callable[[Any, list[int], dict[str, dict]], None]
"""What ``run_episode`` calls after every step: ``watch(env, stepped, infos)``, with the indices
of the robots that stepped and their infos; a reader of the episode as it runs (the census of
``experiments.analysis.census`` is one)."""


def run_episode(
    env,
    controllers: Sequence,
    seed: int,
    frames: list | None = None,
    watch: Watch | None = None,
) -> Episode:
    """Run one episode of ``env`` with ``controllers[i]`` driving robot i.

    With ``frames`` (a list, or a ``sandbox.drawing.record.Frames``) and an env made with
    ``render_mode="rgb_array"``, every frame is appended to it; with ``watch``, it is called
    after every step (``Watch``).
    """
    obs, infos = env.reset(seed=seed)
    for i, controller in enumerate(controllers):
        controller.reset(controller_seed(seed, i))
        attach(controller, env, i)  # a privileged controller reads env.scene()
    agents = list(env.possible_agents)
    layout = env.layout()
    samples: list[list[tuple]] = [[] for _ in agents]
    gaps = {"obstacles": np.full(len(agents), np.inf), "walls": np.full(len(agents), np.inf)}
    last_info = dict(infos)

    def record(index: list[int]):
        """Sample the robots ``index`` (those still in their episode) and update their smallest
        gaps; the env's scene now."""
        now = env.scene()
        for i in index:
            x, y, psi = now.robot_poses[i]
            samples[i].append((now.time_s, x, y, psi, now.robot_velocities[i, 2]))
        for key, gap in (("obstacles", now.obstacle_clearance_m), ("walls", now.wall_clearance_m)):
            gaps[key][index] = np.minimum(gaps[key][index], gap[index])
        return now

    now = record(list(range(len(agents))))
    movers = [now.mover_positions]
    if frames is not None:
        frames.append(env.render())
    while env.agents:
        active = list(env.agents)
        index = [agents.index(a) for a in active]
        actions = act_all([controllers[i] for i in index], np.stack([obs[a] for a in active]))
        obs, _, _, _, infos = env.step(dict(zip(active, actions, strict=True)))
        for agent in active:
            last_info[agent] = infos[agent]
        now = record(index)
        movers.append(now.mover_positions)
        if watch is not None:
            watch(env, index, infos)
        if frames is not None:
            frames.append(env.render())

    scene = _geometry(layout, np.stack(movers, axis=1))
    hull = layout.robot_radius_m
    rows, trajectories = [], []
    for i, agent in enumerate(agents):
        t, x, y, psi, r = (np.array(v) for v in zip(*samples[i], strict=True))
        traj = Trajectory(t, x, y, psi, r)
        start, target = tuple(layout.starts[i].tolist()), tuple(layout.targets[i].tolist())
        info = last_info[agent]
        row = episode_metrics(
            traj,
            start,
            target,
            reached=info["reached"],
            collisions=info["contacts"],
            min_clearance_obstacles_m=_finite(gaps["obstacles"][i]),
            min_clearance_walls_m=float(gaps["walls"][i]),
            energy_j=float(now.energy_j[i]),
            max_time_s=env.max_time_s,
        )
        centres, radii = obstacle_tracks(scene, samples, i, hull)
        reach = layout.sonar_range_m
        side = pass_side(traj.xy_m, start, target, centres, radii, hull, reach)
        rows.append({"seed": seed, "robot": i, **row, "pass_side": side})
        trajectories.append(traj)
    return Episode(rows, trajectories, scene)


def _finite(gap: float) -> float:
    """A gap, NaN when there was nothing to measure it to (inf)."""
    return float(gap) if np.isfinite(gap) else float("nan")


def save_episodes(path: Path, keys: Sequence[str], episodes: Sequence[Episode]) -> None:
    """Write episodes' trajectories and scenes to one ``.npz`` file. Episode ``keys[k]`` (e.g.
    ``"fuzzy/3"``) holds arrays ``<key>/scene/<field>`` and ``<key>/<robot>/<field>``."""
    arrays = {}
    for key, episode in zip(keys, episodes, strict=True):
        for field in dataclasses.fields(Geometry):
            arrays[f"{key}/scene/{field.name}"] = getattr(episode.scene, field.name)
        for robot, traj in enumerate(episode.trajectories):
            for field in dataclasses.fields(Trajectory):
                arrays[f"{key}/{robot}/{field.name}"] = getattr(traj, field.name)
    with open(path, "wb") as f:
        np.savez_compressed(f, **arrays)


def load_episodes(path: Path) -> dict[str, tuple[Geometry, list[Trajectory]]]:
    """Read back what ``save_episodes`` wrote: key -> (scene, trajectories by robot)."""
    out: dict[str, tuple[Geometry, list[Trajectory]]] = {}
    with np.load(path) as data:
        groups: dict[str, dict[str, dict[str, np.ndarray]]] = {}
        for name in data.files:
            key, part, field = name.rsplit("/", 2)
            groups.setdefault(key, {}).setdefault(part, {})[field] = data[name]
    for key, parts in groups.items():
        scene = Geometry(**parts.pop("scene"))
        robots = sorted(parts, key=int)
        out[key] = (scene, [Trajectory(**parts[r]) for r in robots])
    return out
