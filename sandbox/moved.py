"""The module paths of release 0.1, kept for one release as deprecated aliases of their new
homes: ``import sandbox.world`` (or ``sandbox.neighbours.Neighbours`` as a sensor's
``_target_``) still works, with a ``DeprecationWarning`` naming the module to import instead.

``sandbox.record`` is not among them: it is the function ``sandbox.record(...)``, which a
submodule of that name would replace on first import.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys
import warnings

OLD_TO_NEW = {
    "sandbox.world": "sandbox.physics.world",
    "sandbox.bodies": "sandbox.physics.bodies",
    "sandbox.hydro": "sandbox.physics.hydro",
    "sandbox.motion": "sandbox.physics.motion",
    "sandbox.shapes": "sandbox.physics.shapes",
    "sandbox.raycast": "sandbox.sensing.raycast",
    "sandbox.sonar": "sandbox.sensing.sonar",
    "sandbox.sensors": "sandbox.sensing.sensors",
    "sandbox.neighbours": "sandbox.sensing.neighbours",
    "sandbox.compass": "sandbox.sensing.compass",
    "sandbox.observe": "sandbox.sensing.observe",
    "sandbox.fields": "sandbox.scenarios.obstacle_fields",
    "sandbox.render": "sandbox.drawing.render",
    "sandbox.vector": "sandbox.sb3",
}
"""Each old module path and the module that now holds its names (release 0.2)."""


class _Alias(importlib.abc.Loader):
    """Loads an old path as the module at its new one."""

    def __init__(self, new: str):
        self.new = new

    def create_module(self, spec):
        return importlib.import_module(self.new)

    def exec_module(self, module) -> None:
        """Nothing to run: the new module is loaded already."""


class MovedModules(importlib.abc.MetaPathFinder):
    """Finds the old paths of ``OLD_TO_NEW``, warning once per path."""

    def find_spec(self, fullname, path=None, target=None):
        new = OLD_TO_NEW.get(fullname)
        if new is None:
            return None
        warnings.warn(
            f"{fullname} moved to {new} in sur-sandbox 0.2; the old path goes in 0.3",
            DeprecationWarning,
            stacklevel=2,
        )
        return importlib.util.spec_from_loader(fullname, _Alias(new))


def install() -> None:
    """Put the finder on ``sys.meta_path``, once."""
    if not any(isinstance(finder, MovedModules) for finder in sys.meta_path):
        sys.meta_path.append(MovedModules())
