"""Checkpoints are data: ``agents.checkpoint`` loads weights and statistics, never code."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sandbox.config.rules import ConfigError
from tests.helpers.commands import RunsCode

torch = pytest.importorskip("torch")
pytest.importorskip("stable_baselines3")

from agents import checkpoint  # noqa: E402
from agents.learned import LearnedController  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted(p for p in (ROOT / "checkpoints").iterdir() if p.is_dir())


def sb3_checkpoint(folder: Path, obs_size: int = 9) -> tuple:
    """An untrained SB3 PPO and a VecNormalize with running statistics of random observations,
    written as a checkpoint into ``folder`` as experiments.train writes one: (policy, norm)."""
    import gymnasium
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    class Box(gymnasium.Env):
        observation_space = gymnasium.spaces.Box(-1, 1, (obs_size,), np.float32)
        action_space = gymnasium.spaces.Box(-1, 1, (2,), np.float32)

    norm = VecNormalize(DummyVecEnv([Box]), clip_obs=3.0)
    rng = np.random.default_rng(1)
    norm.obs_rms.update(rng.normal(0.2, 0.5, (500, obs_size)))
    model = PPO("MlpPolicy", norm, policy_kwargs={"net_arch": [32, 16]}, device="cpu", seed=3)
    spec, weights = checkpoint.from_sb3(model.policy)
    meta = {
        "obs_size": obs_size,
        "normalize_obs": False,
        "obs_scale": [1.0] * obs_size,
        "normalization": {"clip_obs": 3.0, "epsilon": float(norm.epsilon)},
    }
    folder.mkdir(parents=True, exist_ok=True)
    checkpoint.save(folder, spec, weights, norm.obs_rms.mean, norm.obs_rms.var, meta)
    return model.policy, norm


def test_the_controller_acts_as_sb3s_own_policy_on_its_normalised_observation(tmp_path):
    policy, norm = sb3_checkpoint(tmp_path / "run")
    controller = LearnedController(str(tmp_path / "run"))
    obs = np.random.default_rng(2).uniform(-1, 1, (256, 9)).astype(np.float32)
    theirs, _ = policy.predict(norm.normalize_obs(obs).astype(np.float32), deterministic=True)
    np.testing.assert_array_equal(controller.decide(obs), np.clip(theirs, -1, 1))


def test_weights_carrying_a_pickle_payload_are_refused_and_never_run(tmp_path):
    sb3_checkpoint(tmp_path / "run")
    marker = tmp_path / "ran"
    weights = torch.load(tmp_path / "run" / checkpoint.WEIGHTS, weights_only=True)
    torch.save({**weights, "0.weight": RunsCode(marker)}, tmp_path / "run" / checkpoint.WEIGHTS)
    with pytest.raises(ConfigError, match=r"policy\.pt refused: torch\.load\(weights_only=True\)"):
        checkpoint.load(tmp_path / "run")
    assert not marker.exists()


def test_statistics_in_object_arrays_are_refused_and_never_run(tmp_path):
    sb3_checkpoint(tmp_path / "run")
    marker = tmp_path / "ran"
    payload = np.array([RunsCode(marker)] * 9, dtype=object)
    with open(tmp_path / "run" / checkpoint.NORMALIZATION, "wb") as f:
        np.savez(f, mean=payload, var=np.ones(9))
    with pytest.raises(ConfigError, match=r"normalization\.npz refused"):
        checkpoint.load(tmp_path / "run")
    assert not marker.exists()


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"activation": "os.system"}, "names the activation 'os.system'; allowed"),
        ({"hidden": [32, 17]}, r"do not fit the network checkpoint\.json describes"),
        ({"obs_size": 10}, r"do not fit the network checkpoint\.json describes"),
    ],
)
def test_a_network_other_than_the_weights_is_refused(tmp_path, change, message):
    import json

    sb3_checkpoint(tmp_path / "run")
    path = tmp_path / "run" / checkpoint.META
    meta = json.loads(path.read_text())
    path.write_text(json.dumps({**meta, "policy": {**meta["policy"], **change}}))
    with pytest.raises(ConfigError, match=message):
        checkpoint.load(tmp_path / "run")


def test_a_sweep_given_a_pickle_payload_exits_2_with_one_line_and_runs_nothing(tmp_path):
    sb3_checkpoint(tmp_path / "run")
    marker = tmp_path / "ran"
    weights = torch.load(tmp_path / "run" / checkpoint.WEIGHTS, weights_only=True)
    torch.save({**weights, "0.weight": RunsCode(marker)}, tmp_path / "run" / checkpoint.WEIGHTS)
    args = ["scenario=solo", "agent=learned", f"checkpoint={tmp_path / 'run'}", "seeds=1"]
    done = subprocess.run(
        [sys.executable, "-m", "experiments.sweep", *args],
        cwd=ROOT,
        env={**os.environ, "SUR_RESULTS": str(tmp_path / "results"), "SDL_VIDEODRIVER": "dummy"},
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 2, done.stderr[-2000:]
    assert done.stderr.strip().count("\n") == 0 and "policy.pt refused" in done.stderr
    assert "Traceback" not in done.stderr and not marker.exists()


@pytest.mark.parametrize("folder", SHIPPED, ids=[p.name for p in SHIPPED])
def test_every_shipped_checkpoint_loads_as_data_with_its_curve_and_config(folder):
    _, stats, meta = checkpoint.load(folder)
    assert len(meta["observation_fields"]) == meta["obs_size"] == stats["mean"].shape[0]
    for name in ("config.yaml", "curve.csv", "curve.png", "train.log"):
        assert (folder / name).is_file(), name
    assert not [p.name for p in folder.iterdir() if p.suffix in (".pkl", ".zip", ".pickle")]


def test_agents_make_builds_a_learned_controller_from_its_checkpoint():
    import agents

    controller = agents.make("learned", checkpoint=str(ROOT / "checkpoints" / "ppo_solo"))
    controller.reset(seed=0)
    action = controller.act(np.zeros(9, dtype=np.float32))
    assert isinstance(controller, LearnedController) and action.shape == (2,)
    assert np.all(np.abs(action) <= 1.0)


THREADS = "from agents.learned import LearnedController; import torch; import sys; "


@pytest.mark.parametrize(
    ("omp", "key", "expected"),
    [(None, "None", 1), ("2", "None", 2), (None, "2", 2)],
    ids=["default-one", "OMP_NUM_THREADS", "config-key"],
)
def test_the_learned_controller_runs_torch_on_one_thread_unless_told(tmp_path, omp, key, expected):
    sb3_checkpoint(tmp_path / "run")
    code = (
        f"{THREADS}LearnedController({str(tmp_path / 'run')!r}, torch_threads={key}); "
        "print(torch.get_num_threads())"
    )
    env = {k: v for k, v in os.environ.items() if k != "OMP_NUM_THREADS"}
    if omp is not None:
        env["OMP_NUM_THREADS"] = omp
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert int(done.stdout.split()[-1]) == expected
