"""Sensors as a list: what every robot carries, and the observation they make together.

A sensor is a class that follows ``Sensor``: it is made from its validated parameters, the
robot's and a random stream of its own; the rig (``sandbox.sensing.rig``) refreshes it after
every control period; and it declares the observation fields (``sandbox.contract.Field``) its
``values`` fill. The sonar (``sandbox.sensing.sonar``) is the first and is always carried: its
beams lead the observation, then the contract's target and motion fields, then the other
sensors' fields in the order they are listed. With the default sensors, the sonar alone, that is
exactly ``contract.OBSERVATION``.

The sensors are chosen by name from ``conf/sensor/`` (``sensor=[sonar,compass]`` under Hydra,
``sensors=["sonar", "compass"]`` in Python). Each file there holds, under the sensor's name,
its class (``_target_``) and its parameters' defaults; the sonar's own parameters stay in
``conf/sonar/`` (``sonar=noisy``). Adding a sensor is one module with its parameters and its
class, and one file in ``conf/sensor/``.
"""

from __future__ import annotations

import dataclasses
import importlib
from collections.abc import Mapping, Sequence
from typing import Any, ClassVar, Protocol

import numpy as np

from sandbox import contract
from sandbox.config.files import load_yaml
from sandbox.config.rules import ConfigError, build, show
from sandbox.params import RobotParams

SONAR = "sonar"
"""The sensor every robot carries; its parameters are the ``sonar`` config (conf/sonar)."""


class Sensor(Protocol):
    """What the world and the env need of a sensor."""

    params_type: ClassVar[type]
    """The frozen dataclass of its parameters, validated when made (``sandbox.params.ruled``)."""
    fields: tuple[contract.Field, ...]
    """Its observation fields, in the order of the columns of ``values``."""

    def __init__(self, params: Any, robot: RobotParams, rng: np.random.Generator) -> None: ...

    @property
    def values(self) -> np.ndarray:
        """Its latest reading for every robot, (n_robots, len(fields)), in SI units."""
        ...

    def refresh(self, world: Any) -> None:
        """Read ``world`` (``sandbox.physics.world.World``) after a control period, or at its
        start."""
        ...


@dataclasses.dataclass(frozen=True)
class Mount:
    """A sensor as configured: its name in ``conf/sensor``, its class and its parameters."""

    name: str
    kind: type
    params: Any

    def build(self, robot: RobotParams, rng: np.random.Generator) -> Sensor:
        """The sensor for one world."""
        return self.kind(self.params, robot, rng)


Choice = Sequence[str | Mapping[str, Any]] | Mapping[str, Mapping[str, Any] | None]
"""A sensor set: names (``["sonar", "compass"]``), dicts that name their sensor
(``{"name": "compass", "noise_std_rad": 0.01}``), or one dict of overrides per name, as Hydra
composes ``conf/sensor`` (``{"sonar": {}, "compass": {"noise_std_rad": 0.01}}``)."""


def configure(value: Choice | None) -> tuple[Mount, ...]:
    """The sensors besides the sonar, in their order, each checked; None is the sonar alone.
    A bad name, key or value raises a one-line ``ConfigError``."""
    if value is None:
        return ()
    entries = _entries(value)
    names = [name for name, _ in entries]
    repeated = sorted({name for name in names if names.count(name) > 1})
    if repeated:
        raise ConfigError(f"sensors={show(names)} lists {repeated} more than once")
    if SONAR not in names:
        raise ConfigError(
            f"sensors={show(names)} must include {SONAR!r}: every robot carries it, and its "
            "beams lead the observation (indices 0-3 with the default four)"
        )
    mounts = []
    for name, overrides in entries:
        if name != SONAR:
            mounts.append(_mount(name, overrides))
        elif overrides:
            raise ConfigError(
                f"sensor.sonar={show(sorted(overrides))}: the sonar's parameters are the sonar "
                "config (sonar=noisy, sonar.noise_std_m=0.01), not keys of sensor.sonar"
            )
    return tuple(mounts)


def _entries(value: Any) -> list[tuple[str, dict[str, Any]]]:
    """``value`` as (name, overrides) pairs, or a one-line ``ConfigError``."""
    usage = (
        "must be a list of conf/sensor names, e.g. ['sonar', 'compass'], or a dict "
        "{name: overrides}"
    )
    if isinstance(value, Mapping):
        pairs = list(value.items())
    elif isinstance(value, list | tuple):
        pairs = []
        for entry in value:
            if isinstance(entry, Mapping) and "name" in entry:
                pairs.append((entry["name"], {k: v for k, v in entry.items() if k != "name"}))
            else:
                pairs.append((entry, {}))
    else:
        raise ConfigError(f"sensors={show(value)} {usage}")
    for name, overrides in pairs:
        if not isinstance(name, str) or not isinstance(overrides, Mapping | None):
            raise ConfigError(f"sensors={show(value)} {usage}")
    return [(name, dict(overrides or {})) for name, overrides in pairs]


def _mount(name: str, overrides: Mapping[str, Any]) -> Mount:
    """The sensor ``name`` of ``conf/sensor`` with ``overrides`` of its defaults."""
    values = {**load_yaml("sensor", name)[name], **overrides}
    target = values.pop("_target_", None)
    module, _, attribute = str(target).rpartition(".")
    try:
        kind = getattr(importlib.import_module(module), attribute)
    except (ImportError, AttributeError, ValueError):
        raise ConfigError(
            f"sensor.{name}._target_={show(target)} must name a sensor class, e.g. "
            "sandbox.sensing.compass.Compass"
        ) from None
    return Mount(name, kind, build(kind.params_type, values, f"sensor.{name}"))


def observation_fields(carried: Sequence[Sensor]) -> tuple[contract.Field, ...]:
    """The observation's fields for the sensors a world carries, the sonar first: its beams,
    the contract's target and motion fields, then every other sensor's fields in turn."""
    sonar, *others = carried
    extra = tuple(field for sensor in others for field in sensor.fields)
    fields = (*sonar.fields, *contract.NAVIGATION, *extra)
    names = [field.name for field in fields]
    repeated = sorted({name for name in names if names.count(name) > 1})
    if repeated:
        raise ConfigError(f"the sensors' observation fields {repeated} appear more than once")
    return fields
