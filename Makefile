# Entry points. Every target that needs tools first makes sure they are installed (deps).
#   make deps       install missing Debian packages (environment/install.sh)
#   make build      configure and build (Release) into build/
#   make test       the fast tests (ctest label "fast"; what CI runs)
#   make test-long  the slow statistical and stress tests (ctest label "slow")
#   make bench      benchmarks -> results/timing/bench/*.tsv and a table on stdout
#   make figures    the workflow: every figure (PROFILE=default|smoke|paper)
#   make paper      the paper, paper/paper.pdf: the workflow for what it needs (PROFILE=default|smoke|paper),
#                   then latexmk (paper/README.md)
#   make verify     rehash every intermediate against results/MANIFEST.sha256
#   make spot-check regenerate a seeded sample of a finished run and recompute its tables, against its
#                   manifest (RUN=results N=10 SEED=1 ITEMS="stem ..."; docs/cluster.md)
#   make cost-model the bench's cost section only: refit workflow/config/cost_model.yaml
#   make check-limits  the SLURM limits against a finished run's records (RUN=results)
#   make clean      remove build/ (results/ stays: remove it by hand to start from nothing)
SHELL := /bin/bash
BUILD ?= build
JOBS ?= 2
PROFILE ?= default
RUN ?= results
N ?= 10
SEED ?= 1
GRANPACK := $(BUILD)/bin/granpack

.PHONY: deps build test test-long bench figures paper verify spot-check cost-model check-limits clean

deps:
	@environment/install.sh --check 2>/dev/null || environment/install.sh

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) -L fast --output-on-failure -j $(JOBS)

test-long: build
	ctest --test-dir $(BUILD) -L slow --output-on-failure

bench: build
	tests/bench/run.sh $(GRANPACK)

figures: build
	snakemake --profile workflow/profiles/local figures --config profile=$(PROFILE)

paper: build
	snakemake --profile workflow/profiles/local paper --config profile=$(PROFILE)
	$(MAKE) -C paper

verify:
	workflow/scripts/verify.sh

spot-check: build
	/usr/bin/python3 workflow/scripts/spot_check.py --run $(RUN) --n $(N) --seed $(SEED) --jobs $(JOBS) \
	  $(foreach i,$(ITEMS),--item $(i))

cost-model: build
	tests/bench/run.sh $(GRANPACK) cost

check-limits:
	/usr/bin/python3 workflow/scripts/check_limits.py $(RUN)

clean:
	rm -rf $(BUILD)
