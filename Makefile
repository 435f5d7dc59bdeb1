# make test / make demo bootstrap .venv from nothing, then run.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
LINTED := src planners tests examples urdf

.PHONY: test demo lint bench fuzz clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	# setuptools' notice about editable installs (the one warning left) is information only
	PYTHONWARNINGS="ignore:Editable installation" $(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

lint: $(STAMP)
	$(BIN)/ruff check $(LINTED)
	$(BIN)/ruff format --check $(LINTED)
	$(BIN)/mypy

# the suite in one process per core (pytest-xdist; 4 at most: each loads Pinocchio, coal and
# the kernels), the installed-wheel tests together in one of them (one wheel, one compile)
TEST_WORKERS ?= auto
test: lint
	$(BIN)/python -m pytest -n $(TEST_WORKERS) --maxprocesses 4 --dist loadgroup

demo: $(STAMP)
	$(BIN)/armplan demo

# the long fuzz profile: FUZZ_EXAMPLES inputs per entry point, the tally in out/fuzz.json
FUZZ_EXAMPLES ?= 5000
fuzz: $(STAMP)
	mkdir -p out
	ARMPLAN_FUZZ_EXAMPLES=$(FUZZ_EXAMPLES) ARMPLAN_FUZZ_REPORT=out/fuzz.json \
		$(BIN)/python -m pytest -q -s -p no:cacheprovider tests/test_fuzz.py

# the full benchmarks whose figures go into closing notes (JSON under out/bench/)
bench: $(STAMP)
	$(BIN)/armplan bench ik --robot irb120 --solver clik --n 1000 --seed 0 --json out/bench/ik-irb120-clik.json
	$(BIN)/armplan bench ik --robot ur5 --solver clik --n 1000 --seed 0 --json out/bench/ik-ur5-clik.json
	$(BIN)/armplan bench fk --robot irb120 --n 10000 --json out/bench/fk-irb120.json
	$(BIN)/armplan bench fk --robot ur5 --n 10000 --json out/bench/fk-ur5.json
	$(BIN)/armplan bench cspace --repeats 9 --json out/bench/cspace.json
	$(BIN)/armplan bench collision --json out/bench/collision.json
	$(BIN)/armplan bench plan --suite examples/scenes --planners LOS,LOSnD,LOS+RRTConnect,RRTConnect,RRT,PRM,astar --runs 10 --time 1 --out out/bench/plan --plain-baseline
	$(BIN)/armplan bench plan --suite examples/scenes --planners LOS,LOS+RRTConnect,RRTConnect,astar --runs 10 --time 1 --validity grid --out out/bench/plan_grid
	$(BIN)/armplan bench pipeline --scene examples/scenes/irb120_pick.yaml --n 100 --seeds 20 --json out/bench/pipeline.json

clean:
	rm -rf $(VENV) out .pytest_cache .mypy_cache .ruff_cache
