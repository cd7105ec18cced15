"""What every controller is: a per-robot object with ``reset``, ``act`` and ``attach``.

A controller drives one robot from that robot's observation (``sandbox.contract``) to its action
(surge and yaw fractions in [-1, 1]). Entry points make one instance per robot; after each
reset of the env they ``reset`` it and ``attach`` it to the env as its robot. A class that can
decide for many robots faster at once overrides ``act_many``; the default loops over ``act``.
Any class with ``reset`` and ``act`` works: it need not inherit from ``Controller``, and need
not have ``attach`` (``attach`` below calls it only where it exists).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from sandbox import contract


class Controller:
    """Base class with the protocol's defaults."""

    def reset(self, seed: int | None = None) -> None:
        """Forget the last episode; ``seed`` seeds any randomness the controller has."""

    def act(self, observation: np.ndarray) -> np.ndarray:
        """The action, shape (2,), for one robot's observation, shape (9,) or longer."""
        raise NotImplementedError

    def attach(self, env, index: int) -> None:
        """Given ``env`` after each reset, and this controller's robot's index in it. A
        controller that reads only its observation ignores them (this default); one that reads
        privileged state keeps them (ORCA reads ``env.scene()``)."""

    @classmethod
    def act_many(cls, controllers: Sequence[Controller], observations: np.ndarray) -> np.ndarray:
        """Actions (n, 2) of ``controllers`` (one per robot) for observations (n, 9)."""
        return np.array(
            [c.act(o) for c, o in zip(controllers, observations, strict=True)], dtype=np.float32
        ).reshape(-1, 2)


def valid_observation(observations: Any, rows: int | None = None) -> np.ndarray:
    """``observations`` as a float array (of their own float type, else float64): one robot's,
    shape (9,) or longer, or with ``rows`` that many robots', (rows, 9 or more). A one-line
    ``ValueError`` naming what is wrong when they are not numbers, too short, or hold a NaN or
    an infinity (the env never gives one)."""
    try:
        array = np.asarray(observations)
        if not np.issubdtype(array.dtype, np.floating):  # an env's float32 stays as it is
            array = array.astype(np.float64)
    except (TypeError, ValueError):
        raise ValueError(
            f"observation {observations!r:.60} must be numbers, shape ({contract.OBS_SIZE},) "
            "or longer"
        ) from None
    shape = (contract.OBS_SIZE,) if rows is None else (rows, contract.OBS_SIZE)
    if array.ndim != len(shape) or array.shape[:-1] != shape[:-1] or array.shape[-1] < shape[-1]:
        raise ValueError(
            f"observation of shape {array.shape} must have shape {shape} or longer rows"
        )
    if not np.isfinite(array).all():
        bad = tuple(np.argwhere(~np.isfinite(array))[0].tolist())
        where = bad[0] if len(bad) == 1 else bad
        raise ValueError(f"observation holds {array[bad]} at index {where}: must be finite")
    return array


def attach(controller, env, index: int) -> None:
    """``controller.attach(env, index)``, for a controller of the protocol's optional method
    (every ``Controller`` has it; a plain class with ``reset`` and ``act`` may not)."""
    method = getattr(controller, "attach", None)
    if method is not None:
        method(env, index)


def act_all(controllers: Sequence, observations: np.ndarray) -> np.ndarray:
    """Actions for every robot, batching the robots whose controllers share a class.

    Args:
        controllers: one controller per robot.
        observations: the robots' observations, one row each, in the same order.

    Returns:
        The actions, float32 of shape (len(controllers), 2).

    Raises:
        ValueError: observations that are not numbers, too short, or not finite
            (``valid_observation``).
    """
    observations = valid_observation(observations, len(controllers))
    actions = np.zeros((len(controllers), 2), dtype=np.float32)
    groups: dict[type, list[int]] = {}
    for i, c in enumerate(controllers):
        groups.setdefault(type(c), []).append(i)
    for cls, idx in groups.items():
        many = getattr(cls, "act_many", None)
        if many is None:
            actions[idx] = [controllers[i].act(observations[i]) for i in idx]
        else:
            actions[idx] = many([controllers[i] for i in idx], observations[idx])
    return actions
