"""Robot, sonar and episode parameters, read from the YAML files under ``conf/`` and checked by
their fields' rules (``sandbox.config``).

The dataclasses only give the values names, types and allowed ranges: the numbers live in
``conf/robot``, ``conf/sonar`` and ``conf/env``. Hydra hands whole configs, taken as they are
(``complete``); the Python API fills what it is not given from the same files.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from typing import Any

from sandbox.config.files import config_names, load_yaml
from sandbox.config.rules import ConfigError, Rule, build, ruled, show, validate

__all__ = [  # config_names and ConfigError also stay importable from here, where users found them
    "ConfigError",
    "EpisodeSettings",
    "RewardWeights",
    "RobotParams",
    "SonarParams",
    "config_names",
    "episode_settings",
    "robot_from",
    "robot_params",
    "sonar_from",
    "sonar_params",
]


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
PINGS = ("same", "random", "slots")
"""When the robots' sonars ping within each period: all at once, at a random phase per robot
and episode, or in time slots of their own that never overlap."""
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
    crosstalk: bool = ruled(
        False, kind=bool
    )  # hear other robots' pings (sandbox.sensing.crosstalk)
    ping: str = "same"  # when the robots ping: same | random | slots (PINGS)
    sound_speed_m_s: float = ruled(1500.0, ge=100, le=10000, unit="m/s")

    def __post_init__(self) -> None:
        object.__setattr__(self, "mount_deg", _beams(self.mount_deg))
        validate(self, "sonar")
        if self.ping not in PINGS:
            raise ConfigError(f"sonar.ping={show(self.ping)} must be one of {list(PINGS)}")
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


MAX_TIME_S = 3600.0
"""The longest episode (s of simulated time): an hour, 36,000 control steps at 0.1 s. A longer
one costs memory for every step's record and may never end for a robot that cannot move."""


@dataclasses.dataclass(frozen=True)
class EpisodeSettings:
    """The env's stepping and episode keys (``conf/env/default.yaml``), every one given;
    ``reward`` becomes a plain dict of the checked ``RewardWeights``. ``max_time_s`` null in
    the file means the scenario's own limit: the env fills it in before this is made."""

    control_period_s: float = ruled(ge=1e-3, le=10, unit="s")
    substeps: int = ruled(kind=int, ge=1, le=1000)
    collision_slop_m: float = ruled(gt=0, le=0.1, unit="m")
    solver_iterations: int = ruled(kind=int, ge=1, le=1000)
    max_time_s: float = ruled(gt=0, le=MAX_TIME_S, unit="s")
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
        if self.max_time_s < self.control_period_s:
            raise ConfigError(
                f"max_time_s={show(self.max_time_s)} must be in [{show(self.control_period_s)}, "
                f"{show(MAX_TIME_S)}] (s): at least one control period (control_period_s)"
            )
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
