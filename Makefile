# trackride: build graph.  `make book` builds the book, `make test` runs every test.
# Sections: environment | tests | (book targets are added below by the book build)
SHELL := /bin/bash
# tiny matrices, runs in parallel: one BLAS thread per process is faster than oversubscribing
export OPENBLAS_NUM_THREADS ?= 1
export OMP_NUM_THREADS ?= 1
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed-stamp

.PHONY: venv test test-unit test-fast lock bench lint help
.DEFAULT_GOAL := help

help:
	@echo "make book   - set up .venv, run every notebook at every speed, build the book"
	@echo "make test   - set up .venv, build the book, run the whole test suite"
	@echo "make test-fast - the tests not marked slow (no book build): the inner loop while editing"
	@echo "make run NOTEBOOK=hill SPEED=35, make book PARAMS=my.toml, make book CELL_TIMEOUT=1200 (s per cell),"
	@echo "make regen, make clean, make bench (details: the comments of each section of this Makefile)"

# ---- environment -------------------------------------------------------------------------
$(STAMP): requirements.lock pyproject.toml
	@echo "[env] creating $(VENV) and installing pinned dependencies"
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	@$(PY) -m pip install -q --disable-pip-version-check -r requirements.lock
	@$(PY) -m pip install -q --disable-pip-version-check --no-deps --no-build-isolation -e .
	@touch $@

venv: $(STAMP)

lock: $(STAMP)
	@{ echo "# Pinned pip dependencies used by make (python 3.11). Regenerate: make lock"; \
	   $(PY) -m pip freeze --exclude-editable | grep -v '^-e' | sort; } > requirements.lock.tmp
	@mv requirements.lock.tmp requirements.lock

# ---- tests -------------------------------------------------------------------------------
# make test       build the book (the notebook sweep, strict when CI=true), then run the whole
#                 pytest suite: unit tests, the figure-data regression of book/generated/ against
#                 tests/reference/, and the headless-browser check of the built book
# make test-unit  the pytest suite on what is already built (no sweep; the figure and browser
#                 tests skip, with a message, when there is no book)
# make test-fast  the tests not marked slow (pytest -m "not slow"; no book build, no notebook
#                 runs, no browser): the inner loop while editing; make test still runs everything
# make regen      rerun the sweep and rewrite tests/reference/ on purpose; review the diff
.PHONY: regen
test: book
	$(PY) -m pytest -q

test-unit: $(STAMP)
	$(PY) -m pytest -q

test-fast: $(STAMP)
	$(PY) -m pytest -q -m "not slow"

# --force-regen makes pytest-regressions rewrite every reference that differs (those tests then
# fail by design); the second pass must pass. New data files get a reference, dropped ones lose it.
regen: sweep
	-@$(PY) -m pytest -q tests/test_figure_regression.py -k test_figure_data --force-regen >/dev/null
	$(PY) -m pytest -q tests/test_figure_regression.py -k test_figure_data

lint: $(STAMP)
	$(PY) -m ruff check src scripts tests benchmarks notebooks/booktools.py notebooks/pages
	$(PY) -m pytest -q tests/test_docstrings.py

bench: $(STAMP)
	$(PY) benchmarks/bench_solver.py

# ---- book --------------------------------------------------------------------------------
# make book [PARAMS=file.toml] [PRIORS=priors.toml]
#                                  run every notebook of config/speeds.toml at each of its speeds
#                                  (only the stale runs, JOBS at a time), then build the book with
#                                  Sphinx warnings as errors; prints the path of index.html.
#                                  With PARAMS, everything goes to build/params-<name>/book/.
#                                  PRIORS (a file or a shipped name) sets the uncertainty page's
#                                  priors; default: reference for the reference set, priors
#                                  relative to the set (data/priors/relative.toml) for any other.
# make book CELL_TIMEOUT=1200      the longest time [s] one notebook cell may run (default 600);
#                                  a cell that passes it fails its run like a cell that raises:
#                                  notebook, speed, cell and its first line, the limit, the saved
#                                  copy of the executed notebook; exit status 2.  Also for make run.
#                                  Integrity: each run records its files (sizes, sha256) in
#                                  _manifest.json; make book reruns a run whose files changed or
#                                  are missing (saying which), publishes a copy of the checked
#                                  build in one step (an interrupted build leaves the last good
#                                  book whole), and refuses in one line while another make book
#                                  or make sweep runs in this checkout.
# make sweep                       the runs only (what the figure-data regression reads)
# make run NOTEBOOK=hill SPEED=35  one run outside the book, into runs/<notebook>/<tag>/
# make clean                       remove every generated file (runs, executed notebooks, books)
# Layout of the outputs (book/generated/<notebook>/<tag>/*.csv|*.json): book/LAYOUT.md.
.PHONY: book sweep run clean _book-runs _book-html _book-locked _sweep-locked
JOBS ?= 2
KERNEL_SPEC := $(VENV)/share/jupyter/kernels/trackride/kernel.json
ifeq ($(strip $(PARAMS)),)
BOOK_SRC := book
PARAMS_ARG := reference
PARAMS_DEP := src/trackmodel/data/params/reference.toml
RUNS_DIR := runs
else
PARAMS_STEM := $(basename $(notdir $(PARAMS)))
BOOK_SRC := build/params-$(PARAMS_STEM)/book
PARAMS_ARG := $(if $(wildcard $(PARAMS)),$(abspath $(PARAMS)),$(PARAMS))
PARAMS_DEP := $(or $(wildcard $(PARAMS)),$(wildcard src/trackmodel/data/params/$(PARAMS).toml))
RUNS_DIR := runs/params-$(PARAMS_STEM)
endif
PRIORS_ARG := $(if $(wildcard $(PRIORS)),$(abspath $(PRIORS)),$(strip $(PRIORS)))
GEN := $(BOOK_SRC)/generated
# what every run depends on besides its notebook and its config entry: the library's code and
# data, except the shipped parameter sets (a run depends on the one it uses, PARAMS_DEP; a
# notebook that loads another set lists it under depends = [...] in config/speeds.toml)
MODEL_SRC := $(shell find src/trackmodel -type f -not -path '*/__pycache__/*' -not -path '*/data/params/*' 2>/dev/null | sort)
RUN_DEPS := $(MODEL_SRC) $(PARAMS_DEP) $(wildcard $(PRIORS)) scripts/run_notebook.py notebooks/booktools.py $(wildcard notebooks/pages/*.py) $(STAMP)
RUN_NOTEBOOK := $(PY) scripts/run_notebook.py --params $(PARAMS_ARG) $(if $(PRIORS_ARG),--priors $(PRIORS_ARG)) $(if $(strip $(CELL_TIMEOUT)),--cell-timeout $(strip $(CELL_TIMEOUT)))
# in CI (CI=true) a notebook listed in config/speeds.toml but missing is an error, not a note
STRICT := $(if $(filter-out 0 false no,$(CI)),--strict)
BOOK_PAGES := $(wildcard book/*.md book/*.bib book/_config.yml book/_ext/*.py book/_static/*)
HTML_INDEX := $(BOOK_SRC)/_build/html/index.html

$(KERNEL_SPEC): $(STAMP)
	@$(PY) -m ipykernel install --sys-prefix --name trackride --display-name "Python (trackride)" >/dev/null
	@echo "[env] registered the Jupyter kernel 'trackride' in $(VENV)"

# one build at a time in a checkout: the lock is held by make and everything it starts
BOOK_LOCK := $(PY) scripts/build_book.py locked --
book: $(STAMP) $(KERNEL_SPEC)
	@$(if $(DIFF),$(PY) scripts/diff_figdata.py --check --label DIFF --ref $(DIFF))
	@$(BOOK_LOCK) $(MAKE) --no-print-directory _book-locked

_book-locked:
	@$(PY) scripts/build_book.py plan --src $(BOOK_SRC) --params $(PARAMS_ARG) $(if $(PRIORS_ARG),--priors $(PRIORS_ARG)) $(STRICT)
	@$(MAKE) --no-print-directory -j$(JOBS) warm
	@$(MAKE) --no-print-directory -j$(JOBS) _book-html BOOK_PHASE=1
	@echo "[book] $(abspath $(HTML_INDEX))"

sweep: $(STAMP) $(KERNEL_SPEC)
	@$(BOOK_LOCK) $(MAKE) --no-print-directory _sweep-locked

_sweep-locked:
	@$(PY) scripts/build_book.py plan --src $(BOOK_SRC) --params $(PARAMS_ARG) $(if $(PRIORS_ARG),--priors $(PRIORS_ARG)) $(STRICT)
	@$(MAKE) --no-print-directory -j$(JOBS) warm
	@$(MAKE) --no-print-directory -j$(JOBS) _book-runs BOOK_PHASE=1
	@echo "[sweep] figure data and metrics in $(GEN)/<notebook>/<tag>/ (see book/LAYOUT.md)"

ifdef BOOK_PHASE
include $(GEN)/.make/runs.mk
_book-runs: $(BOOK_RUNS)
_book-html: $(HTML_INDEX)
$(HTML_INDEX): $(BOOK_RUNS) $(BOOK_PAGES) $(GEN)/.make/runs.json scripts/build_book.py scripts/edition.py CITATION.cff $(GEN)/.make/diff.arg $(if $(DIFF),FORCE)
	@$(PY) scripts/build_book.py html --src $(BOOK_SRC) --params $(PARAMS_ARG) $(if $(DIFF),--diff $(DIFF))
endif

# numba's kernels compiled once into its on-disk cache before the runs, the two models at once
# (scripts/warm_kernels.py): otherwise every page starting before the cache is written compiles
# them again (about 11 s of CPU per model and page on a fresh clone)
WARM := $(foreach m,linear contact,build/.make/warm-$(m).stamp)
.PHONY: warm
warm: $(WARM)
	@:
build/.make/warm-%.stamp: $(MODEL_SRC) scripts/warm_kernels.py $(STAMP)
	@mkdir -p $(@D)
	@$(PY) scripts/warm_kernels.py $*
	@touch $@

run: $(STAMP) $(KERNEL_SPEC)
	@test -n "$(NOTEBOOK)" || { echo "make run: error: NOTEBOOK is required, e.g. make run NOTEBOOK=hill SPEED=35" >&2; exit 2; }
	@$(RUN_NOTEBOOK) $(NOTEBOOK) $(if $(SPEED),--speed $(SPEED)) --out-root $(RUNS_DIR)

clean:
	rm -rf book/generated book/_build build/params-* build/.make runs
	find . -path ./.venv -prune -o \( -name __pycache__ -o -name .ipynb_checkpoints -o -name .pytest_cache \) -type d -prune -exec rm -rf {} +


# make book DIFF=<git rev>|<folder>  the book with a "What changed" page: the same table
# make diff [REF=<git rev>|<folder>]
#                                  the largest change of every figure-data column of the last
#                                  sweep ($(GEN)) against tests/reference/ (or the references
#                                  committed at REF, or another build's generated/ folder), as a
#                                  Markdown table sorted by size; a bad REF is one line, exit 2.
.PHONY: diff FORCE
FORCE:
# the DIFF of the last book build: a change of it (e.g. none after one) rebuilds the pages
$(GEN)/.make/diff.arg: FORCE
	@mkdir -p $(@D); echo '$(DIFF)' | cmp -s - $@ 2>/dev/null || echo '$(DIFF)' > $@
diff: $(STAMP)
	@$(PY) scripts/diff_figdata.py --new $(GEN) $(if $(REF),--ref $(REF))

# make pdf [PARAMS=...]            the whole book as one PDF, $(BOOK_SRC)/_build/trackride.pdf,
#                                  offline: Sphinx's single-page build printed by Debian's
#                                  Chromium (figures, tables, MathJax equations); prints its page
#                                  count and size and checks that it opens with the first heading
.PHONY: pdf
pdf: book
	@$(PY) scripts/make_pdf.py --src $(BOOK_SRC)
