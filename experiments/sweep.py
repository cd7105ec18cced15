"""``python -m experiments.sweep obstacles=20,30``: the study as one Hydra multirun.

``conf/sweep.yaml`` sets ``hydra.mode: MULTIRUN``, so no ``-m`` is needed, and sweeps
``agent=fuzzy,basic`` on the random scenario with 30 seeds per condition. Any key of
``conf/job.yaml`` can be swept from the command line (``scenario=front,side``,
``agent=fuzzy,basic,apf,random``, ``obstacle_speed=0.1,0.3``, ``sonar=noisy``,
``sonar.noise_std_m=0,0.01``, ``seeds=10``); a study is ``experiment=paper_fig8``.

Before Hydra launches anything, every job is composed and checked (``preflight.plan``) and
``reference`` must name an agent of the sweep: bad input stops the sweep with one line. The
sweep folder is fixed then and handed to Hydra, so that the exit status and a stop's resume
command come from that folder's files. Each Hydra job is one condition, or one chunk of its
seeds (``chunked``), run by ``job.run_job`` in the launcher's workers: by default one forked
process per core (``hydra/launcher=forked``); or ``joblib``, ``basic``, ``submitit_local``,
``submitit_slurm``, ``ray``. A worker on the sweep's host exits within a second once the
sweep's main process is gone. The ``Aggregate`` callback writes the tables. Exit status: 0; 1
if a job failed (the tables hold the others); 2 for bad input; after a stop, with the command
that resumes the sweep, 1 if a worker was killed and 130 after Ctrl-C.
"""

from __future__ import annotations

import functools
import logging
import math
import os
import socket
import sys
import threading
import time
from pathlib import Path

import hydra
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf, open_dict

from experiments.analysis import results
from experiments.launching import cli, interrupts, job, pool, preflight, progress
from sandbox.config.rules import ConfigError

log = logging.getLogger(__name__)

cli.register_resolvers()

MAIN_PID = "SUR_SWEEP_MAIN"
"""Environment variable ``<host>:<pid>`` of the sweep's main process, which its workers inherit."""

WATCHER = "sur-sweep-watcher"
"""Name of the thread that ends a worker whose sweep has died."""

JOBS_PER_WORKER = 2
"""Jobs per worker that ``chunk=auto`` makes at most: a worker that ends one finds another
waiting until near the end, so that none idles long while the last jobs run. Fewer when fewer
share the work out evenly, as every job costs about 0.6 s of CPU to compose and start."""


def run_one(cfg: DictConfig) -> None:
    """The Hydra task: one condition into its job folder; logs a progress line when done."""
    exit_with_sweep()
    hc = HydraConfig.get()
    with open_dict(cfg):
        cfg.agent.label = job.agent_label(cfg, hc.overrides.task)
        cfg.variant = job.split_overrides(hc.overrides.task)[1]
    folder, sweep_dir = Path(hc.runtime.output_dir), Path(hc.sweep.dir)
    name = folder.relative_to(sweep_dir.absolute()).as_posix()
    with interrupts.let_through():
        result = job.run_job(cfg, folder, name)
    log.info(progress.job_ended(sweep_dir, name, result.status, result.episodes, result.seconds))


def exit_with_sweep() -> None:
    """In a worker process on the sweep's host (joblib, submitit_local, a local Ray; forked ones
    die with it anyway), exit within a second once the sweep's main process is gone (``kill
    -9``) instead of running queued jobs. The main process, or another host, is left alone."""
    host, _, pid = os.environ.get(MAIN_PID, "").rpartition(":")
    if not pid.isdigit() or host != socket.gethostname() or int(pid) == os.getpid():
        return
    main_pid = int(pid)
    if not alive(main_pid):
        os._exit(cli.INTERRUPTED)
    if any(thread.name == WATCHER for thread in threading.enumerate()):
        return

    def watch() -> None:
        while alive(main_pid):
            time.sleep(0.5)
        os._exit(cli.INTERRUPTED)

    threading.Thread(target=watch, name=WATCHER, daemon=True).start()


def alive(pid: int) -> bool:
    """Whether process ``pid`` runs (a zombie, killed but not yet reaped, does not)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:  # no /proc (macOS): trust the signal
        return True
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def check_reference(plan: preflight.Plan, argv: list[str]) -> None:
    """``reference=`` given on the command line must be the label of an agent of the sweep;
    left at its default and absent, it costs the comparison table: a warning, and it runs."""
    reference = plan.jobs[0][1].get("reference")
    labels = sorted({job.agent_label(c, overrides) for overrides, c in plan.jobs})
    if reference is None or reference in labels:
        return
    message = f"reference={reference!r} must name an agent of the sweep: one of {labels}"
    if any(arg.split("=", 1)[0].lstrip("+") == "reference" for arg in argv):
        raise ConfigError(f"{message}; {cli.QUOTING}")
    if len(labels) > 1:
        print(f"warning: {message}; without it there is no comparison table", file=sys.stderr)


def chunked(argv: list[str], master: DictConfig) -> list[str]:
    """``argv`` with ``part=0,1,..`` (and ``auto_chunk``'s ``chunk=``) added when each
    condition's seeds are split into several jobs. A resumed folder keeps the chunks it was run
    with; ``part=`` given (a resume command) is kept."""
    overrides = preflight.overrides_of(argv) or []
    if any(arg.split("=", 1)[0] == "part" for arg in overrides):
        return argv
    chunk = master.get("chunk")
    if chunk == "auto":
        task = preflight.recorded_overrides(Path(master.hydra.sweep.dir))
        if task is not None:  # resumed: the chunks of its first run, whatever the workers now
            return [*argv, *(o for o in task if o.split("=", 1)[0] in ("chunk", "part"))]
        chunk = auto_chunk(master, overrides)
        if chunk is None:
            return argv
        argv = [*(arg for arg in argv if arg.split("=", 1)[0] != "chunk"), f"chunk={chunk}"]
    count = job.parts(OmegaConf.create({"seeds": master.seeds, "chunk": chunk}))
    return [*argv, f"part={','.join(map(str, range(count)))}"] if count > 1 else argv


def labelled(argv: list[str], master: DictConfig) -> list[str]:
    """``argv`` with ``label_checkpoint=true`` when the sweep runs several checkpoints, so that
    the learned agent's rows of each are told apart (``job.agent_label``)."""
    overrides = preflight.overrides_of(argv) or []
    params = OmegaConf.to_container(master.hydra.sweeper.params or {})
    jobs = preflight.grid(params, overrides) or []
    checkpoints = {o for j in jobs for o in j if o.split("=", 1)[0].lstrip("+") == "checkpoint"}
    if len(checkpoints) < 2 or any(o.startswith("label_checkpoint=") for o in overrides):
        return argv
    return [*argv, "label_checkpoint=true"]


def auto_chunk(master: DictConfig, overrides: list[str]) -> int | None:
    """Seeds per job for ``chunk=auto``: each condition's seeds split alike, into the fewest
    parts that give every worker (``pool.workers``) the same number of jobs, and no more than
    make about ``JOBS_PER_WORKER`` jobs per worker; None (one job per condition) when the grid
    has that many conditions, one worker, a swept ``seeds=`` or a sweeper other than Hydra's
    basic one."""
    workers = pool.workers(master)
    basic = master.hydra.runtime.choices.get("hydra/sweeper") == "basic"
    if workers <= 1 or not basic or master.hydra.mode != RunMode.MULTIRUN:
        return None
    jobs = preflight.grid(OmegaConf.to_container(master.hydra.sweeper.params or {}), overrides)
    if jobs is None or len({o for j in jobs for o in j if o.startswith("seeds=")}) > 1:
        return None
    even = workers // math.gcd(len(jobs), workers)
    parts = min(even, math.ceil(JOBS_PER_WORKER * workers / len(jobs)))
    return math.ceil(job.COUNT.check(master.seeds, "seeds") / parts) if parts > 1 else None


def launch(config_name: str, argv: list[str]) -> int:
    """Check every job of the sweep ``config_name`` with the command line ``argv``, run the
    multirun into the folder the checks fixed, and return the exit status: 1 if some job
    failed (the sweep folder's ``failed.json``), 130 after Ctrl-C, else 0."""
    os.environ[MAIN_PID] = f"{socket.gethostname()}:{os.getpid()}"  # before any worker starts
    argv = [arg for arg in argv if arg not in ("-m", "--multirun")]  # a multirun already
    overrides = preflight.overrides_of(argv)
    master = None if overrides is None else preflight.master_config(config_name, overrides)
    argv = argv if master is None else labelled(chunked(argv, master), master)
    plan = preflight.plan(config_name, argv, functools.partial(job.check, built=set()), master)
    if plan is not None:
        job.check_seeds(plan.jobs)
        check_reference(plan, argv)
    if plan is not None and not any(arg.startswith("hydra.sweep.dir=") for arg in argv):
        argv.append(f"hydra.sweep.dir={cli.hydra_value(str(plan.folder))}")
    sys.argv[1:] = argv  # what hydra.main reads
    try:
        with interrupts.held():  # let through in the jobs, the workers' wait, the aggregate
            decorate = hydra.main(
                version_base="1.3", config_path="pkg://conf", config_name=config_name
            )
            decorate(run_one)()
    except KeyboardInterrupt:
        if plan is None:
            raise
        print(stopped("interrupted", plan, argv), file=sys.stderr)
        return cli.INTERRUPTED
    except pool.WorkerDied as error:  # killed (out of memory?) or crashed: its job is lost
        why = f"error: {error}"
        print(why if plan is None else stopped(why, plan, argv), file=sys.stderr)
        return cli.JOBS_FAILED
    if plan is None:
        return 0
    return cli.JOBS_FAILED if (plan.folder / results.FAILED).is_file() else 0


def stopped(why: str, plan: preflight.Plan, argv: list[str]) -> str:
    """The line a stopped sweep leaves (Ctrl-C, a worker killed): ``why``, the jobs finished,
    and the exact command that resumes the sweep."""
    done = len(results.finished_jobs(plan.folder))
    resume = cli.command("experiments.sweep", argv)
    return (
        f"{why}: {done} of {len(plan.jobs)} jobs finished in {plan.folder}; resume with: {resume}"
    )


if __name__ == "__main__":
    cli.main(lambda: launch("sweep", sys.argv[1:]))
