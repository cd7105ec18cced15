# Two entry points on a fresh machine with Python 3.11 and pip:
#   make sweep   creates .venv, installs the project, runs the default study
#   make test    creates .venv, installs the dev extras, runs the whole test suite
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
DEV_STAMP := $(VENV)/.installed-dev
export SDL_VIDEODRIVER ?= dummy
export MPLBACKEND ?= Agg

.PHONY: sweep test lint format bench install install-dev clean

$(PY):
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip

$(STAMP): pyproject.toml | $(PY)
	$(PY) -m pip install --quiet -e .
	touch $@

$(DEV_STAMP): pyproject.toml | $(PY)
	$(PY) -m pip install --quiet -e ".[dev]"
	touch $@ $(STAMP)

install: $(STAMP)
install-dev: $(DEV_STAMP)

sweep: $(STAMP)
	$(PY) -m experiments.sweep obstacles=20,30 $(ARGS)

test: $(DEV_STAMP)
	$(PY) -m ruff check .
	$(PY) -m ruff format --check .
	$(PY) -m pytest -q -n 2 $(ARGS)

lint: $(DEV_STAMP)
	$(PY) -m ruff check --fix .
	$(PY) -m ruff format .

bench: $(DEV_STAMP)
	$(PY) -m pip install --quiet -e ".[bench]"
	$(PY) benchmarks/world_step.py

clean:
	rm -rf $(VENV) build *.egg-info
