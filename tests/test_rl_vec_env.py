"""The fixed-agent-set wrapper and ``sandbox.vec_env`` against what SB3 and SuperSuit expect."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest

import agents
import sandbox
from sandbox.wrappers import FixedAgents

pytest.importorskip("stable_baselines3")

from stable_baselines3 import PPO
from stable_baselines3.common.env_checker import check_env
from stable_baselines3.common.vec_env import DummyVecEnv, VecMonitor, VecNormalize

MULTI = {"scenario": "multi", "robots": 4, "max_time_s": 70.0}  # some arrive, some time out


def fuzzy_actions(controllers, obs: dict) -> dict:
    return {a: controllers[int(a[4:])].act(o) for a, o in obs.items()}


def test_fixed_agents_keeps_every_slot_and_ends_each_robot_once():
    env = FixedAgents(sandbox.parallel_env(**MULTI))
    controllers = [agents.make("fuzzy") for _ in range(4)]
    obs, _ = env.reset(seed=2)
    ends: dict[str, list[tuple[bool, bool]]] = {a: [] for a in env.possible_agents}
    finals = {}
    while env.agents:
        assert env.agents == env.possible_agents and set(obs) == set(env.possible_agents)
        running = list(env.unwrapped.agents)
        obs, rewards, terms, truncs, infos = env.step(fuzzy_actions(controllers, obs))
        assert set(terms) == set(truncs) == set(running)  # ends only for robots still running
        for agent in env.possible_agents:
            if agent in running:
                if terms[agent] or truncs[agent]:
                    ends[agent].append((terms[agent], truncs[agent]))
                    finals[agent] = dict(infos[agent])
            else:  # finished before this step
                assert not obs[agent].any() and rewards[agent] == 0.0
                assert infos[agent] == finals[agent]  # reached and success are kept
    kinds = {tuple(v[0]) for v in ends.values()}
    assert all(len(v) == 1 for v in ends.values())
    assert kinds == {(True, False), (False, True)}  # arrivals end as terminations, the limit
    for agent, info in finals.items():  # as truncations (none arrives on the limit's step)
        assert info["reached"] == ends[agent][0][0]


def test_every_slot_mode_reports_every_robot_in_every_dict_until_the_end():
    default = FixedAgents(sandbox.parallel_env(**MULTI))
    every = FixedAgents(sandbox.parallel_env(**MULTI), every_slot=True)
    controllers = [agents.make("fuzzy") for _ in range(4)]
    obs, _ = default.reset(seed=2)
    every.reset(seed=2)
    ends = {}
    while default.agents:
        step = fuzzy_actions(controllers, obs)
        obs, rewards, terms, truncs, infos = default.step(step)
        _, all_rewards, all_terms, all_truncs, all_infos = every.step(step)
        for result in (all_rewards, all_terms, all_truncs, all_infos):
            assert list(result) == every.possible_agents
        assert all_rewards == rewards and all_infos == infos  # only the ends differ
        for agent in every.possible_agents:
            if agent in terms:  # still running at this step: as the env reported it
                assert (all_terms[agent], all_truncs[agent]) == (terms[agent], truncs[agent])
                if terms[agent] or truncs[agent]:
                    ends[agent] = terms[agent], truncs[agent]
            else:  # finished before: its end again, with a zero reward
                assert (all_terms[agent], all_truncs[agent]) == ends[agent]
                assert all_rewards[agent] == 0.0
    assert every.agents == [] and set(ends) == set(every.possible_agents)
    assert {end for end in ends.values()} == {(True, False), (False, True)}


def test_supersuit_concat_vec_envs_keeps_the_final_steps_outcomes():
    """PettingZoo's SB3 tutorial recipe: SuperSuit clones the env with cloudpickle and merges
    the next episode's reset infos over the final step's."""
    import supersuit

    env = FixedAgents(sandbox.parallel_env(**MULTI))
    venv = supersuit.pettingzoo_env_to_vec_env_v1(env)
    venv = supersuit.concat_vec_envs_v1(venv, 2, num_cpus=1, base_class="stable_baselines3")
    assert venv.num_envs == 8
    controllers = [agents.make("fuzzy") for _ in range(8)]
    # seeded below SB3's wrapper, whose seed() ConcatVecEnv lacks: unseeded layouts can leave
    obs, _ = venv.venv.reset(seed=2)  # every robot short of its target
    starts = obs.copy()
    finals = []  # the slots' infos at the steps where their copy ended and restarted
    ends = 0
    for _ in range(701):  # one full 70 s episode and the first step of the next
        actions = np.stack([c.act(o) for c, o in zip(controllers, obs, strict=True)])
        obs, rewards, dones, infos = venv.step(actions)
        assert np.isfinite(rewards).all()
        ends += dones.sum()
        finals += [info for info in infos if "terminal_observation" in info]
    assert not np.array_equal(starts[:4], starts[4:])  # the two copies play different layouts
    assert len(finals) == ends == 8  # each robot ended once, so each copy ended once
    assert all(info["time_s"] > 0 for info in finals)  # not the next episode's 0.0
    assert any(info["reached"] for info in finals)


def test_supersuit_vectorises_the_fixed_agents_wrapper():
    import supersuit

    venv = supersuit.pettingzoo_env_to_vec_env_v1(FixedAgents(sandbox.parallel_env(**MULTI)))
    controllers = [agents.make("fuzzy") for _ in range(4)]
    obs, _ = venv.reset(seed=2)
    done_count = np.zeros(4, int)
    for _ in range(701):  # one full 70 s episode and the first step of the next
        actions = np.stack([c.act(o) for c, o in zip(controllers, obs, strict=True)])
        obs, _, terms, truncs, _infos = venv.step(actions)
        done_count += terms | truncs
    assert done_count.tolist() == [1, 1, 1, 1]  # each robot ended once, then the env restarted
    assert all(obs[:, 5] > 0)  # fresh observations of the new episode, not zeros


class OneRobot(gymnasium.Env):
    """The reference: a single-robot scenario as a gymnasium env, with the episode seeds that
    ``sandbox.vec_env`` draws for one copy, so SB3's own DummyVecEnv can run it."""

    def __init__(self, sequence: np.random.SeedSequence, **config):
        self.env = sandbox.parallel_env(**config)
        self.observation_space = self.env.observation_space("sur_0")
        self.action_space = self.env.action_space("sur_0")
        self.stream = np.random.default_rng(sequence)

    def reset(self, seed=None, options=None):
        obs, infos = self.env.reset(seed=int(self.stream.integers(2**63)))
        return obs["sur_0"], infos["sur_0"]

    def step(self, action):
        obs, rewards, terms, truncs, infos = self.env.step({"sur_0": action})
        return obs["sur_0"], rewards["sur_0"], terms["sur_0"], truncs["sur_0"], infos["sur_0"]


def test_vec_env_steps_like_sb3s_dummy_vec_env_on_one_robot():
    config = {"scenario": "front", "max_time_s": 3.0, "normalize_obs": True}
    check_env(OneRobot(np.random.SeedSequence(0), **config))
    ours = sandbox.vec_env(3, **config)
    ours.seed(7)
    children = np.random.SeedSequence(7).spawn(3)
    reference = DummyVecEnv([lambda s=s: OneRobot(s, **config) for s in children])
    np.testing.assert_array_equal(ours.reset(), reference.reset())
    rng = np.random.default_rng(0)
    dones = 0
    for _ in range(75):  # 2.5 episodes of 30 steps
        actions = rng.uniform(-1, 1, (3, 2)).astype(np.float32)
        a, b = ours.step(actions), reference.step(actions)
        for mine, theirs in zip(a[:3], b[:3], strict=True):
            np.testing.assert_array_equal(mine, theirs)
        for mine, theirs in zip(a[3], b[3], strict=True):
            assert mine.keys() == theirs.keys()
            for key in ("TimeLimit.truncated", "terminal_observation", "reached", "success"):
                np.testing.assert_array_equal(mine.get(key), theirs.get(key))
        dones += a[2].sum()
    assert dones == 3 * 2  # every copy truncated twice at 3 s


def test_copies_draw_their_own_layouts_and_seed_repeats_them():
    venv = sandbox.vec_env(3, scenario="random", obstacles=20)
    venv.seed(1)
    first = venv.reset()
    assert len({row.tobytes() for row in first}) == 3  # three different fields
    venv.seed(1)
    np.testing.assert_array_equal(venv.reset(), first)
    venv.seed(2)
    assert not np.array_equal(venv.reset(), first)
    assert venv.get_attr("max_time_s") == [240.0] * 3
    assert venv.env_method("state", indices=[1])[0].shape == venv.get_attr("state_space")[1].shape


def test_subprocesses_give_the_slots_of_one_process():
    config = {"scenario": "multi", "robots": 4, "normalize_obs": True}
    results = []
    for procs in (1, 2):
        venv = sandbox.vec_env(3, n_procs=procs, **config)
        venv.seed(5)
        steps = [venv.reset()]
        rng = np.random.default_rng(0)
        for _ in range(50):
            obs, rewards, dones, _ = venv.step(rng.uniform(-1, 1, (12, 2)))
            steps += [obs, rewards, dones]
        venv.close()
        results.append(steps)
    for a, b in zip(*results, strict=True):
        np.testing.assert_array_equal(a, b)


def test_ppo_with_a_seed_learns_on_the_vec_env():
    venv = sandbox.vec_env(2, scenario="multi", robots=4, normalize_obs=True)
    venv = VecNormalize(VecMonitor(venv, info_keywords=("success",)))
    model = PPO("MlpPolicy", venv, n_steps=64, batch_size=128, n_epochs=1, seed=3, device="cpu")
    model.learn(total_timesteps=1024)  # SuperSuit's ConcatVecEnv crashes here without seed()
    assert model.num_timesteps == 1024
    assert venv.observation_space.shape == (9,) and venv.num_envs == 8


def test_an_arrival_on_the_time_limits_step_is_a_termination_for_sb3():
    from tests.helpers.worlds import arrival_step

    steps = arrival_step()
    venv = sandbox.vec_env(1, scenario="front_agents", target=[0.3, 0.95], max_cycles=steps)
    venv.seed(0)
    venv.reset()
    venv.env_method("reset", seed=0)  # the layout arrival_step measured
    for _ in range(steps):
        _, _, dones, infos = venv.step(np.tile([0.5, 0.0], (2, 1)))
    assert dones.tolist() == [True, True]
    assert infos[0]["reached"] and not infos[0]["TimeLimit.truncated"]  # no bootstrap there
    assert infos[1]["TimeLimit.truncated"]
