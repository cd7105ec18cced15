"""Scenario builders: turn a scenario's config (``conf/scenario/*.yaml``) and a seed into a world.

A scenario YAML names its ``builder``; the builders below lay out the tank, the robots with
their targets, the static obstacles and the moving obstacles. ``fixed`` places everything where
the config says (the paper's front and side experiments), ``random`` draws a solvable obstacle
field and, unless given, a start and target per seed (the paper's Fig. 8), and ``ring`` puts
several robots on a ring with crossing paths. A new scenario is a new YAML, and only a new kind
of layout needs a new builder here.

Two keys serve the reproduction's variants: ``mover_variants`` (a dict of mover lists) with
``mover_variant`` naming the one that runs, in place of ``movers`` (the front mover head-on or
crossing), and, in ``fixed``, ``start_lateral_offset_m``, which moves every start sideways
from its start-target line (left > 0) before the jitter.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from sandbox.layout import FieldSpec, random_field
from sandbox.motion import make_script
from sandbox.params import ConfigError, load_yaml
from sandbox.params import build as build_params
from sandbox.shapes import make_obstacle
from sandbox.world import MoverSpec, RobotSpec, WorldSpec

Builder = Callable[[dict[str, Any], np.random.Generator, float], WorldSpec]
BUILDERS: dict[str, Builder] = {}

# Keys a user may override from the command line or the env's keyword arguments.
OVERRIDES = ("obstacles", "obstacle_speed", "robots", "target", "start")


def register(name: str) -> Callable[[Builder], Builder]:
    def add(fn: Builder) -> Builder:
        BUILDERS[name] = fn
        return fn

    return add


def scenario_config(scenario: str | dict[str, Any], **overrides: Any) -> dict[str, Any]:
    """A scenario config, by name (``conf/scenario/<name>.yaml``) or as a dict already composed
    (by Hydra, say), with ``overrides`` applied (None means keep the config's value)."""
    if isinstance(scenario, str):
        cfg = {**load_yaml("scenario", scenario), "name": scenario}
    else:
        cfg = dict(scenario)
        cfg.setdefault("name", "custom")
    if cfg.get("builder") not in BUILDERS:
        raise ConfigError(
            f"scenario {cfg['name']!r}: builder={cfg.get('builder')!r} is unknown; "
            f"choose one of {sorted(BUILDERS)}"
        )
    for key, value in overrides.items():
        if key not in OVERRIDES:
            raise ConfigError(f"scenario override {key!r} is unknown; allowed: {list(OVERRIDES)}")
        if value is not None:
            cfg[key] = value
    return cfg


def build(cfg: dict[str, Any], rng: np.random.Generator, hull_radius_m: float) -> WorldSpec:
    """Lay out the world of one episode."""
    return BUILDERS[cfg["builder"]](cfg, rng, hull_radius_m)


def _point(value: Any, key: str, bounds, margin: float) -> tuple[float, float]:
    try:
        x, y = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ConfigError(f"{key}={value!r} must be a point [x, y] in metres") from None
    xmin, ymin, xmax, ymax = bounds
    if not (xmin + margin <= x <= xmax - margin and ymin + margin <= y <= ymax - margin):
        raise ConfigError(
            f"{key}=[{x:g}, {y:g}] is outside the tank: allowed x in [{xmin + margin:g}, "
            f"{xmax - margin:g}], y in [{ymin + margin:g}, {ymax - margin:g}] (m)"
        )
    return x, y


def _bounds(cfg) -> tuple[float, float, float, float]:
    xmin, ymin, xmax, ymax = (float(v) for v in cfg["tank_m"])
    if not (xmax > xmin and ymax > ymin):
        raise ConfigError(f"tank_m={cfg['tank_m']} must be [xmin, ymin, xmax, ymax], max > min")
    return xmin, ymin, xmax, ymax


def _obstacle_count(cfg) -> int:
    count = cfg.get("obstacles", 0)
    if isinstance(count, bool) or not isinstance(count, int) or count < 0:
        raise ConfigError(f"obstacles={count!r} must be a whole number >= 0 (or a list)")
    return count


def _number(cfg, key: str, default: float = 0.0) -> float:
    value = cfg.get(key, default)
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ConfigError(f"{key}={value!r} must be a number") from None


def _static(cfg, bounds, pairs, rng, hull, movers: list[MoverSpec]) -> list:
    """The static obstacles: the config's list, or a random field clear of the starts, the
    targets and the movers' waypoint paths (kinematic movers would pass through obstacles)."""
    spec = cfg.get("obstacles", [])
    if isinstance(spec, list | tuple):
        return [make_obstacle(dict(o)) for o in spec]
    field = build_params(
        FieldSpec, {"count": _obstacle_count(cfg), **cfg.get("field", {})}, "scenario.field"
    )
    return random_field(field, bounds, pairs, rng, hull, _path_points(movers))


def _path_points(movers: list[MoverSpec], spacing_m: float = 0.2) -> list[tuple[float, float]]:
    """Points every ``spacing_m`` along each waypoint mover's closed path, and every start."""
    points = []
    for mover in movers:
        points.append(mover.start)
        route = getattr(mover.script, "points", ())
        for (ax, ay), (bx, by) in zip(route, [*route[1:], *route[:1]], strict=True):
            n = max(1, math.ceil(math.dist((ax, ay), (bx, by)) / spacing_m))
            points += [(ax + (bx - ax) * k / n, ay + (by - ay) * k / n) for k in range(n)]
    return points


def _mover_entries(cfg) -> list:
    """The movers' config entries: ``movers``, or ``mover_variants[mover_variant]``."""
    variants = cfg.get("mover_variants")
    if not variants:
        return list(cfg.get("movers", []))
    name = cfg.get("mover_variant")
    if name not in variants:
        raise ConfigError(
            f"mover_variant={name!r} is unknown in scenario {cfg['name']!r}; "
            f"choose one of {sorted(variants)}"
        )
    return list(variants[name])


def _movers(cfg, rng, hull, bounds) -> list[MoverSpec]:
    speed = _number(cfg, "obstacle_speed")
    delay_max = float(cfg.get("jitter", {}).get("mover_delay_s", 0.0))
    movers = []
    for entry in _mover_entries(cfg):
        params = dict(entry)
        start = _point(params.pop("start"), "movers.start", bounds, 0.0)
        radius = float(params.pop("radius_m", hull))  # another SUR hull by default
        kind = params.pop("motion")
        params.setdefault("delay_s", rng.uniform(0.0, delay_max) if delay_max else 0.0)
        movers.append(MoverSpec(start, make_script(kind, speed, **params), radius))
    return movers


def _current(cfg) -> tuple[float, float]:
    """The uniform water current (world frame, m/s) from ``current: {speed_m_s, heading_deg}``."""
    current = cfg.get("current") or {}
    speed = _number(current, "speed_m_s")
    heading = math.radians(_number(current, "heading_deg"))
    return speed * math.cos(heading), speed * math.sin(heading)


def _beside(start, target, offset_m: float) -> list[float]:
    """``start`` moved ``offset_m`` to the left (> 0) of the line from it to ``target``."""
    x, y = (float(v) for v in start)
    if offset_m == 0.0:
        return [x, y]
    heading = _facing((x, y), target)
    return [x - offset_m * math.sin(heading), y + offset_m * math.cos(heading)]


def _facing(start, target) -> float:
    return math.atan2(target[1] - start[1], target[0] - start[0])


@register("fixed")
def fixed(cfg, rng, hull) -> WorldSpec:
    """Starts, targets and movers where the config puts them, jittered per seed."""
    bounds = _bounds(cfg)
    jitter = cfg.get("jitter", {})
    robots = []
    entries = cfg["robots"]
    if not isinstance(entries, list | tuple):
        raise ConfigError(
            f"robots={entries!r} cannot be set in scenario {cfg['name']!r}: it "
            "places its robots itself; use scenario=multi for N robots"
        )
    if cfg.get("target") is not None or cfg.get("start") is not None:
        entries = [{**entries[0], **{k: cfg[k] for k in ("start", "target") if cfg.get(k)}}]
    offset = _number(cfg, "start_lateral_offset_m")
    for i, entry in enumerate(entries):
        target = _point(entry["target"], f"robots[{i}].target", bounds, hull)
        start = _point(_beside(entry["start"], target, offset), f"robots[{i}].start", bounds, hull)
        dx, dy = rng.uniform(-1, 1, 2) * float(jitter.get("start_m", 0.0))
        start = (start[0] + dx, start[1] + dy)
        heading = entry.get("heading_deg")
        psi = _facing(start, target) if heading is None else math.radians(heading)
        psi += math.radians(rng.uniform(-1, 1) * float(jitter.get("heading_deg", 0.0)))
        robots.append(RobotSpec(start, psi, target))
    pairs = [(r.start, r.target) for r in robots]
    movers = _movers(cfg, rng, hull, bounds)
    obstacles = _static(cfg, bounds, pairs, rng, hull, movers)
    return WorldSpec(bounds, robots, obstacles, movers, _current(cfg))


@register("random")
def random_scenario(cfg, rng, hull) -> WorldSpec:
    """A random solvable field; start and target drawn per seed unless given."""
    bounds = _bounds(cfg)
    if cfg.get("robots", 1) != 1:
        raise ConfigError(
            f"robots={cfg['robots']!r} cannot be set in scenario "
            f"{cfg['name']!r}: it has one robot; use scenario=multi for N robots"
        )
    margin = float(cfg.get("wall_margin_m", 0.4))
    xmin, ymin, xmax, ymax = bounds
    separation = float(cfg.get("min_separation_m", 0.0))
    given_start, given_target = cfg.get("start"), cfg.get("target")
    start = _point(given_start, "start", bounds, hull) if given_start is not None else None
    target = _point(given_target, "target", bounds, hull) if given_target is not None else None
    for _ in range(1000):
        s = start or (
            rng.uniform(xmin + margin, xmax - margin),
            rng.uniform(ymin + margin, ymax - margin),
        )
        t = target or (
            rng.uniform(xmin + margin, xmax - margin),
            rng.uniform(ymin + margin, ymax - margin),
        )
        if math.dist(s, t) >= separation or (start and target):
            break
    else:
        raise ConfigError(f"min_separation_m={separation} cannot fit in tank_m={list(bounds)}")
    robots = [RobotSpec(s, _facing(s, t), t)]
    movers = _movers(cfg, rng, hull, bounds)
    obstacles = _static(cfg, bounds, [(s, t)], rng, hull, movers)
    return WorldSpec(bounds, robots, obstacles, movers, _current(cfg))


@register("ring")
def ring(cfg, rng, hull) -> WorldSpec:
    """``robots`` robots on a ring, each bound for the opposite point, so all paths cross."""
    n = cfg["robots"]
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ConfigError(f"robots={n!r} must be a whole number >= 1")
    radius = max(float(cfg["ring_radius_m"]), 0.1 * n)
    side = 2 * (radius + float(cfg["tank_margin_m"]))
    bounds = (0.0, 0.0, side, side)
    c = side / 2
    phase = rng.uniform(0, 2 * math.pi)
    robots = []
    for i in range(n):
        a = phase + 2 * math.pi * i / n
        start = (c + radius * math.cos(a), c + radius * math.sin(a))
        target = (c - radius * math.cos(a), c - radius * math.sin(a))
        robots.append(RobotSpec(start, _facing(start, target), target))
    pairs = [(r.start, r.target) for r in robots]
    movers = _movers(cfg, rng, hull, bounds)
    obstacles = _static(cfg, bounds, pairs, rng, hull, movers)
    return WorldSpec(bounds, robots, obstacles, movers, _current(cfg))
