"""The order a sweep's jobs start in, and the checks Hydra's sweeper skips."""

from __future__ import annotations

import json

import pytest
from hydra.core.plugins import Plugins
from hydra.utils import get_class
from omegaconf import open_dict

from experiments import cli, progress, schedule
from tests.test_sweep import TINY, sweep


def job(*overrides: str):
    """A job's overrides and its composed config, without the ``hydra`` node (as
    ``cli.preflight`` gives it)."""
    cfg = cli.master_config("sweep", list(overrides))
    with open_dict(cfg):
        del cfg["hydra"]
    return list(overrides), cfg


@pytest.fixture(autouse=True)
def forget():
    yield
    schedule.remember([])


def test_more_obstacles_seeds_and_robots_cost_more():
    base = schedule.expected_cost(job("obstacles=20")[1])
    assert schedule.expected_cost(job("obstacles=30")[1]) == pytest.approx(base * 31 / 21)
    assert schedule.expected_cost(job("obstacles=20", "seeds=10")[1]) == pytest.approx(base / 3)
    chunked = job("obstacles=20", "chunk=20", "part=1")[1]  # seeds 20-29 of 30
    assert schedule.expected_cost(chunked) == pytest.approx(base / 3)
    # 4 robots in the ring of conf/scenario/multi.yaml: 6 obstacles, 1 mover, 4 robots each
    multi = schedule.expected_cost(job("scenario=multi", "env.max_time_s=240")[1])
    assert multi == pytest.approx(base * 4 * (4 + 6 + 1) / 21)
    front = job("scenario=front")[1]  # one robot and the mover its reading selects
    assert schedule.expected_cost(front) == pytest.approx(30 * front.scenario.max_time_s * 2)


def test_the_longest_recorded_jobs_start_first_and_ties_keep_their_order():
    jobs = [job(f"agent={a}", f"obstacles={n}") for a in ("fuzzy", "basic") for n in (20, 30)]
    schedule.remember(jobs)
    batch = [overrides for overrides, _ in jobs]
    assert schedule.checked(batch)
    assert [o[1] for o in schedule.ordered(batch)] == ["obstacles=30"] * 2 + ["obstacles=20"] * 2
    assert [o[0] for o in schedule.ordered(batch)] == ["agent=fuzzy", "agent=basic"] * 2


def pacer_of(*conditions: str):
    """The pacer of a recorded batch: fuzzy, basic and apf jobs per condition, in that order."""
    jobs = [job(f"agent={a}", c) for c in conditions for a in ("fuzzy", "basic", "apf")]
    schedule.remember(jobs)
    return schedule.pacer([overrides for overrides, _ in jobs])


def test_before_any_job_ends_the_pacer_starts_the_costliest_and_ties_keep_their_order():
    pick = pacer_of("obstacles=30", "obstacles=20")
    assert pick((3, 4, 5), {}, {}) == 3  # three 20-obstacle jobs: the first
    assert pick((1, 2, 3, 4, 5), {}, {0: 1.0}) == 1  # a 30-obstacle one before them


def test_an_agent_found_slow_has_its_jobs_start_sooner():
    pick = pacer_of("obstacles=30", "obstacles=20")
    took = {0: 2.0, 1: 10.0}  # fuzzy and basic at 30 obstacles; apf not yet
    assert pick((3, 4, 5), took, {}) == 4  # basic, 5 times slower than fuzzy
    assert pick((3, 5), took, {}) == 5  # apf at the pace of both: 3 times fuzzy's
    assert pick((3, 5), {0: 2.0, 2: 1.0}, {}) == 3  # apf found faster than fuzzy


def test_a_running_job_that_has_run_long_makes_its_agent_slow():
    pick = pacer_of("obstacles=30", "obstacles=20")
    assert pick((3, 4), {0: 2.0}, {1: 8.0}) == 4  # basic past 4 times fuzzy's pace


def test_on_a_tie_an_agent_still_running_its_first_job_goes_first():
    pick = pacer_of("obstacles=30", "obstacles=20")
    # basic has run half fuzzy's time: both at fuzzy's pace, but basic's is only a lower bound
    assert pick((3, 4), {0: 2.0}, {1: 1.0}) == 4
    assert pick((3, 4), {0: 2.0}, {1: 2.0}) == 4  # the default sweep's tie: both ran as long
    assert pick((3, 5), {0: 2.0}, {1: 1.0}) == 3  # apf has no job running: fuzzy's order
    assert pick((3, 4), {0: 2.0, 1: 2.0}, {}) == 3  # both ended: the batch's order


def test_a_batch_with_a_job_the_checks_did_not_see_has_no_pacer():
    schedule.remember([job("obstacles=20")])
    assert schedule.pacer([["obstacles=20"], ["obstacles=30"]]) is None


def test_a_batch_with_a_job_the_checks_did_not_see_keeps_the_grid_order():
    schedule.remember([job("obstacles=20")])
    batch = [["obstacles=20"], ["obstacles=30"]]
    assert not schedule.checked(batch)
    assert schedule.ordered(batch) == batch


def test_hydra_overrides_are_not_part_of_a_jobs_record():
    schedule.remember([job("obstacles=20", "hydra.launcher.n_jobs=2")])
    assert schedule.checked([["obstacles=20"]])


class Loader:
    """A config loader that records which jobs it composes."""

    def __init__(self) -> None:
        self.composed: list[list[str]] = []

    def load_sweep_config(self, master_config, sweep_overrides):
        self.composed.append(list(sweep_overrides))


def planned(loader: Loader):
    """The sweeper of ``conf/hydra/sweeper/planned.yaml``, as Hydra's plugin scan loads it (the
    scan executes the sweeper modules afresh), with ``loader`` as its config loader."""
    Plugins.instance()
    sweeper = get_class("hydra_plugins.sur_sweeper.planned_sweeper.PlannedSweeper")(None, None)
    sweeper.config_loader, sweeper.config = loader, object()
    return sweeper


def test_the_sweeper_composes_only_the_jobs_the_checks_did_not():
    schedule.remember([job("obstacles=20")])
    loader = Loader()
    planned(loader).validate_batch_is_legal([["obstacles=20"]])
    assert loader.composed == []
    planned(loader).validate_batch_is_legal([["obstacles=20"], ["obstacles=30"]])
    assert loader.composed == [["obstacles=20"], ["obstacles=30"]]  # Hydra's own check


def test_a_sweep_starts_its_longest_job_first(tmp_path):
    done = sweep(tmp_path, *TINY, "agent=basic", "obstacles=2,6")
    assert done.returncode == 0, done.stderr
    (folder,) = (tmp_path / "results" / "sweep").iterdir()
    lines = (folder / progress.FILE).read_text().splitlines()[1:]  # after the header
    ended = [json.loads(line)["job"] for line in lines]  # in the order they ran: one worker
    assert len(ended) == 2 and "obstacles=6" in ended[0] and "obstacles=2" in ended[1]
