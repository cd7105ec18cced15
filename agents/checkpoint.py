"""The checkpoint format of ``agent=learned``: data, never code.

A checkpoint is a folder of three files that anyone can send and anyone can load safely:

- ``checkpoint.json``: the metadata, and what the network is (``policy``: the observation size,
  the hidden layer widths, the activation, the action size), how observations were normalised
  (``normalization``: ``clip_obs`` and ``epsilon``; ``normalize_obs`` and the physical
  ``obs_scale``), what it was trained on (scenario, robots, seed, agent-steps; ``sensors``, the
  ``conf/sensor`` selection with its parameters, and the ``observation_fields`` they gave), so
  that ``agent=learned checkpoint=<folder>`` needs nothing else of the env.
- ``policy.pt``: the actor's weights, a ``torch.save`` of a plain state dict of tensors, read
  back with ``torch.load(..., weights_only=True)``, which refuses any pickled object.
- ``normalization.npz``: the running observation mean and variance, float arrays, read with
  ``numpy.load(..., allow_pickle=False)``, which refuses object arrays.

The loader builds the network from the JSON (an ``nn.Sequential`` of linear layers and the
named activation, then the action layer) and fills it with the weights: nothing in the folder
is ever imported or unpickled. A file that carries a pickle payload, or weights that do not
fit the JSON's network, stops with a one-line ``ConfigError``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from sandbox.config.rules import ConfigError

META, WEIGHTS, NORMALIZATION = "checkpoint.json", "policy.pt", "normalization.npz"
FILES = (META, WEIGHTS, NORMALIZATION)
"""The files of a checkpoint folder."""

ACTIVATIONS = {"tanh": "Tanh", "relu": "ReLU", "elu": "ELU", "leaky_relu": "LeakyReLU"}
"""Activations a checkpoint may name, and the ``torch.nn`` class of each."""


def network(spec: dict[str, Any]):
    """The actor ``spec`` (checkpoint.json's ``policy``) describes, with untrained weights:
    hidden linear layers each followed by the activation, then a linear action layer."""
    import torch

    layers: list[torch.nn.Module] = []
    width = int(spec["obs_size"])
    activation = getattr(torch.nn, ACTIVATIONS[spec["activation"]])
    for hidden in spec["hidden"]:
        layers += [torch.nn.Linear(width, int(hidden)), activation()]
        width = int(hidden)
    layers.append(torch.nn.Linear(width, int(spec["action_size"])))
    return torch.nn.Sequential(*layers)


def from_sb3(policy) -> tuple[dict[str, Any], dict[str, Any]]:
    """The actor of a Stable-Baselines3 ``ActorCriticPolicy`` (Box actions, MLP): its spec for
    checkpoint.json's ``policy`` and its state dict, keyed as ``network(spec)``'s."""
    import torch

    hidden = [m for m in policy.mlp_extractor.policy_net if isinstance(m, torch.nn.Linear)]
    (kind,) = {type(m).__name__ for m in policy.mlp_extractor.policy_net} - {"Linear"}
    spec = {
        "obs_size": int(hidden[0].in_features),
        "hidden": [int(m.out_features) for m in hidden],
        "activation": {v: k for k, v in ACTIVATIONS.items()}[kind],
        "action_size": int(policy.action_net.out_features),
    }
    weights = {}
    for k, layer in enumerate([*hidden, policy.action_net]):
        weights[f"{2 * k}.weight"] = layer.weight.detach().clone()
        weights[f"{2 * k}.bias"] = layer.bias.detach().clone()
    return spec, weights


def save(folder: Path, spec: dict, weights: dict, mean, var, meta: dict[str, Any]) -> None:
    """Write a checkpoint: the actor ``spec`` and ``weights``, the observation statistics
    ``mean`` and ``var``, and ``meta`` (which holds ``normalization``) into ``folder``."""
    import torch

    torch.save(weights, folder / WEIGHTS)
    with open(folder / NORMALIZATION, "wb") as f:
        np.savez(f, mean=np.asarray(mean, np.float64), var=np.asarray(var, np.float64))
    text = json.dumps({**meta, "policy": spec}, indent=2, sort_keys=True)
    (folder / META).write_text(text + "\n")


def metadata(folder: str | Path) -> dict[str, Any] | None:
    """``checkpoint.json`` of ``folder`` as a dict, or None when it is missing or not a JSON
    object (``load`` says why, in one line)."""
    try:
        meta = json.loads((Path(folder) / META).read_text())
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    return meta if isinstance(meta, dict) else None


def load(folder: str | Path) -> tuple[Any, dict[str, np.ndarray], dict[str, Any]]:
    """The actor (a torch module, in eval mode), the observation statistics (``mean``,
    ``var``) and the metadata of a checkpoint folder.

    Raises:
        ConfigError: the folder or a file is missing, a file holds a pickle payload or is not
            what its name says, or the weights do not fit the network checkpoint.json names.
    """
    path = Path(folder)
    where = f"checkpoint={str(folder)!r}"
    if not path.is_dir():
        raise ConfigError(
            f"{where} is not a folder; give a run of python -m experiments.train, "
            "e.g. checkpoint=checkpoints/ppo_solo"
        )
    missing = [name for name in FILES if not (path / name).is_file()]
    if missing:
        raise ConfigError(f"{where} has no {', '.join(missing)}: not a checkpoint of this format")
    import torch

    try:
        meta = json.loads((path / META).read_text())
        spec = meta["policy"]
        activation = spec["activation"]
    except (ValueError, KeyError, TypeError) as error:
        raise ConfigError(f"{where}: {META} is not a checkpoint's metadata ({error!r})") from None
    if activation not in ACTIVATIONS:
        raise ConfigError(
            f"{where}: {META} names the activation {activation!r}; allowed: {list(ACTIVATIONS)}"
        )
    try:
        actor = network(spec)
    except (ValueError, KeyError, TypeError) as error:
        raise ConfigError(f"{where}: {META}'s policy is not a network ({error!r})") from None
    try:
        weights = torch.load(path / WEIGHTS, map_location="cpu", weights_only=True)
    except Exception as error:  # a pickle payload, or a cut or garbage file: whatever torch raises
        raise ConfigError(
            f"{where}: {WEIGHTS} refused: torch.load(weights_only=True) cannot read it as plain "
            f"tensors (cut, garbage or a pickle payload; {type(error).__name__})"
        ) from None
    try:
        actor.load_state_dict(weights)
    except (RuntimeError, TypeError, AttributeError):
        raise ConfigError(
            f"{where}: the weights in {WEIGHTS} do not fit the network {META} describes "
            f"({spec['obs_size']} inputs, hidden {spec['hidden']}, {spec['action_size']} outputs)"
        ) from None
    actor.eval()
    try:
        with np.load(path / NORMALIZATION, allow_pickle=False) as data:
            stats = {key: np.asarray(data[key], np.float64) for key in ("mean", "var")}
    except Exception as error:  # object arrays, a cut or garbage file, a missing array
        raise ConfigError(
            f"{where}: {NORMALIZATION} refused, it must hold float arrays mean and var ({error})"
        ) from None
    size = int(spec["obs_size"])
    if any(v.shape != (size,) or not np.isfinite(v).all() for v in stats.values()) or (
        stats["var"].min() < 0
    ):
        raise ConfigError(
            f"{where}: {NORMALIZATION} must hold {size} finite means and variances >= 0, "
            f"as the policy's {size} inputs"
        )
    norm = meta.get("normalization", {})
    for key in ("clip_obs", "epsilon"):
        value = norm.get(key)
        if not isinstance(value, int | float) or not math.isfinite(value) or value <= 0:
            raise ConfigError(f"{where}: {META}'s normalization.{key}={value!r} must be > 0")
    return actor, stats, meta
