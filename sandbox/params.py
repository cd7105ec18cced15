"""Robot, sonar and episode parameters, read from the YAML files under ``conf/``, and the rules
every config value must meet before anything is built from it.

The YAML files are the single source of every number: the dataclasses here only give the
values names, types and allowed ranges, so the sandbox used on its own (without Hydra) and a
Hydra run see the same defaults and the same checks. A field's ``Rule`` (its metadata) says
what kind of value it takes and the range it must lie in; ``validate`` applies every rule of a
dataclass when it is made, so a value of the wrong type, a NaN, an infinity or an out-of-range
number stops with a one-line ``ConfigError`` and never reaches pymunk. numpy scalars are
accepted wherever a Python number is.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from importlib import resources
from numbers import Integral, Real
from typing import Any, TypeVar

import numpy as np
from omegaconf import OmegaConf

T = TypeVar("T")


class ConfigError(ValueError):
    """A user-supplied setting is out of range or unknown; the message is one line."""


def show(value: Any) -> str:
    """``value`` as the error messages print it: numbers in short form, strings quoted."""
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, list | tuple):
        return f"[{', '.join(show(v) for v in value)}]"
    return repr(value)


@dataclasses.dataclass(frozen=True)
class Rule:
    """What a config value must be: a ``kind`` (float, int or bool), for numbers an interval
    (``ge``/``gt`` below, ``le``/``lt`` above; None = unbounded, but always finite), a unit for
    the message, ``length`` for a list of such values, ``optional`` if None is allowed."""

    kind: type = float
    ge: float | None = None
    gt: float | None = None
    le: float | None = None
    lt: float | None = None
    unit: str = ""
    length: int | None = None
    optional: bool = False

    def describe(self) -> str:
        """What is allowed, as the error message says it."""
        if self.kind is bool:
            return "true or false"
        what = "a whole number" if self.kind is int else "a finite number"
        low = (f"[{self.ge:g}", f">= {self.ge:g}") if self.ge is not None else None
        low = (f"({self.gt:g}", f"> {self.gt:g}") if self.gt is not None else low
        high = (f"{self.le:g}]", f"<= {self.le:g}") if self.le is not None else None
        high = (f"{self.lt:g})", f"< {self.lt:g}") if self.lt is not None else high
        if low and high:
            what += f" in {low[0]}, {high[0]}"
        elif low or high:
            what += f" {(low or high)[1]}"
        if self.unit:
            what += f" ({self.unit})"
        if self.length is not None:
            what = f"a list of {self.length} values, each {what}"
        return what + (", or null" if self.optional else "")

    def check(self, value: Any, key: str) -> Any:
        """``value`` as a plain Python value of this rule's kind, or a one-line ``ConfigError``
        naming ``key``, the value and what is allowed."""
        if value is None and self.optional:
            return None
        if self.length is not None:
            if isinstance(value, str | bytes) or not hasattr(value, "__len__"):
                raise ConfigError(f"{key}={show(value)} must be {self.describe()}")
            if len(value) != self.length:
                raise ConfigError(f"{key}={show(list(value))} must be {self.describe()}")
            item = dataclasses.replace(self, length=None, optional=False)
            try:
                return tuple(item.check(v, key) for v in value)
            except ConfigError:
                raise ConfigError(f"{key}={show(list(value))} must be {self.describe()}") from None
        plain = self._plain(value)
        if plain is None or not self._inside(plain):
            raise ConfigError(f"{key}={show(value)} must be {self.describe()}")
        return plain

    def _plain(self, value: Any) -> Any:
        """The value as bool, int or finite float, or None if it is not of this kind."""
        if self.kind is bool:
            return bool(value) if isinstance(value, bool | np.bool_) else None
        if isinstance(value, bool | np.bool_):
            return None
        if self.kind is int:
            return int(value) if isinstance(value, Integral) else None
        if isinstance(value, Real):
            number = float(value)
            return number if math.isfinite(number) else None
        return None

    def _inside(self, x: Any) -> bool:
        if self.kind is bool:
            return True
        return not (
            (self.ge is not None and x < self.ge)
            or (self.gt is not None and x <= self.gt)
            or (self.le is not None and x > self.le)
            or (self.lt is not None and x >= self.lt)
        )


def ruled(default: Any = dataclasses.MISSING, **rule: Any) -> Any:
    """A dataclass field with a ``Rule`` (see ``Rule`` for the keywords)."""
    return dataclasses.field(default=default, metadata={"rule": Rule(**rule)})


def validate(instance: Any, where: str) -> None:
    """Apply every field's ``Rule`` to a (frozen) dataclass instance, replacing each value with
    its plain checked form; keys in messages read ``<where>.<field>`` (or the bare field)."""
    for field in dataclasses.fields(instance):
        rule = field.metadata.get("rule")
        if rule is not None:
            key = f"{where}.{field.name}" if where else field.name
            object.__setattr__(instance, field.name, rule.check(getattr(instance, field.name), key))


def config_names(group: str) -> list[str]:
    """The names of the configs in ``conf/<group>/`` (its ``*.yaml`` files), sorted."""
    files = (resources.files("conf") / group).iterdir()
    return sorted(p.name[: -len(".yaml")] for p in files if p.name.endswith(".yaml"))


def load_yaml(group: str, name: str) -> dict[str, Any]:
    """Return ``conf/<group>/<name>.yaml`` as a dict, resolving the two defaults-list forms the
    tree uses, as Hydra would: ``- base`` (another config of the same group, merged under this
    one) and ``- /other_group: name`` (that config, nested under the key ``other_group``)."""
    if not isinstance(name, str):
        raise ConfigError(f"{group}={show(name)} must be the name of a conf/{group}/*.yaml")
    path = resources.files("conf") / group / f"{name}.yaml"
    if not path.is_file():
        choices = config_names(group)
        raise ConfigError(f"{group}={name!r} is unknown; choose one of {choices}")
    node = OmegaConf.to_container(OmegaConf.create(path.read_text()), resolve=True)
    merged: dict[str, Any] = {}
    for base in node.pop("defaults", []):
        if isinstance(base, dict):
            ((other, choice),) = base.items()
            merged[other.lstrip("/")] = load_yaml(other.lstrip("/"), choice)
        elif base != "_self_":
            merged.update(load_yaml(group, base))
    merged.update(node)
    return merged


def build(cls: type[T], values: Mapping[str, Any], where: str) -> T:
    """Make dataclass ``cls`` from ``values``, naming any unknown or missing key in a one-line
    error; the class's own rules then check every value."""
    fields = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(map(str, set(values) - fields))
    if unknown:
        raise ConfigError(f"{where}: unknown key(s) {unknown}; allowed: {sorted(fields)}")
    required = {
        f.name
        for f in dataclasses.fields(cls)
        if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
    }
    missing = sorted(required - set(values))
    if missing:
        raise ConfigError(f"{where}: missing key(s) {missing}")
    return cls(**values)


@dataclasses.dataclass(frozen=True)
class RobotParams:
    """The SUR's horizontal-plane model (Eq. 8, parameters of Eq. 10-12) and jet limits.

    The ranges keep every value physical and far from what makes pymunk abort (a body of zero
    or negative mass or moment) or the integration overflow; they are generous: a 1 g to 10 t
    body, up to 64 jets.
    """

    radius_m: float = ruled(gt=0, le=5, unit="m")
    mass_kg: float = ruled(ge=1e-3, le=1e4, unit="kg")
    added_mass_kg: float = ruled(ge=1e-3, le=1e4, unit="kg")
    inertia_kgm2: float = ruled(ge=1e-6, le=1e4, unit="kg m^2")
    added_inertia_kgm2: float = ruled(ge=0, le=1e4, unit="kg m^2")
    linear_damping_ns_per_m: float = ruled(ge=1e-6, le=1e4, unit="N s/m")
    yaw_damping_nms: float = ruled(ge=1e-6, le=1e4, unit="N m s")
    quadratic_damping_ns2_per_m2: float = ruled(ge=0, le=1e4, unit="N s^2/m^2")
    quadratic_yaw_damping_nms2: float = ruled(ge=0, le=1e4, unit="N m s^2")
    n_jets: int = ruled(kind=int, ge=1, le=64)
    jet_thrust_n: float = ruled(gt=0, le=1e4, unit="N")
    yaw_arm_m: float = ruled(gt=0, le=10, unit="m")
    friction: float = ruled(ge=0, le=10)
    elasticity: float = ruled(ge=0, le=1)

    def __post_init__(self) -> None:
        validate(self, "robot")

    @property
    def surge_mass_kg(self) -> float:
        """Rigid plus added mass, m - X_u' (Eq. 4)."""
        return self.mass_kg + self.added_mass_kg

    @property
    def yaw_inertia_kgm2(self) -> float:
        """Rigid plus added yaw inertia, I_z - N_r' (Eq. 4)."""
        return self.inertia_kgm2 + self.added_inertia_kgm2

    @property
    def max_surge_n(self) -> float:
        """Largest surge force X the jets give."""
        return self.n_jets * self.jet_thrust_n

    @property
    def max_yaw_nm(self) -> float:
        """Largest yaw moment N the jets give."""
        return self.max_surge_n * self.yaw_arm_m

    @property
    def top_speed_m_s(self) -> float:
        """Steady surge speed at full thrust: root of X_max = D u + D_q u^2."""
        return _steady(
            self.max_surge_n, self.linear_damping_ns_per_m, self.quadratic_damping_ns2_per_m2
        )

    @property
    def top_yaw_rate_rad_s(self) -> float:
        """Steady yaw rate at full yaw moment."""
        return _steady(self.max_yaw_nm, self.yaw_damping_nms, self.quadratic_yaw_damping_nms2)


def _steady(force: float, linear: float, quadratic: float) -> float:
    if quadratic == 0:
        return force / linear
    return (-linear + math.sqrt(linear * linear + 4 * quadratic * force)) / (2 * quadratic)


MOUNT = Rule(ge=-180, le=180, unit="deg")
MAX_BEAMS = 64


@dataclasses.dataclass(frozen=True)
class SonarParams:
    """Ultrasonic ranging (Sec. 2.3): one beam per ``mount_deg`` entry, four by default (see
    ``conf/sonar/us1000.yaml`` for the values; ``sandbox.sonar`` for what another count of
    beams means to the observation)."""

    mount_deg: tuple[float, ...]  # 1 to MAX_BEAMS angles, each checked by MOUNT
    max_range_m: float = ruled(gt=0, le=100, unit="m")
    min_range_m: float = ruled(ge=0, le=100, unit="m")
    aperture_deg: float = ruled(ge=0, lt=180, unit="deg")
    rays: int = ruled(kind=int, ge=1, le=64)
    max_incidence_deg: float | None = ruled(gt=0, le=90, unit="deg", optional=True)
    noise_std_m: float = ruled(ge=0, le=10, unit="m")
    dropout_prob: float = ruled(ge=0, lt=1)
    period_s: float = ruled(gt=0, le=10, unit="s")

    def __post_init__(self) -> None:
        object.__setattr__(self, "mount_deg", _beams(self.mount_deg))
        validate(self, "sonar")
        if not self.min_range_m < self.max_range_m:
            raise ConfigError(
                f"sonar.min_range_m={self.min_range_m:g} must be in "
                f"[0, max_range_m={self.max_range_m:g}) (m)"
            )


def _beams(value: Any) -> tuple[float, ...]:
    """``sonar.mount_deg`` as a tuple of 1 to ``MAX_BEAMS`` checked angles, or a one-line
    ``ConfigError``."""
    allowed = f"a list of 1 to {MAX_BEAMS} beam angles, each {MOUNT.describe()}"
    if isinstance(value, str | bytes | Mapping) or not hasattr(value, "__len__"):
        raise ConfigError(f"sonar.mount_deg={show(value)} must be {allowed}")
    if not 1 <= len(value) <= MAX_BEAMS:
        raise ConfigError(f"sonar.mount_deg={show(list(value))} must be {allowed}")
    try:
        return tuple(MOUNT.check(v, "sonar.mount_deg") for v in value)
    except ConfigError:
        raise ConfigError(f"sonar.mount_deg={show(list(value))} must be {allowed}") from None


@dataclasses.dataclass(frozen=True)
class EpisodeSettings:
    """The env's stepping and episode keys (``conf/env/default.yaml``); ``reward`` is merged
    into the file's own weights, so a partial dict changes only the keys it names."""

    control_period_s: float = ruled(ge=1e-3, le=10, unit="s")
    substeps: int = ruled(kind=int, ge=1, le=1000)
    collision_slop_m: float = ruled(gt=0, le=0.1, unit="m")
    solver_iterations: int = ruled(kind=int, ge=1, le=1000)
    max_time_s: float = ruled(gt=0, unit="s")
    arrival_tolerance_m: float = ruled(ge=0.005, unit="m; at most the tank's diagonal")
    terminate_on_collision: bool = ruled(kind=bool)
    forcing: str  # checked against sandbox.world.FORCING by the env
    normalize_obs: bool = ruled(kind=bool)
    reward: Mapping[str, float] = dataclasses.field(default_factory=dict)

    def __post_init__(self) -> None:
        validate(self, "")
        defaults = load_yaml("env", "default")["reward"]
        given = self.reward
        if not isinstance(given, Mapping):
            raise ConfigError(f"reward={show(given)} must be a dict of weights {sorted(defaults)}")
        unknown = sorted(map(str, set(given) - set(defaults)))
        if unknown:
            raise ConfigError(f"reward: unknown key(s) {unknown}; allowed: {sorted(defaults)}")
        weight = Rule(ge=-1e6, le=1e6)
        rules = {"clearance_margin_m": Rule(gt=0, le=10, unit="m")}
        merged = {
            k: rules.get(k, weight).check(given.get(k, v), f"reward.{k}")
            for k, v in defaults.items()
        }
        object.__setattr__(self, "reward", merged)


def episode_settings(**overrides: Any) -> EpisodeSettings:
    """The episode settings of ``conf/env/default.yaml`` with keyword overrides."""
    settings = load_yaml("env", "default")
    unknown = sorted(map(str, set(overrides) - set(settings)))
    if unknown:
        raise ConfigError(f"unknown env argument(s) {unknown}; allowed: {sorted(settings)}")
    return build(EpisodeSettings, {**settings, **overrides}, "env")


def robot_params(name: str = "sur", **overrides: Any) -> RobotParams:
    """Robot parameters from ``conf/robot/<name>.yaml`` with keyword overrides."""
    return build(RobotParams, {**load_yaml("robot", name), **overrides}, "robot")


def sonar_params(name: str = "us1000", **overrides: Any) -> SonarParams:
    """Sonar parameters from ``conf/sonar/<name>.yaml`` with keyword overrides."""
    return build(SonarParams, {**load_yaml("sonar", name), **overrides}, "sonar")


def _split(
    value: str | Mapping[str, Any] | None, default: str, group: str
) -> tuple[str, dict[str, Any]]:
    """``"noisy"`` -> (noisy, {}); ``{"name": "noisy", "noise_std_m": 0.01}`` -> (noisy, the
    overrides); ``{"noise_std_m": 0.01}`` or a whole composed config -> (the default, its keys)."""
    if value is None or isinstance(value, str):
        return value or default, {}
    if not isinstance(value, Mapping):
        raise ConfigError(
            f"{group}={show(value)} must be a conf/{group} name or a dict of overrides"
        )
    values = dict(value)
    return values.pop("name", default), values


def robot_from(value: str | Mapping[str, Any] | None) -> RobotParams:
    """Robot parameters from a config name, a dict of overrides, or a composed config."""
    name, overrides = _split(value, "sur", "robot")
    return robot_params(name, **overrides)


def sonar_from(value: str | Mapping[str, Any] | None) -> SonarParams:
    """Sonar parameters from a config name, a dict of overrides, or a composed config."""
    name, overrides = _split(value, "us1000", "sonar")
    return sonar_params(name, **overrides)
