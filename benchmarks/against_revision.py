"""World steps of this checkout against an earlier revision's: the same world, the same run.

``python -m benchmarks.against_revision REV`` extracts revision REV (``git archive``) into a
temporary folder and starts a child process that imports that revision's ``sandbox``; both sides
build the benchmark world of ``world_step.py`` and step it in alternating rounds, so that they
see the same load on the machine. Before timing, both step a copy of the world for 100 control
periods and compare the robots' states bit for bit: the two revisions must simulate the same
thing for the speeds to be comparable. It prints robot-steps/s (per CPU second, the median of
the rounds) of each and their ratio. The child compiles the revision's kernels on its first run.

The default revision is ``22c8dbc``, the last commit before batched forcing.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CHECK_STEPS = 100


def fingerprint(n_robots: int, n_obstacles: int) -> str:
    """Hash of the robots' states after ``CHECK_STEPS`` control periods of a fresh world."""
    from benchmarks.world_step import build, stepper

    world, rig = build(n_robots, n_obstacles, forcing=None)
    step = stepper(world, rig)
    for _ in range(CHECK_STEPS):
        step()
    return hashlib.sha256(world.robot_states.tobytes()).hexdigest()[:16]


def serve() -> None:
    """The child's loop: one command per line on stdin, one answer per line on stdout."""
    import sandbox
    from benchmarks.world_step import build, rate, stepper

    print(sandbox.__file__, flush=True)
    step = None
    for line in sys.stdin:
        command, *args = line.split()
        if command == "world":
            n, m = int(args[0]), int(args[1])
            print(fingerprint(n, m), flush=True)
            step = stepper(*build(n, m, forcing=None))
        elif command == "round":
            print(rate(step, float(args[0])), flush=True)


class Revision:
    """A child process that runs the benchmark on revision ``rev``'s sandbox."""

    def __init__(self, rev: str, folder: Path):
        archive = subprocess.run(["git", "archive", rev, "sandbox", "conf"], capture_output=True)
        if archive.returncode:
            why = archive.stderr.decode().strip().splitlines()[-1:] or ["git failed"]
            raise SystemExit(
                f"error: cannot extract revision {rev} ({why[0]}); a shallow clone "
                "needs `git fetch --unshallow`"
            )
        subprocess.run(["tar", "-x", "-C", str(folder)], input=archive.stdout, check=True)
        # The child starts in the revision's folder, so that its sandbox and conf come first;
        # this checkout's benchmarks follow on the path.
        env = {**os.environ, "PYTHONPATH": str(ROOT)}
        self.child = subprocess.Popen(
            [sys.executable, "-m", "benchmarks.against_revision", "--serve"],
            cwd=folder,
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
            env=env,
        )
        where = self.ask("")
        if not where.startswith(str(folder)):
            raise SystemExit(f"the child imported sandbox from {where}, not from revision {rev}")

    def ask(self, command: str) -> str:
        if command:
            self.child.stdin.write(command + "\n")
            self.child.stdin.flush()
        answer = self.child.stdout.readline().strip()
        if not answer:
            raise SystemExit(f"the revision's child process failed on {command!r}")
        return answer

    def close(self) -> None:
        self.child.stdin.close()
        self.child.wait()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rev", nargs="?", default="22c8dbc", help="git revision (default 22c8dbc)")
    parser.add_argument("--robots", type=int, nargs="+", default=(1, 16, 64))
    parser.add_argument("--obstacles", type=int, nargs="+", default=(0, 30))
    parser.add_argument("--rounds", type=int, default=5, help="alternating rounds per side")
    parser.add_argument("--seconds", type=float, default=0.5, help="length of one round (s)")
    parser.add_argument("--serve", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.serve:
        return serve()
    from benchmarks.world_step import build, rate, stepper

    with tempfile.TemporaryDirectory() as folder:
        old = Revision(args.rev, Path(folder))
        print(
            f"{'robots':>6} {'obstacles':>9} {'this robot-steps/s':>19} "
            f"{args.rev + ' robot-steps/s':>22} {'ratio':>6} {'same states':>11}"
        )
        for n in args.robots:
            for m in args.obstacles:
                same = old.ask(f"world {n} {m}") == fingerprint(n, m)
                step = stepper(*build(n, m))
                this, then = [], []
                for _ in range(args.rounds):
                    this.append(rate(step, args.seconds))
                    then.append(float(old.ask(f"round {args.seconds}")))
                now, before = statistics.median(this) * n, statistics.median(then) * n
                print(
                    f"{n:>6} {m:>9} {now:>19,.0f} {before:>22,.0f} {now / before:>6.2f} "
                    f"{'yes' if same else 'NO':>11}"
                )
        old.close()


if __name__ == "__main__":
    main()
