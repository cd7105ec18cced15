"""The order a sweep's jobs start in, and which of them its checks have composed already.

Hydra's basic sweeper composes every job's config once more before it launches the batch
(``validate_batch_is_legal``), in the sweep's main process, while the workers wait; and it hands
the jobs to the launcher in grid order. ``cli.preflight`` has composed and checked every job
already, so ``sweep.launch`` records them here (``remember``), and the sweeper of
``conf/hydra/sweeper/planned.yaml`` (``hydra_plugins.sur_sweeper``) uses the record: it does
not compose those jobs again, and it starts the longest first. The launcher (forked or joblib)
gives a worker the next job when it ends one, so the short jobs, last, fill the time in which
the other workers end theirs (longest processing time first, Graham 1969). The cost knows
nothing of the agent; the forked launcher's ``next_job`` (``pacer``) corrects it as the sweep
runs, with each agent's pace in the jobs that ended. Results do not depend on the order: the
aggregate sorts the rows. A job not in the record (another entry point, a
config the checks did not see) leaves its batch to the basic sweeper's own order and checks.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from omegaconf import DictConfig

from experiments import job
from experiments.pool import Pick
from sandbox.scenarios import mover_entries

_planned: dict[tuple[str, ...], tuple[float, str]] = {}
"""Task overrides of each job the checks composed -> its expected cost (``expected_cost``) and
its agent's label."""


def expected_cost(cfg: DictConfig) -> float:
    """A job's relative cost, to order jobs by: its simulated robot-seconds (episodes x robots x
    episode time limit) times the bodies each robot's sonar and contacts see (robots, static
    and moving obstacles). A proxy for the order only: it knows nothing of the agent, and
    episodes that end early cost less; jobs of equal cost keep the grid's order."""
    settings = job.env_kwargs(cfg)
    scenario = settings["scenario"]

    def given(key: str) -> Any:
        """The top-level override of ``key`` if set, else the scenario's own value."""
        return scenario.get(key) if settings[key] is None else settings[key]

    robots = max(1, _count(given("robots")))
    obstacles = _count(given("obstacles"))
    movers = len(mover_entries(scenario))
    time_limit_s = float(settings.get("max_time_s") or scenario.get("max_time_s") or 1.0)
    return len(job.seeds_of(cfg)) * robots * time_limit_s * (robots + obstacles + movers)


def _count(value: Any) -> int:
    """A count given as a number, or as the list of the things counted (null: none)."""
    if value is None:
        return 0
    return len(value) if isinstance(value, list | tuple) else int(value)


def task_overrides(overrides: Sequence[str]) -> tuple[str, ...]:
    """A job's overrides as Hydra's sweeper lists them: without the ``hydra`` ones."""
    return tuple(o for o in overrides if not o.lstrip("+~").startswith(("hydra.", "hydra/")))


def remember(jobs: Sequence[tuple[Sequence[str], DictConfig]]) -> None:
    """Record the sweep's checked jobs (``cli.Plan.jobs``) and their expected costs, replacing
    any earlier record of this process."""
    _planned.clear()
    _planned.update(
        {task_overrides(o): (expected_cost(cfg), job.agent_label(cfg, o)) for o, cfg in jobs}
    )


def checked(batch: Sequence[Sequence[str]]) -> bool:
    """Whether every job of ``batch`` (task overrides, as the sweeper makes them) is recorded."""
    return all(tuple(overrides) in _planned for overrides in batch)


def ordered(batch: Sequence[Sequence[str]]) -> list[Sequence[str]]:
    """``batch``, longest expected job first (ties keep their order), if every job of it is
    recorded; else as it is."""
    if not checked(batch):
        return list(batch)
    return sorted(batch, key=lambda overrides: -_planned[tuple(overrides)][0])


def pacer(batch: Sequence[Sequence[str]]) -> Pick | None:
    """For a recorded ``batch``, as the launcher runs it: the ``pick`` of ``pool.fork_map``
    that starts the waiting job expected to take longest, its expected cost times its agent's
    pace. An agent's pace is the seconds per unit of cost its jobs of the batch took; for an
    agent none of whose jobs has ended yet, that of all the jobs that ended (1 before any has);
    and at least what its running jobs have already run. So an agent found slow has its jobs
    start sooner, which the cost alone cannot know. On a tie, an agent with a job running and
    none ended goes first: its pace is only known to be at least the one it ties at, so it is
    expected to be larger (a censored time); other ties keep the batch's order. None for a
    batch with a job not recorded."""
    if not checked(batch):
        return None
    costs = [_planned[tuple(overrides)][0] for overrides in batch]
    agents = [_planned[tuple(overrides)][1] for overrides in batch]

    def pace(agent: str, took: Mapping[int, float], running: Mapping[int, float]) -> float:
        own = [i for i in took if agents[i] == agent] or list(took)
        ended = sum(took[i] for i in own) / sum(costs[i] for i in own) if own else 1.0
        passed = [running[i] / costs[i] for i in running if agents[i] == agent]
        return max([ended, *passed])

    def unended(agent: str, took: Mapping[int, float], running: Mapping[int, float]) -> bool:
        """Whether ``agent`` has a job running and none ended."""
        return any(agents[i] == agent for i in running) and all(agents[i] != agent for i in took)

    def pick(waiting: Sequence[int], took: Mapping[int, float], running: Mapping[int, float]):
        def key(i: int) -> tuple[float, bool, int]:
            agent = agents[i]
            return costs[i] * pace(agent, took, running), unended(agent, took, running), -i

        return max(waiting, key=key)

    return pick
