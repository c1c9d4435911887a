# uavdsl — developer and user entry points. Needs only python3 (>= 3.11), pip and make.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-dev
DEMO   := $(VENV)/.installed-demo

.PHONY: demo test test-fast lint format docs schema snapshots performance figures install clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

install: $(STAMP)

# The demo needs only uavdsl and matplotlib (the `plot` extra), not the test and lint tools.
$(DEMO): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[plot]"
	touch $(DEMO)

## demo: install, solve the quickstart mission into out/quickstart[-N], verify and plot it
demo: $(DEMO)
	mkdir -p out
	cd out && ../$(BIN)/uavdsl solve ../missions/quickstart.yaml
	@latest="$$(ls -td out/quickstart* | head -1)"; \
	  $(BIN)/uavdsl verify "$$latest" && $(BIN)/uavdsl plot "$$latest"

## test: install and run the whole test suite (solver tests included), 2 workers
test: $(STAMP)
	$(BIN)/python -m pytest -n 2 -q

## test-fast: skip the tests marked slow
test-fast: $(STAMP)
	$(BIN)/python -m pytest -n 2 -q -m "not slow"

## lint: ruff (lint + format check) and mypy (strict)
lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	mkdir -p build/mypy && ln -sfn ../../plugins build/mypy/uavdsl_plugins
	MYPYPATH=build/mypy $(BIN)/mypy -p uavdsl -p uavdsl_plugins

format: $(STAMP)
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

## docs / schema: regenerate the generated pages and schemas
docs: $(STAMP)
	$(BIN)/uavdsl docs --force
schema: $(STAMP)
	$(BIN)/uavdsl schema --force

## snapshots: rewrite the formulation snapshots tests/snapshots/<mission>/*.lp (review the diff)
snapshots: $(STAMP)
	$(BIN)/python -m uavdsl.snapshot tests/snapshots

## figures: solve every shipped mission (2 at a time, 120 s each) and regenerate its figure in
## docs/figures/missions/ (about 10 min on 2 cores)
figures: $(STAMP)
	mkdir -p out/figures docs/figures/missions
	ls missions/*.yaml | xargs -P 2 -I{} sh -c 'n=$$(basename {} .yaml); \
	  $(BIN)/uavdsl solve {} -o out/figures/$$n --force -q --time-limit 120 --plot png >/dev/null; \
	  cp out/figures/$$n/plot.png docs/figures/missions/$$n.png && echo "figure: $$n"'

## performance: run (or --resume) the benchmarks of docs/performance.md and refill its tables
## (about 2.7 h on 2 cores; the runs stay in out/bench-*, so an interrupted run resumes)
performance: $(STAMP)
	$(BIN)/uavdsl bench benchmarks/proof.yaml -o out/bench-proof --resume --doc docs/performance.md
	$(BIN)/uavdsl bench benchmarks/fleet4.yaml -o out/bench-fleet4 --resume --doc docs/performance.md
	$(BIN)/uavdsl bench benchmarks/threads.yaml -o out/bench-threads --workers 1 --resume --doc docs/performance.md
	$(BIN)/uavdsl bench benchmarks/quick.yaml -o out/bench-quick --resume --doc docs/performance.md
	$(BIN)/uavdsl bench benchmarks/medium.yaml -o out/bench-medium --resume --doc docs/performance.md
	$(BIN)/uavdsl bench benchmarks/paper-long.yaml -o out/bench-paper-long --resume --doc docs/performance.md
	$(BIN)/uavdsl bench benchmarks/race.yaml -o out/bench-race --workers 1 --resume --doc docs/performance.md
	$(BIN)/uavdsl bench benchmarks/growth-nf.yaml -o out/bench-growth-nf --resume --doc docs/performance.md
	$(BIN)/uavdsl bench benchmarks/growth-fleet.yaml -o out/bench-growth-fleet --resume --doc docs/performance.md
	$(BIN)/uavdsl bench benchmarks/paper-4.2.yaml -o out/bench-paper-4.2 --resume --doc docs/performance.md

clean:
	rm -rf $(VENV) build out .pytest_cache .mypy_cache .ruff_cache
