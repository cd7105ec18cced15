"""The rules every config value must meet before anything is built from it, and the one-line
error that names a value that does not.

A dataclass field's ``Rule`` (its metadata, set with ``ruled``) says what kind of value it takes
and the range it must lie in; ``validate`` applies every rule of a dataclass when it is made, so
a value of the wrong type, a NaN, an infinity or an out-of-range number stops with a one-line
``ConfigError`` and never reaches pymunk. numpy scalars are accepted wherever a Python number is.

The rules are dataclass field metadata rather than OmegaConf structured configs on purpose: a
structured config coerces a value before any check sees it (the string ``no`` becomes False,
``nan`` and ``inf`` become floats, ``"3"`` becomes 3) and has no ranges, so it would let a
mistyped switch through and could not name the value the user gave; a ``Rule`` sees the value
as composed, refuses a string where a number or a switch is meant, and names it.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from numbers import Integral, Real
from typing import Any, TypeVar

import numpy as np

T = TypeVar("T")


class ConfigError(ValueError):
    """A user-supplied setting is out of range or unknown; the message is one line."""


def first_line(error: BaseException) -> str:
    """The first line of an error's message, or its type's name if it has none."""
    text = str(error).strip()
    return text.splitlines()[0] if text else type(error).__name__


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
