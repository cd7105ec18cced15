"""Every Python snippet of the README and the docs runs as printed.

A snippet is a ```python block; it runs in a fresh interpreter, from an empty folder. A snippet
that needs an extra (SB3, SuperSuit, TorchRL) is skipped when the extra is missing, and
``LONG_RUNS`` shortens the training runs the pages show at full length.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
BLOCK = re.compile(r"^```python\n(.*?)^```", re.DOTALL | re.MULTILINE)
LONG_RUNS = {".learn(2_000_000)": ".learn(2_048)"}
"""What a snippet runs at full length, and the shorter run the test makes instead."""
EXTRAS = ("torch", "supersuit", "stable_baselines3", "torchrl")
"""Modules of the extras: a snippet that imports one is skipped where it is not installed."""


def snippets() -> list:
    found = []
    for page in PAGES:
        text = page.read_text()
        for match in BLOCK.finditer(text):
            line = text.count("\n", 0, match.start()) + 1
            name = f"{page.relative_to(ROOT)}:{line}"
            found.append(pytest.param(match.group(1), id=name))
    return found


def test_the_pages_have_snippets():
    assert len(snippets()) >= 10


@pytest.mark.parametrize("code", snippets())
def test_a_snippet_runs_as_printed(code, tmp_path):
    for module in EXTRAS:
        if re.search(rf"^\s*(import|from) {module}\b", code, re.MULTILINE):
            pytest.importorskip(module)
    for full, short in LONG_RUNS.items():
        code = code.replace(full, short)
    env = dict(os.environ, SDL_VIDEODRIVER="dummy", PYTHONPATH=str(ROOT))
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
        timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr[-2000:]
    for comment in re.findall(r"^print\(.*\)\s+# (True|False)\b", code, re.MULTILINE):
        assert done.stdout.split()[-1] == comment  # what the page says it prints


def test_the_readmes_controller_loop_runs_with_every_controller_it_names(tmp_path):
    text = (ROOT / "README.md").read_text()
    loop = next(m.group(1) for m in BLOCK.finditer(text) if "agents.make(" in m.group(1))
    named = re.search(r'agents\.make\("fuzzy"\).*# or ([a-z, ]+)', loop).group(1).split(", ")
    assert "orca" in named
    env = dict(os.environ, SDL_VIDEODRIVER="dummy", PYTHONPATH=str(ROOT))
    for name in named:
        code = loop.replace('agents.make("fuzzy")', f"agents.make({name!r})")
        done = subprocess.run(
            [sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
            timeout=300,
        )  # fmt: skip
        assert done.returncode == 0, f"{name}: {done.stderr[-2000:]}"
