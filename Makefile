# Quick start: `make demo` (set-up + main job), `make test` (set-up + tests).
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.gaitgym-installed
PYTEST_ARGS ?=
# both cores (pytest-xdist; a file's tests stay on one worker, so its module fixtures are built once)
# and the slowest tests named at the end
PYTEST_RUN := -n $(or $(JOBS),2) --dist loadfile --durations=15

# The tests whose numbers come from the compiled kernels, NumPy's SIMD loops or the physics, run as
# on another CPU: Numba compiling for a generic x86-64 (no AVX, no FMA) into a cache of its own, and
# NumPy with its AVX2 / AVX-512 loops switched off (`.ci/run` runs it after `make test`).
CPU_SENSITIVE_TESTS := tests/test_agreement.py tests/test_envs_generic.py tests/test_batch.py tests/test_randomization.py \
	tests/test_core.py tests/test_pelvis.py tests/test_ankle_model.py tests/test_ankle_env.py tests/test_prosthesis.py \
	tests/test_biped.py tests/test_compass.py tests/test_residual.py tests/test_references.py tests/test_normative.py \
	tests/test_pretrained.py
GENERIC_CPU_CACHE ?= $(CURDIR)/.numba-generic-cpu

.PHONY: demo test test-slow test-generic-cpu install lint clean docs reproduce

$(STAMP): pyproject.toml
	tools/ensure_headless_gl.sh
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet torch==2.13.0
	$(BIN)/python -m pip install --quiet -e ".[dev,train,sweep,video,zoo,export,docs]"
	$(BIN)/gaitgym compile
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/gaitgym demo

test: $(STAMP)
	$(BIN)/python -m pytest $(PYTEST_RUN) $(PYTEST_ARGS)

# (the kernels compiled once for that CPU before the workers start, so that none waits for another's; the
# pelvis plans solved anew where a test needs one, into a cache of that CPU's own)
test-generic-cpu: $(STAMP)
	rm -rf $(GENERIC_CPU_CACHE)
	NUMBA_CPU_NAME=generic NUMBA_CACHE_DIR=$(GENERIC_CPU_CACHE) GAITGYM_CACHE_DIR=$(GENERIC_CPU_CACHE)/gaitgym \
		NPY_DISABLE_CPU_FEATURES="X86_V3 X86_V4 AVX512_ICL AVX512_SPR" \
		sh -c '$(BIN)/gaitgym compile --no-plans >/dev/null && $(BIN)/python -m pytest -p no:cacheprovider $(PYTEST_RUN) $(CPU_SENSITIVE_TESTS) $(PYTEST_ARGS)'

test-slow: $(STAMP)
	$(BIN)/python -m pytest -m slow $(PYTEST_RUN) $(PYTEST_ARGS)

# re-derive every published number (the cards, their suites and training runs, the README and docs
# tables, the pelvis findings, the card retrains): hours; a report of what moved, exit 1 if anything did
reproduce: $(STAMP)
	$(BIN)/python tools/reproduce.py $(if $(STAGES),--stages $(STAGES),)

lint: $(STAMP)
	$(BIN)/ruff check .

clean:
	rm -rf $(VENV) results build dist *.egg-info $(GENERIC_CPU_CACHE) docs/_build docs/_generated

# the documentation site (Sphinx + MyST + Furo), warnings as errors: docs/_build/html/index.html
docs: $(STAMP)
	$(BIN)/sphinx-build -W --keep-going -q -b html docs docs/_build/html
