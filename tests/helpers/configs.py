"""The configs of ``conf/`` as the tests enumerate them, so that a new file is tested without
editing a test."""

from __future__ import annotations

from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from sandbox.config.files import config_names


def needs_input(name: str) -> bool:
    """Whether agent ``name``, composed into a condition, lacks a value the command line must
    give: a mandatory ``???`` (external's ``_target_``) or an interpolation of a key that is
    null by default (learned's ``checkpoint``)."""
    with initialize_config_module("conf", version_base="1.3"):
        agent = compose("job", overrides=[f"agent={name}"]).agent
    return any(
        OmegaConf.is_missing(agent, key)
        or (OmegaConf.is_interpolation(agent, key) and agent[key] is None)
        for key in agent
    )


SELF_CONTAINED = [name for name in config_names("agent") if not needs_input(name)]
"""The agents of ``conf/agent/`` that run as configured."""
