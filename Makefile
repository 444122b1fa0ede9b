# One entry point for students, instructors and maintainers.
#   make lab    set up .venv (first time only) and open the course in JupyterLab
#   make test   set up and run every test: lint, unit/property/doctests, notebooks, book, browser
#   make book   build the static book into book/_build/html (offline)
#   make book-student   the same book without the solutions, into book/_build/student/html
#   make book-print     the student's book as one HTML page and a PDF, into book/_build/student/print
# Without make (Windows, macOS): python3 course.py lab | test | book, the same commands.
SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := help

PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
PY     := $(BIN)/python
STAMP  := $(VENV)/.sdofkit-installed
LOCK   := requirements-lock.txt
# Setting up the environment, starting JupyterLab and copying the book's JavaScript are
# done by course.py, which is also the route without make: one implementation for both.
COURSE := $(PYTHON) course.py --venv $(VENV)
BOOK_OUT  := book/_build/html
STUDENT_OUT := book/_build/student/html
PRINT_OUT := book/_build/student/print
PYTEST    := $(PY) -m pytest -p no:cacheprovider

.PHONY: help env lab lock lock-upgrade test lint unit nbval book book-student book-print book-one book-assets book-test browser class bench execute clean student-repo dist assignments grade

help:
	@echo "make lab      set up the environment and open the course in JupyterLab"
	@echo "make test     run every test (lint, unit, notebooks, book, browser)"
	@echo "make book     build the static book into $(BOOK_OUT)"
	@echo "make book-student   the book without solutions, into $(STUDENT_OUT) (ASG=dir: its downloads are the releases of make assignments)"
	@echo "make book-print     the student's book as one page and a PDF, into $(PRINT_OUT)"
	@echo "make execute  re-run every notebook in place (NB=04_free_vibration for one)"
	@echo "make bench    run the benchmark scripts and print their tables"
	@echo "make lock     re-resolve $(LOCK) after a change to pyproject.toml"
	@echo "make lock-upgrade   move every locked package to its newest version"
	@echo "make student-repo DEST=dir [ASG=dir]   the course without solutions, as a git repository (ASG: with the self-checks of make assignments)"
	@echo "make assignments DEST=dir    the exercises as otter-grader assignments (self-checks, hidden tests)"
	@echo "make grade SUBMITTED=dir DEST=dir   grade SUBMITTED/<student>/NN_name.ipynb into scores.csv"
	@echo "make dist     sdofkit's wheel and sdist, into dist/"

# The environment holds exactly the versions in $(LOCK) (pip, then the lock, then sdofkit
# itself, editable); it is rebuilt only when the lock or pyproject.toml changes.
$(STAMP): $(LOCK) pyproject.toml
	$(COURSE) setup

env: $(STAMP)

# JupyterLab on the course's home page, without the news prompt (see course.py).
lab: env
	$(COURSE) lab

# After a change to pyproject.toml's requirements: re-resolve, keeping the other pins.
lock:
	$(COURSE) lock

lock-upgrade:
	$(COURSE) lock --upgrade

# The class's repository: every notebook without its solutions, sdofkit, the lock, binder/,
# course.py and a student's Makefile and README (coursetools/student_repo.py); one commit
# per run that changes something. ASG=folder (the DEST of make assignments, built from the
# same commit): the lectures with exercises are their releases, with self-checks.
student-repo: env
	@test -n "$(DEST)" || { echo "make student-repo DEST=folder [ASG=folder]"; exit 2; }
	$(COURSE) student-repo "$(DEST)" $(if $(ASG),--assignments "$(ASG)")

dist: env
	$(COURSE) dist

# Assignments (otter-grader): DEST/release (what students get, with self-checks), DEST/solved
# and DEST/autograder (coursetools/assignments.py); then a class's submissions graded into
# a CSV and graded notebooks (coursetools/grading.py). CHAPTERS=04_free_vibration for some.
assignments: env
	@test -n "$(DEST)" || { echo "make assignments DEST=folder"; exit 2; }
	$(COURSE) assignments "$(DEST)" $(CHAPTERS)

OUT ?= scores.csv
grade: env
	@test -n "$(SUBMITTED)" -a -n "$(DEST)" || { echo "make grade SUBMITTED=folder DEST=folder [OUT=scores.csv]"; exit 2; }
	$(COURSE) grade "$(SUBMITTED)" --assignments "$(DEST)" --out "$(OUT)"

# Every part runs even when an earlier one fails; each reports its wall time, and the
# target fails at the end if any part did. TEST_FIRST run one after the other, then each
# lane of TEST_LANES (parts joined by commas) runs its parts in order, the lanes side by
# side; every line a part prints starts with its name, [book] say. By default there is one
# lane: on CI's two cores, two lanes (the books then their tests, beside the browser then
# the class tests) gained little (a whole CI run took 1,081 s, the one lane's before
# 1,158 s), since the parts after nbval keep both cores busy much of the time, and one run
# in three failed: a kernel the book started could not bind a port jupyter_client had
# picked for it, which another process had taken in between (jupyter_client issue 487;
# the browser tests' Chromium opens many connections). On a machine with more cores:
# make test TEST_LANES="book,book-student,book-print,book-test browser,class".
# The part a lane is on is written to artifacts/make-test-part, so that a watcher can
# tell when the parts that leave time on a core begin: .ci/run then runs the package's
# tests on its second Python beside them.
TEST_PARTS := lint unit nbval book book-student book-print book-test browser class
TEST_FIRST := lint unit nbval
TEST_LANES := book,book-student,book-print,book-test,browser,class
ARTIFACTS ?= artifacts
test: env
	@mkdir -p $(ARTIFACTS); rm -f $(ARTIFACTS)/make-test-failed; \
	prefix() { awk -v p="[$$1] " '{ print p $$0; fflush() }'; }; \
	run() { echo "$$1" > $(ARTIFACTS)/make-test-part; start=$$(date +%s); \
	  if $(MAKE) --no-print-directory $$1 2>&1 | prefix $$1; then status=passed; \
	  else status=FAILED; echo "$$1" >> $(ARTIFACTS)/make-test-failed; fi; \
	  echo "== make $$1: $$status in $$(( $$(date +%s) - start )) s"; }; \
	for part in $(TEST_FIRST); do run $$part; done; \
	for lane in $(TEST_LANES); do \
	  ( for part in $${lane//,/ }; do run $$part; done ) & \
	done; wait; \
	if [ -s $(ARTIFACTS)/make-test-failed ]; then \
	  echo "make test: failed: $$(tr '\n' ' ' < $(ARTIFACTS)/make-test-failed)"; exit 1; fi; \
	echo "make test: every part passed"

lint: env
	$(BIN)/ruff check sdofkit tests benchmarks notebooks book/conf.py book/_ext book/print_pdf.py course.py coursetools

# unit and nbval run over every core (pytest-xdist; two on CI's machine). --dist loadfile
# keeps each file on one worker: a notebook's cells share one kernel, and test_fuzz.py's
# summary counts what the file's sweeps recorded in the same process, and a notebook's
# figure check (tests/figure_labels.py) reads its kernel after the last cell. On a machine
# other work already keeps busy, more workers gain nothing: `make unit XDIST=`.
XDIST ?= -n auto --dist loadfile

unit: env
	$(PYTEST) $(XDIST) tests --ignore=tests/integration --doctest-modules sdofkit

# Notebooks: re-run each and compare its stored text outputs (nbval); in the same run,
# every figure it shows must have labelled axes with units (tests/figure_labels.py).
nbval: env
	$(PYTEST) $(XDIST) --nbval notebooks --nbval-sanitize-with tests/nbval_sanitize.cfg

# tests/normalise_notebooks.py brings each notebook to the conventions before it runs
# (solution cells folded by %%solution) and after (full kernel metadata, so that JupyterLab
# opens it unmodified; no widget state, which would bloat the file and freeze the book's
# sliders). The kernels use the course's IPython profile (book/ipython).
EXECUTE_NBS = $(or $(NB:%=notebooks/%.ipynb),$(wildcard notebooks/*.ipynb))
execute: env
	$(PY) tests/normalise_notebooks.py $(EXECUTE_NBS)
	env -u MPLBACKEND -u SDOFKIT_STATIC IPYTHONDIR="$(CURDIR)/book/ipython" \
	  $(BIN)/jupyter nbconvert --to notebook --execute --inplace \
	  --ExecutePreprocessor.timeout=600 --ExecutePreprocessor.record_timing=False $(EXECUTE_NBS)
	$(PY) tests/normalise_notebooks.py $(EXECUTE_NBS)

# MathJax, require.js and the widget manager come from the npm registry (the versions in
# book/package-lock.json, installed by npm ci) and are copied beside the book, so that a
# built page needs no CDN; each step runs only when its inputs changed.
book-assets:
	$(COURSE) book-assets

# One chapter alone, for fast iteration while writing it: make book-one NB=04_free_vibration
book-one: env book-assets
	SDOFKIT_BOOK_ONLY=$(NB) $(BIN)/sphinx-build -W --keep-going -q -b html -c book notebooks book/_build/one-$(NB)

book: env book-assets
	$(BIN)/sphinx-build -W --keep-going -q -b html -c book notebooks $(BOOK_OUT)
	@echo "book: $(BOOK_OUT)/index.html ($$(du -sh $(BOOK_OUT) | cut -f1))"

# The student's edition: every exercise, no solution (cells tagged `solution` are left out,
# also from the downloadable notebooks; see book/_ext/editions.py). It reuses the outputs
# of `make book` for every notebook unchanged since, and executes the others.
# It starts from an empty folder: Sphinx never deletes what an earlier build wrote, and an
# image left over from one (a solution's figure, say) would still be served. ASG=folder (the
# DEST of make assignments): the downloadable lectures with exercises are their releases.
book-student: env book-assets
	$(BIN)/sphinx-build -M clean notebooks $(dir $(STUDENT_OUT))
	$(if $(ASG),SDOFKIT_ASSIGNMENTS="$(ASG)") $(BIN)/sphinx-build -W --keep-going -q -b html -t student -c book notebooks $(STUDENT_OUT)
	@echo "book-student: $(STUDENT_OUT)/index.html ($$(du -sh $(STUDENT_OUT) | cut -f1))"

# The student's book on one page (Sphinx's singlehtml builder, reading the student's build
# where it is current) and printed to PDF by headless Chromium once MathJax has typeset it.
book-print: env book-assets
	$(BIN)/sphinx-build -W --keep-going -q -b singlehtml -t student -d $(STUDENT_OUT)/.doctrees -c book notebooks $(PRINT_OUT)
	$(PY) book/print_pdf.py $(PRINT_OUT)

book-test: env
	$(PYTEST) tests/integration/test_book_offline.py tests/integration/test_book_browser.py \
	  tests/integration/test_books.py tests/integration/test_book_references.py \
	  tests/integration/test_book_launch.py tests/integration/test_book_links.py

browser: env
	$(PYTEST) tests/integration/test_lab_browser.py tests/integration/test_forced_explorer_browser.py \
	  tests/integration/test_lab_start.py tests/integration/test_yielding_explorer_browser.py

# The class route end to end: the student repository, sdofkit's wheel on its own, updates
# that keep a student's work, a real JupyterHub, the assignments and their grading.
class: env
	$(PYTEST) tests/integration/classroom

bench: env
	@for f in benchmarks/bench_*.py; do echo "== $$f"; $(PY) $$f; done

clean:
	rm -rf book/_build book/_vendor notebooks/reference/api jupyter_execute .pytest_cache .hypothesis artifacts
