"""How far a sweep has got, across the processes (or machines) its jobs run in.

The sweep's main process writes the first line of ``<sweep folder>/progress.jsonl`` when the
sweep starts: the number of jobs and the start time. Each job appends one line when it ends
(a short append, which POSIX makes atomic on a local file system) and logs what the file then
says: jobs done of total, episodes per second of the whole sweep, and the time still to go.
Inside a job, ``Heartbeat`` logs its episodes, and a line at least every 10 s of wall time
however long one episode takes (many robots, many sub-steps).
"""

from __future__ import annotations

import json
import logging
import threading
import time
from pathlib import Path

FILE = "progress.jsonl"

EVERY_S = 10.0
"""Longest silence inside a job (s of wall time)."""

log = logging.getLogger(__name__)


class Heartbeat:
    """A job's progress lines: after every fifth of its episodes, and, from a thread, whenever
    ``every_s`` seconds have passed without a line (then it says the episode still runs).
    A context manager: the thread runs inside the ``with`` block."""

    def __init__(self, name: str, total: int, every_s: float = EVERY_S) -> None:
        self.name, self.total, self.every_s = name, total, every_s
        self.done = 0
        self.start = self.last = time.perf_counter()
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._thread = threading.Thread(target=self._beat, name=f"heartbeat {name}", daemon=True)

    def __enter__(self) -> Heartbeat:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()

    def episode(self, done: int, total: int) -> None:
        """Called after each episode (``run_episodes``'s ``on_episode``)."""
        self.done = done
        if done % max(1, total // 5) == 0 or done == total:
            self._log()

    def _silent(self) -> float:
        return time.perf_counter() - self.last

    def _beat(self) -> None:
        while not self._stop.wait(max(self.every_s - self._silent(), 0.05)):
            if self._silent() >= self.every_s:
                self._log(running=True)

    def _log(self, running: bool = False) -> None:
        with self._lock:
            now = time.perf_counter()
            elapsed = max(now - self.start, 1e-9)
            line = f"{self.name}: episode {self.done}/{self.total}"
            if running:
                line += f", episode {self.done + 1} running, {elapsed:.0f} s so far"
            if self.done:
                rate = self.done / elapsed
                line += f", {rate:.1f} ep/s, ETA {(self.total - self.done) / rate:.0f} s"
            log.info(line)
            self.last = now


def start(sweep_dir: Path, jobs: int | None) -> None:
    """Begin the sweep's progress file (replacing the one of an earlier run into the folder);
    ``jobs`` None when the count is not known."""
    sweep_dir.mkdir(parents=True, exist_ok=True)
    header = {"started": time.time()} if jobs is None else {"jobs": jobs, "started": time.time()}
    (sweep_dir / FILE).write_text(json.dumps(header) + "\n")


def job_ended(sweep_dir: Path, name: str, status: str, episodes: int, seconds: float) -> str:
    """Record that job ``name`` ended; the progress line to log for it."""
    path = sweep_dir / FILE
    line = {"job": name, "status": status, "episodes": episodes, "seconds": seconds}
    with open(path, "a") as f:
        f.write(json.dumps(line) + "\n")
    own = f"{name} {status}: {episodes} episodes in {seconds:.1f} s"
    if episodes:
        own += f" ({episodes / seconds:.1f} ep/s)"
    records = [json.loads(text) for text in path.read_text().splitlines()]
    header, ended = records[0], records[1:]
    if "jobs" not in header:
        return own
    return f"job {len(ended)}/{header['jobs']} {own}; {sweep_rate(header, ended)}"


def sweep_rate(header: dict, ended: list[dict]) -> str:
    """Episodes per second over the sweep so far, and its remaining time at that pace."""
    elapsed = max(time.time() - header["started"], 1e-9)
    episodes = sum(record["episodes"] for record in ended)
    ran = sum(record["status"] != "skipped" for record in ended)
    left = header["jobs"] - len(ended)
    text = f"sweep {episodes / elapsed:.1f} ep/s"
    if left > 0 and ran:
        text += f", ETA {left * elapsed / ran:.0f} s"
    return text
