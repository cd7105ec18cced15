"""Robot, sonar and episode parameters, read from the YAML files under ``conf/``, and the rules
every config value must meet before anything is built from it.

The YAML files are the single source of every number: the dataclasses here only give the
values names, types and allowed ranges, so the sandbox used on its own (without Hydra) and a
Hydra run see the same defaults and the same checks. A field's ``Rule`` (its metadata) says
what kind of value it takes and the range it must lie in; ``validate`` applies every rule of a
dataclass when it is made, so a value of the wrong type, a NaN, an infinity or an out-of-range
number stops with a one-line ``ConfigError`` and never reaches pymunk. numpy scalars are
accepted wherever a Python number is.

Hydra composes the tree for the entry points and hands the sandbox whole configs, taken as
they are (``complete``); ``load_yaml`` composes one file the same way for the Python API
(``parallel_env(scenario="front")``, ``agents.make("fuzzy")``), and a test holds the two
equal. The rules are dataclass field metadata rather than OmegaConf structured configs on
purpose: a structured config coerces a value before any check sees it (the string ``no``
becomes False, ``nan`` and ``inf`` become floats, ``"3"`` becomes 3) and has no ranges, so it
would let a mistyped switch through and could not name the value the user gave; a ``Rule``
sees the value as composed, refuses a string where a number or a switch is meant, and names it.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from importlib import resources
from numbers import Integral, Real
from typing import Any, TypeVar

import numpy as np
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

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


def checked(rules: Mapping[str, Rule], where: str, **values: Any) -> list[Any]:
    """Each keyword's value checked by its rule in ``rules``, in the order given; keys in the
    messages read ``<where>.<name>`` (e.g. ``agent.cruise_speed``)."""
    return [rules[name].check(value, f"{where}.{name}") for name, value in values.items()]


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


def load_yaml(group: str, name: str, values: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Return ``conf/<group>/<name>.yaml`` as a dict, composed as ``hydra.compose`` composes it
    (``tests/test_config.py`` holds the two equal for every file of ``conf/`` this can load),
    with ``values`` (plain values of its keys) in place before its interpolations are resolved:
    a key that names a job's top-level key (``checkpoint: ${checkpoint}``) takes the one given.

    This is the sandbox's loader for use without Hydra (``parallel_env(scenario="front")``,
    ``agents.make("fuzzy")``); under Hydra the composed values arrive whole and no file is read
    again. It takes the defaults-list forms the tree's plain configs use, merged in list order
    as Hydra merges them (nested dicts key by key, lists replaced; the file's own keys last, or
    where ``_self_`` stands): ``- base`` or ``- base/name@_here_`` (a config of the same group,
    at this level) and ``- /other_group: name`` (that config, under the key ``other_group``).
    A file that needs Hydra itself (an ``override`` entry, a resolver only Hydra registers, a
    key of the whole job) raises a one-line ``ConfigError`` saying so.
    """
    where = f"conf/{group}/{name}.yaml"
    node = _compose(group, name)
    for key, value in (values or {}).items():
        node[key] = value
    try:
        return OmegaConf.to_container(node, resolve=True)
    except OmegaConfBaseException as error:
        reason = str(error).splitlines()[0]
        raise ConfigError(f"{where} needs Hydra to compose it ({reason})") from None


def _compose(group: str, name: str) -> DictConfig:
    """``conf/<group>/<name>.yaml`` with its defaults list merged in, interpolations unresolved
    (they are resolved once, on the whole, as Hydra does)."""
    if not isinstance(name, str):
        raise ConfigError(f"{group}={show(name)} must be the name of a conf/{group}/*.yaml")
    path = resources.files("conf") / group / f"{name}.yaml"
    if not path.is_file():
        choices = config_names(group)
        raise ConfigError(f"{group}={name!r} is unknown; choose one of {choices}")
    where = f"conf/{group}/{name}.yaml"
    node = OmegaConf.create(path.read_text())
    defaults = list(node.pop("defaults", []))
    if "_self_" not in defaults:
        defaults.append("_self_")
    folder = f"{group}/{name}".rpartition("/")[0]  # what a relative entry is relative to
    return OmegaConf.merge(
        *(_default(entry, folder, where) if entry != "_self_" else node for entry in defaults)
    )


def _default(entry: Any, folder: str, where: str) -> DictConfig:
    """One entry of the defaults list of ``where`` (a file in ``conf/<folder>``) as the config
    it merges in (see ``load_yaml``)."""
    if isinstance(entry, str) and not entry.startswith(("override ", "optional ", "/")):
        base, _, package = entry.partition("@")
        if package in ("", "_here_") and (package or "/" not in base):
            return _compose(folder, base)
    elif isinstance(entry, Mapping) and len(entry) == 1:
        ((other, choice),) = entry.items()
        if other.startswith("/") and "@" not in other and isinstance(choice, str):
            return OmegaConf.create({other[1:]: _compose(other[1:], choice)})
    raise ConfigError(f"{where}: defaults entry {show(entry)} needs Hydra to compose it")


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
    period_s: float = ruled(ge=1e-3, le=10, unit="s")  # a ping's echo takes ~1 ms in water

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


WEIGHT = {"ge": -1e6, "le": 1e6}
"""The range of a reward weight: any finite number of sensible size."""


@dataclasses.dataclass(frozen=True)
class RewardWeights:
    """The reward's terms (``conf/env/default.yaml`` ``reward``; the env's docstring says what
    each counts)."""

    progress_per_m: float = ruled(**WEIGHT, unit="per m")
    contact: float = ruled(**WEIGHT, unit="per contact")
    arrival: float = ruled(**WEIGHT)
    time_per_s: float = ruled(**WEIGHT, unit="per s")
    in_contact_per_s: float = ruled(**WEIGHT, unit="per s")
    clearance_per_s: float = ruled(**WEIGHT, unit="per s")
    clearance_margin_m: float = ruled(gt=0, le=10, unit="m")

    def __post_init__(self) -> None:
        validate(self, "reward")


@dataclasses.dataclass(frozen=True)
class EpisodeSettings:
    """The env's stepping and episode keys (``conf/env/default.yaml``), every one given;
    ``reward`` becomes a plain dict of the checked ``RewardWeights``. ``max_time_s`` null in
    the file means the scenario's own limit: the env fills it in before this is made."""

    control_period_s: float = ruled(ge=1e-3, le=10, unit="s")
    substeps: int = ruled(kind=int, ge=1, le=1000)
    collision_slop_m: float = ruled(gt=0, le=0.1, unit="m")
    solver_iterations: int = ruled(kind=int, ge=1, le=1000)
    max_time_s: float = ruled(gt=0, unit="s")
    arrival_tolerance_m: float = ruled(ge=0.005, unit="m; at most the tank's diagonal")
    terminate_on_collision: bool = ruled(kind=bool)
    forcing: str  # checked against sandbox.world.FORCING by the env
    normalize_obs: bool = ruled(kind=bool)
    reward: Mapping[str, float]

    def __post_init__(self) -> None:
        if self.max_time_s is None:
            raise ConfigError(
                "max_time_s=None: the scenario has no max_time_s of its own; give max_time_s, "
                "a finite number > 0 (s)"
            )
        validate(self, "")
        if not isinstance(self.reward, Mapping):
            names = [field.name for field in dataclasses.fields(RewardWeights)]
            raise ConfigError(f"reward={show(self.reward)} must be a dict of weights {names}")
        weights = build(RewardWeights, self.reward, "reward")
        object.__setattr__(self, "reward", dataclasses.asdict(weights))


def complete(cls: type, values: Any) -> bool:
    """Whether ``values`` is a mapping that gives every field of dataclass ``cls``: a config
    Hydra has composed, which is taken as it is, with no file read again."""
    names = {field.name for field in dataclasses.fields(cls)}
    return isinstance(values, Mapping) and names <= set(values)


def episode_settings(**overrides: Any) -> EpisodeSettings:
    """The episode settings: ``overrides`` as they are when they give every key with the whole
    ``reward`` (the env config Hydra composed); else laid over ``conf/env/default.yaml``, a
    partial ``reward`` dict key by key (the Python API's defaults)."""
    names = sorted(field.name for field in dataclasses.fields(EpisodeSettings))
    unknown = sorted(map(str, set(overrides) - set(names)))
    if unknown:
        raise ConfigError(f"unknown env argument(s) {unknown}; allowed: {names}")
    if not (complete(EpisodeSettings, overrides) and complete(RewardWeights, overrides["reward"])):
        defaults = load_yaml("env", "default")
        reward = overrides.get("reward", {})
        if isinstance(reward, Mapping):
            overrides = {**overrides, "reward": {**defaults["reward"], **reward}}
        overrides = {**defaults, **overrides}
    return build(EpisodeSettings, overrides, "env")


def robot_params(name: str = "sur", **overrides: Any) -> RobotParams:
    """Robot parameters from ``conf/robot/<name>.yaml`` with keyword overrides, or from the
    overrides alone when they give every key (a composed config)."""
    return build(RobotParams, _over(RobotParams, "robot", name, overrides), "robot")


def sonar_params(name: str = "us1000", **overrides: Any) -> SonarParams:
    """Sonar parameters from ``conf/sonar/<name>.yaml`` with keyword overrides, or from the
    overrides alone when they give every key (a composed config)."""
    return build(SonarParams, _over(SonarParams, "sonar", name, overrides), "sonar")


def _over(cls: type, group: str, name: str, overrides: dict[str, Any]) -> dict[str, Any]:
    """``overrides`` when ``complete``, else laid over ``conf/<group>/<name>.yaml``."""
    return overrides if complete(cls, overrides) else {**load_yaml(group, name), **overrides}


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
