# Two entry points on a fresh machine with Python 3.11 and pip:
#   make sweep   creates .venv, installs the project, runs the default study
#   make test    creates .venv, installs the dev, docs, marl (rl, BenchMARL, RLlib, skrl) and
#                orca extras, runs the whole test suite and builds the docs site
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
DEV_STAMP := $(VENV)/.installed-dev
export SDL_VIDEODRIVER ?= dummy
export MPLBACKEND ?= Agg
export NO_MKDOCS_2_WARNING ?= 1

.PHONY: sweep test lint bench readme readme-rl leaderboard docs docs-serve install install-dev recipe-agilerl clean

$(PY):
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip

# Each install ends with the warm-up: every numba kernel compiled once, in one process, and
# cached beside its module, so that no sweep worker or test process compiles it again. The
# project's own modules are byte-compiled too, as pip does for every package it installs but an
# editable one: a sweep's processes then load them instead of compiling them (0.1 s each).
PACKAGES := sandbox agents experiments conf hydra_plugins integrations
$(STAMP): pyproject.toml | $(PY)
	$(PY) -m pip install --quiet -e .
	$(PY) -m compileall -q $(PACKAGES)
	$(PY) -m experiments.launching.warmup
	touch $@

$(DEV_STAMP): pyproject.toml | $(PY)
	$(PY) -m pip install --quiet -e ".[dev,docs,marl,orca]"  # torch pinned (see pyproject.toml)
	$(PY) -m compileall -q $(PACKAGES)
	$(PY) -m experiments.launching.warmup
	touch $@ $(STAMP)

install: $(STAMP)
install-dev: $(DEV_STAMP)

sweep: $(STAMP)
	$(PY) -m experiments.sweep obstacles=20,30 $(ARGS)

test: $(DEV_STAMP)
	$(PY) -m ruff check .
	$(PY) -m ruff format --check .
	$(PY) -m mkdocs build --strict --quiet
	$(PY) -m pytest -q -n 2 --dist worksteal $(ARGS)

lint: $(DEV_STAMP)
	$(PY) -m ruff check --fix .
	$(PY) -m ruff format .

bench: $(DEV_STAMP)
	$(PY) -m pip install --quiet -e ".[dev,bench]"
	$(PY) -m benchmarks.world_step
	$(PY) -m benchmarks.against_revision
	$(PY) -m benchmarks.env_step
	$(PY) -m benchmarks.ocean
	$(PY) -m benchmarks.sweep_workers
	$(PY) -m benchmarks.sweep_overhead
	$(PY) -m benchmarks.compile_times
	$(PY) -m benchmarks.controllers
	$(PY) -m benchmarks.fuzzy_speed
	$(PY) -m benchmarks.train_step

# The tables and figures the README and the docs show, regenerated from real runs.
FIGURES := docs/figures
readme: $(STAMP)
	mkdir -p $(FIGURES)
	$(PY) -m experiments.sweep obstacles=20,30
	cp results/latest/comparison.md $(FIGURES)/sweep_comparison.md
	cp results/latest/figures/sweep_obstacles.png $(FIGURES)/
	$(PY) -m experiments.reproduce
	cp results/latest/report.md $(FIGURES)/reproduction_report.md
	cp results/latest/claims.csv $(FIGURES)/reproduction_claims.csv
	cp results/latest/ablation/figures/trajectories_front_reading_paper.png $(FIGURES)/trajectories_front.png
	cp results/latest/ablation/figures/trajectories_side_reading_paper.png $(FIGURES)/trajectories_side.png
	cp results/latest/figures/path_time.png $(FIGURES)/
	$(PY) -m experiments.sweep experiment=speeds
	cp results/latest/verdict.txt $(FIGURES)/speeds_verdict.txt
	cp results/latest/figures/sweep_obstacle_speed.png $(FIGURES)/
	$(PY) -m experiments.sweep experiment=eddy
	cp results/latest/summary.md $(FIGURES)/eddy_summary.md
	cp results/latest/figures/sweep_peak_speed_m_s.png $(FIGURES)/eddy_peak_speed.png
	$(PY) -m experiments.sweep experiment=crosstalk
	cp results/latest/summary.md $(FIGURES)/crosstalk_summary.md
	$(PY) examples/04_scenario_pictures.py $(FIGURES)
	$(PY) -m agents.fuzzy --plot $(FIGURES)/fuzzy_surfaces.png
	$(MAKE) readme-rl

# The Training with RL section: the shipped checkpoints (checkpoints/README.md), then the
# leaderboard, which plays them against every other controller.
SAFE := env.terminate_on_collision=true env.reward.contact=-10 train.batch_size=512 train.n_epochs=5
SHIP := policy.pt normalization.npz checkpoint.json config.yaml train.log curve.csv curve.png
# The 4-robot policy in four runs: from scratch with contacts that do not end the episode (a
# contact and every second in contact cost reward), then three times on from the learner
# before, each time with a dearer contact or a smaller learning rate. The first three runs ship
# as stage1/, stage2/ and stage3/, what the next one continues from.
MULTI4 := scenario=multi robots=4 'sensor=[sonar,neighbours]' env.terminate_on_collision=false \
	env.reward.in_contact_per_s=-5 train.batch_size=512 train.n_epochs=5 n_envs=8 log_every=262144
STAGE1 := checkpoints/ppo_multi4_neighbours/stage1
STAGE2 := checkpoints/ppo_multi4_neighbours/stage2
STAGE3 := checkpoints/ppo_multi4_neighbours/stage3
readme-rl: $(DEV_STAMP)
	$(PY) -m experiments.train scenario=solo robots=null n_envs=16 $(SAFE) steps=524288 \
		log_every=131072
	mkdir -p checkpoints/ppo_solo && cd results/train/latest && cp $(SHIP) $(CURDIR)/checkpoints/ppo_solo/
	$(PY) -m experiments.train $(MULTI4) env.reward.contact=-10 steps=12582912
	rm -rf checkpoints/ppo_multi4_neighbours && mkdir -p $(STAGE1) $(STAGE2) $(STAGE3)
	cd results/train/latest && cp $(SHIP) trainer.pt trainer.npz $(CURDIR)/$(STAGE1)/
	$(PY) -m experiments.train $(MULTI4) env.reward.contact=-25 train.learning_rate=1e-4 \
		steps=6291456 init=$(STAGE1)
	cd results/train/latest && cp $(SHIP) trainer.pt trainer.npz $(CURDIR)/$(STAGE2)/
	$(PY) -m experiments.train $(MULTI4) env.reward.contact=-50 train.learning_rate=5e-5 \
		steps=6291456 init=$(STAGE2)
	cd results/train/latest && cp $(SHIP) trainer.pt trainer.npz $(CURDIR)/$(STAGE3)/
	$(PY) -m experiments.train $(MULTI4) env.reward.contact=-50 train.learning_rate=2.5e-5 \
		steps=6291456 init=$(STAGE3)
	cd results/train/latest && cp $(SHIP) $(CURDIR)/checkpoints/ppo_multi4_neighbours/
	for run in ppo_solo ppo_multi4_neighbours; do \
		cp checkpoints/$$run/curve.png $(FIGURES)/curve_$$run.png; done
	for stage in stage1 stage2 stage3; do cp checkpoints/ppo_multi4_neighbours/$$stage/curve.png \
		$(FIGURES)/curve_ppo_multi4_neighbours_$$stage.png; done
	$(MAKE) leaderboard

# Every controller on every named task (conf/leaderboard.yaml): docs/figures/leaderboard.md.
leaderboard: $(DEV_STAMP)
	$(PY) -m experiments.leaderboard --publish $(FIGURES)/leaderboard.md

# The docs site (the docs extra, installed by install-dev): built strict, so that a broken link
# or API reference fails.
docs: $(DEV_STAMP)
	$(PY) -m mkdocs build --strict

docs-serve: $(DEV_STAMP)
	$(PY) -m mkdocs serve

# AgileRL pins pymunk<7.4 and TensorDict 0.13 (TorchRL 0.11 needs 0.11): a venv of its own, its
# smoke test, then its recipe (examples/12_agilerl_ippo.py) on multi with 4 robots.
AGILERL_VENV ?= .venv-agilerl
recipe-agilerl:
	$(PYTHON) -m venv $(AGILERL_VENV)
	$(AGILERL_VENV)/bin/python -m pip install --quiet --upgrade pip
	$(AGILERL_VENV)/bin/python -m pip install --quiet -e ".[agilerl]" pytest
	$(AGILERL_VENV)/bin/python -m pytest -q -p no:cacheprovider tests/test_recipes_agilerl.py
	$(AGILERL_VENV)/bin/python examples/12_agilerl_ippo.py $(or $(STEPS),20000)

clean:
	rm -rf $(VENV) $(AGILERL_VENV) build *.egg-info
