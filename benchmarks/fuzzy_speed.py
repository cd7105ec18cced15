"""Speed of the fuzzy planner's inference next to scikit-fuzzy's, measured in the same run.

Prints, for the default rule base (graded table, nearest_side) and for all_rules, the time of
one decision through: the exact compiled ``infer_one``; ``infer`` batched over 16 robots; the
response table (compiled and scipy lookups); and scikit-fuzzy's ``ControlSystemSimulation``
(one robot per ``compute``, and its array mode over 16 robots), built from the same YAML by the
tests' oracle. Inputs sit on the tests' lattice, where that oracle is exact, so the printed max
difference checks that both sides computed the same thing. Times are printed, never asserted.

Run: ``python -m benchmarks.fuzzy_speed``.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import time
import warnings

import numpy as np

from agents.fuzzy import ResponseTable, RuleBase, infer, infer_one
from tests.helpers.skfuzzy_reference import SIDES, K, lattice, skfuzzy_simulation

N_ROBOTS = 16


def per_call_us(fn, calls: int, seconds: float = 1.0) -> float:
    """Best mean time of ``fn()`` over repeated timed rounds of ``calls`` calls, in us."""
    fn()
    best, spent = math.inf, 0.0
    while spent < seconds:
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        took = time.perf_counter() - start
        best, spent = min(best, took / calls), spent + took
    return best * 1e6


class SkfuzzyPlanner:
    """scikit-fuzzy's simulation of one rule base, one robot per ``compute``."""

    def __init__(self, rules: RuleBase):
        levels = np.arange(K + 1) / K
        self.all_rules = rules.combine == "all_rules"
        self.tie_to_target = rules.tie == "target"
        if self.all_rules:
            self.sims = [skfuzzy_simulation(rules.table, rules.vz, SIDES, levels)]
        else:
            self.sims = [skfuzzy_simulation(rules.table, rules.vz, (s,), levels) for s in SIDES]

    def decide(self, d_left_cm, d_right_cm, alpha_deg) -> tuple[float, float]:
        if self.all_rules:
            sim = self.sims[0]
            sim.input["d_left"], sim.input["d_right"] = d_left_cm, d_right_cm
        else:
            tie = d_left_cm == d_right_cm and self.tie_to_target and alpha_deg < 0
            sim = self.sims[1 if d_left_cm > d_right_cm or tie else 0]  # as the tests' oracle
            sim.input["d"] = min(d_left_cm, d_right_cm)
        sim.input["alpha"] = alpha_deg
        sim.compute()
        return sim.output["theta"], sim.output["step"]


def cycled(fn, items):
    """A no-argument call of ``fn`` on the next of ``items``, round and round."""
    following = itertools.cycle(items).__next__
    return lambda: fn(*following())


def bench(rules: RuleBase, n_inputs: int = 400) -> None:
    rng = np.random.default_rng(0)
    d_cm, alpha_deg = lattice("d_cm"), lattice("alpha_deg")
    picks = [
        rng.choice(d_cm, n_inputs),
        rng.choice(d_cm, n_inputs),
        rng.choice(alpha_deg, n_inputs),
    ]
    paper = [tuple(map(float, x)) for x in zip(*picks, strict=True)]
    si = [(a / 100, b / 100, -math.radians(c)) for a, b, c in paper]
    batches = [tuple(b.T) for b in np.array_split(np.array(si), n_inputs // N_ROBOTS)]
    table = ResponseTable.build(rules)
    scipy_table = dataclasses.replace(table, interpolator="scipy")
    skf = SkfuzzyPlanner(rules)
    sk_batch = skfuzzy_simulation(
        rules.table, rules.vz, SIDES if skf.all_rules else SIDES[:1], np.arange(K + 1) / K
    )

    def sk_array(d_left_m, d_right_m, alpha_rad):
        if skf.all_rules:
            sk_batch.input["d_left"], sk_batch.input["d_right"] = 100 * d_left_m, 100 * d_right_m
        else:  # one side's table for all robots: the cost is the same
            sk_batch.input["d"] = 100 * np.minimum(d_left_m, d_right_m)
        sk_batch.input["alpha"] = -np.degrees(alpha_rad)
        sk_batch.compute()

    paths = [  # name, call, calls per timed round, robots per call
        ("exact infer_one", cycled(lambda *x: infer_one(*x, rules), si), 2000, 1),
        (f"exact infer, {N_ROBOTS} robots", cycled(lambda *x: infer(*x, rules), batches), 500,
         N_ROBOTS),
        ("table infer_one (compiled)", cycled(table.infer_one, si), 2000, 1),
        (f"table infer, {N_ROBOTS} robots", cycled(table.infer, batches), 500, N_ROBOTS),
        ("table infer_one (scipy)", cycled(scipy_table.infer_one, si), 100, 1),
        ("skfuzzy compute, 1 robot", cycled(skf.decide, paper), 20, 1),
        (f"skfuzzy array mode, {N_ROBOTS} robots", cycled(sk_array, batches), 5, N_ROBOTS),
    ]  # fmt: skip
    timed = [(name, per_call_us(call, calls), robots) for name, call, calls, robots in paths]
    sk_us_per_decision = timed[5][1]
    print(f"\n{rules.table} / {rules.combine} (VZ read as {rules.vz})")
    print(f"{'path':>30} {'us/call':>10} {'decisions/s':>12} {'vs skfuzzy':>11}")
    for name, us, robots in timed:
        speedup = sk_us_per_decision * robots / us
        print(f"{name:>30} {us:>10.2f} {robots * 1e6 / us:>12,.0f} {speedup:>10.0f}x")
    got = np.array([infer_one(*x, rules) for x in si[:100]])
    want = np.array([skf.decide(*x) for x in paper[:100]])
    theta_diff_deg = np.abs(-np.degrees(got[:, 0]) - want[:, 0]).max()
    step_diff = np.abs(got[:, 1] - want[:, 1]).max()
    print(
        f"max |exact - skfuzzy| (100 inputs): theta {theta_diff_deg:.1e} deg, S_a {step_diff:.1e}"
    )


def main() -> None:
    warnings.filterwarnings("ignore", category=DeprecationWarning)  # skfuzzy's np.maximum call
    for combine in ("nearest_side", "all_rules"):
        bench(RuleBase.from_yaml("graded", combine))


if __name__ == "__main__":
    main()
