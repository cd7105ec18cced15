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
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from sandbox.config.files import load_yaml
from sandbox.config.rules import ConfigError, Rule, show
from sandbox.config.rules import build as build_params
from sandbox.physics.motion import make_script
from sandbox.physics.shapes import make_obstacle
from sandbox.physics.world import MoverSpec, RobotSpec, WorldSpec
from sandbox.scenarios.obstacle_fields import COUNT, FieldSpec, random_field

Builder = Callable[[dict[str, Any], np.random.Generator, float], WorldSpec]
BUILDERS: dict[str, Builder] = {}

# Keys a user may override from the command line or the env's keyword arguments.
OVERRIDES = ("obstacles", "obstacle_speed", "robots", "target", "start")

MAX_SPEED_M_S = 1.0
"""Fastest mover and water current (m/s): the env's bound on velocities in its state and
observations (ten times the robot's top speed). A kinematic mover at that speed moves 2 cm per
20 ms physics step, well under a hull's radius, so contacts are still resolved."""

MAX_TANK_M = 100.0
"""Longest tank side (m): the solvability check's occupancy grid has 2 cm cells."""

SPEED = Rule(ge=0, le=MAX_SPEED_M_S, unit="m/s")
ROBOTS = Rule(int, ge=1, le=1000)
POINT = Rule(length=2, unit="m")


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
    elif isinstance(scenario, Mapping):
        cfg = dict(scenario)
        cfg.setdefault("name", "custom")
    else:
        raise ConfigError(
            f"scenario={show(scenario)} must be a conf/scenario name or a scenario config dict"
        )
    if cfg.get("builder") not in BUILDERS:
        raise ConfigError(
            f"scenario {cfg['name']!r}: builder={cfg.get('builder')!r} is unknown; "
            f"choose one of {sorted(BUILDERS)}"
        )
    for key, value in overrides.items():
        if key not in OVERRIDES:
            raise ConfigError(f"scenario override {key!r} is unknown; allowed: {list(OVERRIDES)}")
        if value is not None:
            cfg[key] = _override(key, value, cfg)
    return cfg


def _override(key: str, value: Any, cfg: dict[str, Any]) -> Any:
    """A top-level override checked for its kind, and refused where the scenario would
    ignore it: a mover speed without movers (the ring's own starts and targets are refused by
    its builder)."""
    if key == "obstacles":
        return value if isinstance(value, list | tuple) else _obstacle_count({key: value})
    if key == "obstacle_speed":
        if not mover_entries(cfg):
            raise ConfigError(
                f"obstacle_speed={show(value)} cannot be set in scenario {cfg['name']!r}: "
                "it has no moving obstacles"
            )
        return SPEED.check(value, key)
    if key == "robots":
        return ROBOTS.check(value, key)
    return list(POINT.check(value, key))


def build(cfg: dict[str, Any], rng: np.random.Generator, hull_radius_m: float) -> WorldSpec:
    """Lay out the world of one episode."""
    return BUILDERS[cfg["builder"]](cfg, rng, hull_radius_m)


def _point(value: Any, key: str, bounds, margin: float) -> tuple[float, float]:
    try:
        x, y = POINT.check(value, key)
    except ConfigError:
        raise ConfigError(f"{key}={show(value)} must be a point [x, y] of finite metres") from None
    xmin, ymin, xmax, ymax = bounds
    if 2 * margin > min(xmax - xmin, ymax - ymin):
        raise ConfigError(
            f"{key}=[{x:g}, {y:g}]: a robot of hull radius {margin:g} m does not fit in the "
            f"{xmax - xmin:g} m x {ymax - ymin:g} m tank; use a smaller robot.radius_m"
        )
    if not (xmin + margin <= x <= xmax - margin and ymin + margin <= y <= ymax - margin):
        raise ConfigError(
            f"{key}=[{x:g}, {y:g}] is outside the tank: allowed x in [{xmin + margin:g}, "
            f"{xmax - margin:g}], y in [{ymin + margin:g}, {ymax - margin:g}] (m)"
        )
    return x, y


def _bounds(cfg) -> tuple[float, float, float, float]:
    xmin, ymin, xmax, ymax = Rule(length=4, unit="m").check(cfg["tank_m"], "tank_m")
    if not (0 < xmax - xmin <= MAX_TANK_M and 0 < ymax - ymin <= MAX_TANK_M):
        raise ConfigError(
            f"tank_m={show(cfg['tank_m'])} must be [xmin, ymin, xmax, ymax] (m), "
            f"max > min, each side at most {MAX_TANK_M:g} m"
        )
    return xmin, ymin, xmax, ymax


def _obstacle_count(cfg) -> int:
    count = cfg.get("obstacles", 0)
    try:
        return COUNT.check(count, "obstacles")
    except ConfigError:
        raise ConfigError(
            f"obstacles={show(count)} must be a whole number in [0, {COUNT.le:g}], or a list "
            "of shapes"
        ) from None


def _number(cfg, key: str, default: float = 0.0, prefix: str = "", **rule: Any) -> float:
    """``cfg[key]`` (or ``default``) as a finite number inside ``rule``'s range."""
    return Rule(**rule).check(cfg.get(key, default), prefix + key)


def _is_clear(obstacles: list, points, hull: float) -> bool:
    """Whether every point is farther than ``hull`` from every obstacle's surface."""
    return all(
        float(ob.distance(np.float64(x), np.float64(y))) > hull
        for ob in obstacles
        for x, y in points
    )


def _clear(obstacles: list, points, hull: float) -> None:
    """Refuse an explicit obstacle that covers a start or a target, inflated by the hull (and,
    for a start, by its jitter, the point's margin): the robot would begin inside it or never
    arrive. ``points`` are (what, (x, y), margin) triples."""
    for ob in obstacles:
        for what, (x, y), margin in points:
            gap = float(ob.distance(np.float64(x), np.float64(y)))
            if gap <= hull + margin:
                raise ConfigError(
                    f"obstacle {show(_shape_values(ob))} overlaps the {what} [{x:g}, {y:g}]: its "
                    f"surface is {gap:.3g} m away, within the hull radius {hull:g} m"
                    + (f" plus the start jitter {margin:.3g} m" if margin else "")
                )


def _shape_values(ob) -> list[float]:
    return [ob.x, ob.y, ob.r] if hasattr(ob, "r") else [ob.x, ob.y, 2 * ob.hw, 2 * ob.hh]


def _explicit(cfg) -> list | None:
    """The config's own list of static obstacles, or None when they are drawn at random."""
    spec = cfg.get("obstacles", [])
    if not isinstance(spec, list | tuple):
        return None
    for entry in spec:
        if not isinstance(entry, Mapping):
            raise ConfigError(
                f"obstacle {show(entry)} must be {{circle: [x, y, r]}} or "
                "{rect: [x, y, w, h(, angle_deg)]}"
            )
    return [make_obstacle(dict(o)) for o in spec]


def _static(cfg, bounds, pairs, rng, hull, movers: list[MoverSpec]) -> list:
    """The static obstacles: the config's list, or a random field clear of the starts, the
    targets and the movers' waypoint paths (kinematic movers would pass through obstacles)."""
    explicit = _explicit(cfg)
    if explicit is not None:
        return explicit
    field = build_params(
        FieldSpec, {"count": _obstacle_count(cfg), **_table(cfg, "field")}, "scenario.field"
    )
    return random_field(field, bounds, pairs, rng, hull, _path_points(movers))


def _table(cfg, key: str) -> dict[str, Any]:
    """``cfg[key]`` as a dict (empty if absent or null), or a one-line error."""
    value = cfg.get(key) or {}
    if not isinstance(value, Mapping):
        raise ConfigError(f"{key}={show(value)} must be a dict of settings")
    return dict(value)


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


def mover_entries(cfg) -> list:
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
    movers_cfg = mover_entries(cfg)
    speed = SPEED.check(cfg.get("obstacle_speed", 0.0), "obstacle_speed") if movers_cfg else 0.0
    delay_max = _number(_table(cfg, "jitter"), "mover_delay_s", ge=0, le=3600, unit="s")
    movers = []
    for k, entry in enumerate(movers_cfg):
        if not isinstance(entry, Mapping):
            raise ConfigError(f"movers[{k}]={show(entry)} must be a dict with start and motion")
        params = dict(entry)
        start = _point(params.pop("start", None), f"movers[{k}].start", bounds, 0.0)
        radius = Rule(gt=0, le=5, unit="m").check(params.pop("radius_m", hull), "radius_m")
        kind = params.pop("motion", None)
        drift = Rule(bool).check(params.pop("drift", False), f"movers[{k}].drift")
        for key in ("a", "b"):
            if key in params:
                params[key] = _point(params[key], f"movers[{k}].{key}", bounds, 0.0)
        if "points" in params:
            points = params["points"] if isinstance(params["points"], list | tuple) else [None]
            params["points"] = [
                _point(q, f"movers[{k}].points[{j}]", bounds, 0.0) for j, q in enumerate(points)
            ]
        for key, rule in (("heading_deg", Rule(ge=-360, le=360)), ("delay_s", Rule(ge=0))):
            if key in params:
                params[key] = rule.check(params[key], f"movers[{k}].{key}")
        params.setdefault("delay_s", rng.uniform(0.0, delay_max) if delay_max else 0.0)
        movers.append(MoverSpec(start, make_script(kind, speed, **params), radius, drift))
    return movers


def _current(cfg) -> tuple[float, float]:
    """The uniform water current (world frame, m/s) from ``current: {speed_m_s, heading_deg}``."""
    current = _table(cfg, "current")
    speed = _number(current, "speed_m_s", ge=0, le=MAX_SPEED_M_S, unit="m/s", prefix="current.")
    heading = math.radians(_number(current, "heading_deg", ge=-360, le=360, prefix="current."))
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


def _jitter(cfg) -> tuple[float, float]:
    """The per-seed jitter of the start (m) and of the heading (deg)."""
    jitter = _table(cfg, "jitter")
    start = _number(jitter, "start_m", ge=0, le=1, unit="m", prefix="jitter.")
    heading = _number(jitter, "heading_deg", ge=0, le=180, unit="deg", prefix="jitter.")
    return start, heading


@register("fixed")
def fixed(cfg, rng, hull) -> WorldSpec:
    """Starts, targets and movers where the config puts them, jittered per seed."""
    bounds = _bounds(cfg)
    jitter_m, jitter_deg = _jitter(cfg)
    robots, nominal = [], []
    entries = cfg["robots"]
    if not isinstance(entries, list | tuple):
        raise ConfigError(
            f"robots={entries!r} cannot be set in scenario {cfg['name']!r}: it "
            "places its robots itself; use scenario=multi for N robots"
        )
    if cfg.get("target") is not None or cfg.get("start") is not None:
        # The first robot's start and target; the others keep theirs.
        given = {k: cfg[k] for k in ("start", "target") if cfg.get(k) is not None}
        entries = [{**entries[0], **given}, *entries[1:]]
    offset = _number(cfg, "start_lateral_offset_m", ge=-1, le=1, unit="m")
    for i, entry in enumerate(entries):
        target = _point(entry["target"], f"robots[{i}].target", bounds, hull)
        start = _point(entry["start"], f"robots[{i}].start", bounds, hull)
        start = _point(_beside(start, target, offset), f"robots[{i}].start", bounds, hull)
        nominal += [("start", start, jitter_m * math.sqrt(2)), ("target", target, 0.0)]
        dx, dy = rng.uniform(-1, 1, 2) * jitter_m
        start = (start[0] + dx, start[1] + dy)
        heading = Rule(ge=-360, le=360, optional=True).check(
            entry.get("heading_deg"), f"robots[{i}].heading_deg"
        )
        psi = _facing(start, target) if heading is None else math.radians(heading)
        psi += math.radians(rng.uniform(-1, 1) * jitter_deg)
        robots.append(RobotSpec(start, psi, target))
    pairs = [(r.start, r.target) for r in robots]
    movers = _movers(cfg, rng, hull, bounds)
    obstacles = _static(cfg, bounds, pairs, rng, hull, movers)
    if _explicit(cfg) is not None:
        _clear(obstacles, nominal, hull)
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
    margin = _number(cfg, "wall_margin_m", 0.4, ge=0, unit="m")
    xmin, ymin, xmax, ymax = bounds
    if not (2 * margin < xmax - xmin and 2 * margin < ymax - ymin):
        raise ConfigError(f"wall_margin_m={margin:g} leaves no room in tank_m={list(bounds)}")
    separation = _number(cfg, "min_separation_m", ge=0, unit="m")
    given_start, given_target = cfg.get("start"), cfg.get("target")
    start = _point(given_start, "start", bounds, hull) if given_start is not None else None
    target = _point(given_target, "target", bounds, hull) if given_target is not None else None
    explicit = _explicit(cfg)
    for given, what in ((start, "start"), (target, "target")):
        if explicit and given:
            _clear(explicit, [(what, given, 0.0)], hull)
    for _ in range(1000):
        s = start or (
            rng.uniform(xmin + margin, xmax - margin),
            rng.uniform(ymin + margin, ymax - margin),
        )
        t = target or (
            rng.uniform(xmin + margin, xmax - margin),
            rng.uniform(ymin + margin, ymax - margin),
        )
        if explicit and not _is_clear(explicit, [s, t], hull):
            continue  # a drawn start or target inside an obstacle of the config's list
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
    for key in ("start", "target"):
        if cfg.get(key) is not None:
            raise ConfigError(
                f"{key}={show(cfg[key])} cannot be set in scenario {cfg['name']!r}: it puts "
                "every start and target on its ring; use scenario=random or front for one robot"
            )
    n = ROBOTS.check(cfg["robots"], "robots")
    radius = max(_number(cfg, "ring_radius_m", gt=0, le=MAX_TANK_M / 2, unit="m"), 0.1 * n)
    side = 2 * (radius + _number(cfg, "tank_margin_m", ge=hull, le=MAX_TANK_M / 2, unit="m"))
    if side > MAX_TANK_M:
        raise ConfigError(
            f"robots={n}: the ring ({radius:g} m radius) needs a {side:g} m tank; "
            f"at most {MAX_TANK_M:g} m (about {int(MAX_TANK_M / 0.2) - 6} robots)"
        )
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
    if _explicit(cfg) is not None:  # every seed's starts and targets lie on the ring
        angles = np.linspace(0, 2 * math.pi, 720, endpoint=False)
        circle = [
            (
                "ring of starts and targets",
                (c + radius * math.cos(a), c + radius * math.sin(a)),
                0.0,
            )
            for a in angles
        ]
        _clear(obstacles, circle, hull)
    return WorldSpec(bounds, robots, obstacles, movers, _current(cfg))
