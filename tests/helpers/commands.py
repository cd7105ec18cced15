"""Entry points run as a user runs them: ``python -m <module> <args>`` in a folder of its own."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path


def sweep(cwd: Path, *args: str, module: str = "experiments.sweep", **env: str):
    """Run ``module`` (a sweep unless told) in ``cwd`` with ``env`` added; the finished process."""
    return subprocess.run(
        [sys.executable, "-m", module, *args],
        cwd=cwd,
        env={**os.environ, "MPLBACKEND": "Agg", "SDL_VIDEODRIVER": "dummy", **env},
        capture_output=True,
        text=True,
        timeout=300,
    )


class RunsCode:
    """Unpickling this would run a shell command that leaves ``marker`` behind: the payload the
    loaders of users' files must refuse."""

    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))
