"""Ctrl-C held back while Hydra and OmegaConf work, let through where the project's code runs.

A ``KeyboardInterrupt`` raised inside OmegaConf's bookkeeping (a config's flags set, then
restored in a ``finally``) leaves a node half-made; the restoring code then fails with an
unrelated error, which Hydra reports as a failed run with exit status 1. So the entry points
hold Ctrl-C back (``held``) while Hydra composes, checks and starts jobs, and let it through
(``let_through``) in the project's own long parts: a job's episodes, the wait for the workers,
the aggregate, a training run. A held Ctrl-C is raised as soon as such a part starts, at a
``checkpoint``, or when the held block ends: never lost. One let through that Python drops (it
came during a finalizer the garbage collector ran) is raised at the next ``checkpoint`` or when
the part ends, and Python's report of it (a traceback on stderr) is left out.
"""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
from collections.abc import Iterator
from types import FrameType


class _State:
    """Whether Ctrl-C is held back now, whether one came meanwhile, and the report of dropped
    exceptions that ``held`` replaced."""

    held = False
    pending = False
    report = sys.unraisablehook


def _on_ctrl_c(signum: int, frame: FrameType | None) -> None:
    _State.pending = True
    if not _State.held:
        raise KeyboardInterrupt


def _report(unraisable) -> None:
    """``sys.unraisablehook`` inside ``held``: a Ctrl-C Python drops is recorded (``pending``)
    and will be raised, so it is not reported; anything else is, as before."""
    if not (unraisable.exc_type is KeyboardInterrupt and _State.pending):
        _State.report(unraisable)


def checkpoint() -> None:
    """Raise the Ctrl-C held back, if one came: a point where stopping is safe."""
    if _State.pending:
        _State.pending = False
        raise KeyboardInterrupt


@contextlib.contextmanager
def held() -> Iterator[None]:
    """Hold Ctrl-C back within the block. The handler is installed only where Ctrl-C raises
    ``KeyboardInterrupt`` now (Python's default, in the main thread): a process started in a
    shell's background, which ignores Ctrl-C, keeps ignoring it."""
    install = (
        threading.current_thread() is threading.main_thread()
        and signal.getsignal(signal.SIGINT) is signal.default_int_handler
    )
    if install:
        signal.signal(signal.SIGINT, _on_ctrl_c)
        _State.report, sys.unraisablehook = sys.unraisablehook, _report
    before, _State.held = _State.held, True
    try:
        yield
    finally:
        _State.held = before
        if install:
            signal.signal(signal.SIGINT, signal.default_int_handler)
            sys.unraisablehook = _State.report
        if not before:
            checkpoint()


@contextlib.contextmanager
def let_through() -> Iterator[None]:
    """Let Ctrl-C through within the block, inside a ``held`` one: the project's own code,
    which an interrupt leaves consistent."""
    before, _State.held = _State.held, False
    try:
        checkpoint()
        yield
    except KeyboardInterrupt:
        _State.pending = False  # raised and on its way: not lost
        raise
    finally:
        _State.held = before
    checkpoint()
