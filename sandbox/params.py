"""Robot and sonar parameters, read from the YAML files under ``conf/``.

The YAML files are the single source of every number: the dataclasses here only give the
values names and types, so the sandbox used on its own (without Hydra) and a Hydra run see
the same defaults.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from importlib import resources
from typing import Any, TypeVar

from omegaconf import OmegaConf

T = TypeVar("T")


class ConfigError(ValueError):
    """A user-supplied setting is out of range or unknown; the message is one line."""


def load_yaml(group: str, name: str) -> dict[str, Any]:
    """Return ``conf/<group>/<name>.yaml`` as a dict, resolving the two defaults-list forms the
    tree uses, as Hydra would: ``- base`` (another config of the same group, merged under this
    one) and ``- /other_group: name`` (that config, nested under the key ``other_group``)."""
    path = resources.files("conf") / group / f"{name}.yaml"
    if not path.is_file():
        choices = sorted(
            p.name[:-5]
            for p in (resources.files("conf") / group).iterdir()
            if p.name.endswith(".yaml")
        )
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
    """Make dataclass ``cls`` from ``values``, naming any unknown key in a one-line error."""
    fields = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(values) - fields)
    if unknown:
        raise ConfigError(f"{where}: unknown key(s) {unknown}; allowed: {sorted(fields)}")
    return cls(**values)


@dataclasses.dataclass(frozen=True)
class RobotParams:
    """The SUR's horizontal-plane model (Eq. 8, parameters of Eq. 10-12) and jet limits."""

    radius_m: float
    mass_kg: float
    added_mass_kg: float
    inertia_kgm2: float
    added_inertia_kgm2: float
    linear_damping_ns_per_m: float
    yaw_damping_nms: float
    quadratic_damping_ns2_per_m2: float
    quadratic_yaw_damping_nms2: float
    n_jets: int
    jet_thrust_n: float
    yaw_arm_m: float
    friction: float
    elasticity: float

    def __post_init__(self) -> None:
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise ConfigError(f"robot.{field.name}={value!r} must be a number")
        for name in (
            "radius_m",
            "mass_kg",
            "inertia_kgm2",
            "linear_damping_ns_per_m",
            "yaw_damping_nms",
            "jet_thrust_n",
            "yaw_arm_m",
            "n_jets",
        ):
            if not getattr(self, name) > 0:
                raise ConfigError(f"robot.{name}={getattr(self, name)} must be > 0")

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


@dataclasses.dataclass(frozen=True)
class SonarParams:
    """Four-beam ultrasonic ranging (Sec. 2.3); see ``conf/sonar/us1000.yaml`` for the values."""

    mount_deg: tuple[float, ...]
    max_range_m: float
    min_range_m: float
    aperture_deg: float
    rays: int
    max_incidence_deg: float | None
    noise_std_m: float
    dropout_prob: float
    period_s: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "mount_deg", tuple(float(a) for a in self.mount_deg))
        if len(self.mount_deg) != 4:
            raise ConfigError(
                f"sonar.mount_deg={list(self.mount_deg)} must give four beams "
                "(L1, L2, R1, R2: the observation's layout)"
            )
        if not 0 <= self.min_range_m < self.max_range_m:
            raise ConfigError(
                f"sonar.min_range_m={self.min_range_m} must be in "
                f"[0, max_range_m={self.max_range_m})"
            )
        if self.rays < 1:
            raise ConfigError(f"sonar.rays={self.rays} must be >= 1")
        if not 0 <= self.aperture_deg < 180:
            raise ConfigError(f"sonar.aperture_deg={self.aperture_deg} must be in [0, 180)")
        if not 0 <= self.dropout_prob <= 1:
            raise ConfigError(f"sonar.dropout_prob={self.dropout_prob} must be in [0, 1]")
        if self.noise_std_m < 0:
            raise ConfigError(f"sonar.noise_std_m={self.noise_std_m} must be >= 0")
        if self.period_s <= 0:
            raise ConfigError(f"sonar.period_s={self.period_s} must be > 0")
        if self.max_incidence_deg is not None and not 0 < self.max_incidence_deg <= 90:
            raise ConfigError(
                f"sonar.max_incidence_deg={self.max_incidence_deg} must be in (0, 90] or null"
            )


def robot_params(name: str = "sur", **overrides: Any) -> RobotParams:
    """Robot parameters from ``conf/robot/<name>.yaml`` with keyword overrides."""
    return build(RobotParams, {**load_yaml("robot", name), **overrides}, "robot")


def sonar_params(name: str = "us1000", **overrides: Any) -> SonarParams:
    """Sonar parameters from ``conf/sonar/<name>.yaml`` with keyword overrides."""
    return build(SonarParams, {**load_yaml("sonar", name), **overrides}, "sonar")


def _split(value: str | Mapping[str, Any] | None, default: str) -> tuple[str, dict[str, Any]]:
    """``"noisy"`` -> (noisy, {}); ``{"name": "noisy", "noise_std_m": 0.01}`` -> (noisy, the
    overrides); ``{"noise_std_m": 0.01}`` or a whole composed config -> (the default, its keys)."""
    if value is None or isinstance(value, str):
        return value or default, {}
    values = dict(value)
    return values.pop("name", default), values


def robot_from(value: str | Mapping[str, Any] | None) -> RobotParams:
    """Robot parameters from a config name, a dict of overrides, or a composed config."""
    name, overrides = _split(value, "sur")
    return robot_params(name, **overrides)


def sonar_from(value: str | Mapping[str, Any] | None) -> SonarParams:
    """Sonar parameters from a config name, a dict of overrides, or a composed config."""
    name, overrides = _split(value, "us1000")
    return sonar_params(name, **overrides)
