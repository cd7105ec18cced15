"""How far a sweep has got, across the processes (or machines) its jobs run in.

The sweep's main process writes the first line of ``<sweep folder>/progress.jsonl`` when the
sweep starts: the number of jobs and the start time. Each job appends one line when it ends
(a short append, which POSIX makes atomic on a local file system) and logs what the file then
says: jobs done of total, episodes per second of the whole sweep, and the time still to go.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

FILE = "progress.jsonl"


def start(sweep_dir: Path, jobs: int) -> None:
    """Begin the sweep's progress file (replacing the one of an earlier run into the folder)."""
    sweep_dir.mkdir(parents=True, exist_ok=True)
    header = {"jobs": jobs, "started": time.time()}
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
