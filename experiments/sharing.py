"""A running job's episodes, shared with the forked workers that have no job left.

At the end of a sweep the last jobs run alone: with the default sweep's 4 jobs on 2 workers, the
worker that ends first used to wait 0.4-1.6 s for the other. With ``hydra.launcher.share_seeds``
(the default) the forked launcher (``hydra_plugins.sur_launcher``) sends such a worker to help a
running job instead (``pool.fork_map``'s ``share``). The job's own worker and its helpers claim
the job's episodes one at a time from a counter in shared memory (``Board``, made before the
workers were forked). The owner publishes how to run an episode (a picklable ``recipe``: a
function and its arguments, here ``job.episode_runner`` and the resolved config); each helper
builds its own environment and controllers from it, runs the episodes it claimed and hands each
result back through a file; the owner gathers them in order. An episode depends on nothing but
the config and its seed (the environment and every controller are reseeded each episode), so
the rows and trajectories are the same bytes whoever ran them (``tests/test_sharing.py``).
"""

from __future__ import annotations

import contextlib
import logging
import multiprocessing
import pickle
import shutil
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from experiments.formats import write_atomic

log = logging.getLogger(__name__)

WAITING, OPEN, CLOSED = 0, 1, 2
"""A slot's states: its job has not published its recipe yet; it shares; it has ended (or
failed): nothing more is claimed."""

POLL_S = 0.005
"""How often a helper looks whether its job has opened, and an owner whether a result came (s)."""

Recipe = tuple[Callable[..., contextlib.AbstractContextManager[Callable[[int], Any]]], tuple]
"""``(function, args)``: ``with function(*args) as run``, ``run(k)`` is the k-th result."""


class Board:
    """The shared state of a batch's jobs, one slot per job: claims in shared memory, results and
    recipes in a temporary folder. Made in the main process before the workers are forked."""

    def __init__(self, jobs: int) -> None:
        context = multiprocessing.get_context("fork")
        self.lock = context.Lock()
        self.state = context.RawArray("b", jobs)
        self.claimed = context.RawArray("i", jobs)  # the next episode to claim
        self.total = context.RawArray("i", jobs)
        self.ended = context.RawArray("i", jobs)  # episodes whose results are handed over
        self.folder = Path(tempfile.mkdtemp(prefix="sur-shared-"))

    def remove(self) -> None:
        """Delete the folder of results (every worker has ended)."""
        shutil.rmtree(self.folder, ignore_errors=True)

    def open(self, slot: int, count: int, recipe: Recipe) -> None:
        """Publish ``recipe`` for the ``count`` episodes of job ``slot``: helpers may claim."""
        _write(self.folder / f"{slot}.recipe", recipe)
        with self.lock:
            self.total[slot], self.state[slot] = count, OPEN

    def close(self, slot: int) -> None:
        """Nothing more of job ``slot`` is claimed (it ended, failed or was skipped)."""
        with self.lock:
            self.state[slot] = CLOSED

    def claim(self, slot: int) -> int | None:
        """The next unclaimed episode of job ``slot``, or None (none left, or closed)."""
        with self.lock:
            if self.state[slot] != OPEN or self.claimed[slot] >= self.total[slot]:
                return None
            self.claimed[slot] += 1
            return self.claimed[slot] - 1

    def hand_over(self, slot: int, k: int, failed: bool, value: Any) -> None:
        """Leave episode ``k``'s result (or its error, ``failed``) for job ``slot``'s owner."""
        try:
            _write(self.folder / f"{slot}.{k}", (failed, value))
        except Exception as error:  # an error that does not pickle
            why = RuntimeError(f"{type(value).__name__}: {value}" if failed else str(error))
            _write(self.folder / f"{slot}.{k}", (True, why))
        with self.lock:
            self.ended[slot] += 1

    def gather(self, slot: int, k: int) -> Any:
        """Episode ``k``'s result, handed over by a helper: waits for it; raises its error."""
        path = self.folder / f"{slot}.{k}"
        while not path.is_file():
            time.sleep(POLL_S)
        failed, value = pickle.loads(path.read_bytes())
        if failed:
            raise value
        return value


def _write(path: Path, value: Any) -> None:
    """``value`` pickled into ``path``, which appears whole or not at all."""
    write_atomic(path, lambda tmp: tmp.write_bytes(pickle.dumps(value)))


_owned: tuple[Board, int] | None = None
"""The board and slot of the job this worker runs (``owned``), if it may share its episodes."""


@contextlib.contextmanager
def owned(board: Board, slot: int) -> Iterator[None]:
    """Inside the block, this process runs job ``slot`` of ``board``: ``map_shared`` shares its
    episodes. The slot is closed when the block ends, however it ends."""
    global _owned
    _owned = (board, slot)
    try:
        yield
    finally:
        _owned = None
        board.close(slot)


def map_shared(
    recipe: Recipe,
    count: int,
    on_done: Callable[[int, int], None] | None = None,
    share: bool = True,
) -> list[Any]:
    """``with function(*args) as run: [run(k) for k in range(count)]`` for ``recipe =
    (function, args)``, calling ``on_done(done, count)`` after each result of this process.
    Inside ``owned`` (a job on a forked worker) and with ``share``, idle workers may run some of
    the ``run(k)`` (``assist``): ``recipe`` must pickle, and ``run(k)`` must give the same result
    in any process."""
    function, args = recipe
    slot = _owned if share else None
    if slot is None:
        results = []
        with function(*args) as run:
            for k in range(count):
                results.append(run(k))
                if on_done is not None:
                    on_done(k + 1, count)
        return results
    board, index = slot
    board.open(index, count, recipe)
    mine: dict[int, Any] = {}
    try:
        with function(*args) as run:
            while (k := board.claim(index)) is not None:
                mine[k] = run(k)
                if on_done is not None:
                    on_done(len(mine) + board.ended[index], count)
        results = [mine[k] if k in mine else board.gather(index, k) for k in range(count)]
    finally:
        board.close(index)
    if len(mine) < count:
        log.info("%d of the job's %d episodes ran on other workers", count - len(mine), count)
        if on_done is not None:
            on_done(count, count)
    return results


def assist(board: Board, slot: int) -> None:
    """Run episodes of job ``slot`` until none is left to claim: once its owner has opened it
    (returns at once if it is closed), with the environment and controllers of its recipe, each
    result handed over as it ends. An error is handed over as the episode's result: the owner
    raises it, and the job fails as if it had run the episode itself."""
    while board.state[slot] == WAITING:
        time.sleep(POLL_S)
    k = board.claim(slot)
    if k is None:
        return
    try:
        function, args = pickle.loads((board.folder / f"{slot}.recipe").read_bytes())
        with function(*args) as run:
            while k is not None:
                result = run(k)
                board.hand_over(slot, k, False, result)
                k = board.claim(slot)
    except Exception as error:
        if k is not None:
            board.hand_over(slot, k, True, error)
