"""Ctrl-C held back while Hydra works: raised a moment later, where the project's code runs."""

from __future__ import annotations

import multiprocessing
import os
import random
import signal
import sys
import threading
import time

import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from experiments.launching import interrupts, pool


@pytest.fixture(autouse=True)
def terminal_ctrl_c():
    """Ctrl-C raising KeyboardInterrupt, as in a terminal's Python (a test run in a shell's
    background starts with it ignored)."""
    before = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, before)


def ctrl_c() -> None:
    os.kill(os.getpid(), signal.SIGINT)


def test_a_ctrl_c_held_back_is_raised_when_the_block_ends():
    after = []
    with pytest.raises(KeyboardInterrupt), interrupts.held():
        ctrl_c()
        time.sleep(0.05)  # time enough for the handler to run
        after.append("ran on")
    assert after == ["ran on"]
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_a_block_without_ctrl_c_ends_quietly_and_restores_the_handler():
    with interrupts.held():
        assert signal.getsignal(signal.SIGINT) is not signal.default_int_handler
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    interrupts.checkpoint()  # nothing pending


def test_let_through_raises_a_held_ctrl_c_as_it_starts_and_a_new_one_at_once():
    reached = []
    with interrupts.held():
        ctrl_c()
        with pytest.raises(KeyboardInterrupt), interrupts.let_through():
            reached.append("inside")
        with pytest.raises(KeyboardInterrupt), interrupts.let_through():
            ctrl_c()
            time.sleep(0.05)
            reached.append("after a Ctrl-C let through")
    assert reached == []


class Finalized:
    """Sends a Ctrl-C from its finalizer, where Python prints an exception and drops it."""

    def __del__(self) -> None:
        ctrl_c()
        time.sleep(0.05)  # the handler runs here and raises: the exception is dropped


@pytest.mark.filterwarnings("error::pytest.PytestUnraisableExceptionWarning")  # not reported
def test_a_ctrl_c_lost_in_a_finalizer_is_raised_when_the_part_ends():
    reached = []
    with interrupts.held():
        with pytest.raises(KeyboardInterrupt), interrupts.let_through():
            Finalized()  # dropped at once
            reached.append("ran on")
        interrupts.checkpoint()  # raised once only
    assert reached == ["ran on"]
    assert sys.unraisablehook is not interrupts._report  # restored


def test_a_checkpoint_raises_a_held_ctrl_c_once():
    with interrupts.held():
        ctrl_c()
        time.sleep(0.05)
        with pytest.raises(KeyboardInterrupt):
            interrupts.checkpoint()
        interrupts.checkpoint()  # raised once only


def test_where_ctrl_c_is_ignored_it_stays_ignored():
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # a process started in a shell's background
    with interrupts.held():
        ctrl_c()
        time.sleep(0.05)
    assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN


def test_a_ctrl_c_during_hydras_composition_leaves_every_config_whole():
    """Ctrl-C at a random moment of a compose, 20 times: each compose ends with the config it
    gives without a Ctrl-C, and the interrupt comes after it. Unheld, a KeyboardInterrupt inside
    OmegaConf's bookkeeping can turn into an unrelated error."""
    rng = random.Random(0)
    with initialize_config_module("conf", version_base="1.3"):
        expected = OmegaConf.to_yaml(compose("sweep", overrides=["obstacles=20"]))
        for _ in range(20):
            timer = threading.Timer(rng.uniform(0.0, 0.05), ctrl_c)
            cfg = None  # no config kept from the round before
            with pytest.raises(KeyboardInterrupt), interrupts.held():
                timer.start()
                cfg = compose("sweep", overrides=["obstacles=20"])
                timer.join()
                time.sleep(0.01)
            assert OmegaConf.to_yaml(cfg) == expected


@pytest.mark.skipif(not pool.FORKS, reason="fork_map forks on Linux only")
def test_a_ctrl_c_reaches_the_main_process_waiting_for_its_workers_at_once():
    start = time.monotonic()
    threading.Timer(1.0, ctrl_c).start()
    with pytest.raises(KeyboardInterrupt), interrupts.held():
        pool.fork_map(time.sleep, [60, 60], workers=2)
    assert time.monotonic() - start < 30 and not multiprocessing.active_children()
