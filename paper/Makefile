# Builds paper/paper.pdf from what the workflow made: figures/*.pdf and results/paper/*.tex. The top-level
# `make paper` runs the workflow first; run alone, this stops with the list of whatever is missing, and LaTeX
# stops at the first generated number, figure or file that is not there (see gpmacros.tex). Settings that make
# the PDF reproducible are in latexmkrc; latexmk's own chatter goes to paper/latexmk.log.
SHELL := /bin/bash

.PHONY: all inputs clean
# The PDF's dates are the commit's (latexmkrc), but latexmk rebuilds only for changed files: after a new commit
# alone the PDF would keep the old date, so a date other than the one it was built with forces a rebuild (-g).
all: inputs
	@epoch=$${SOURCE_DATE_EPOCH:-$$(git log -1 --format=%ct 2>/dev/null)}; force=; \
	[ "$$(cat paper.epoch 2>/dev/null)" = "$$epoch" ] || force=-g; \
	latexmk -Werror -quiet $$force paper.tex >latexmk.log 2>&1 || { \
	  echo "paper: LaTeX failed (paper/latexmk.log, paper/paper.log); the first errors:" >&2; \
	  grep -m8 -A2 -E '^(!|\./.*:[0-9]+:)' paper.log >&2 || tail -20 latexmk.log >&2; exit 1; }; \
	echo "$$epoch" > paper.epoch
	@echo "paper: built paper/paper.pdf"

inputs:
	@./check-inputs.sh

clean:
	@latexmk -C -quiet >/dev/null 2>&1 || true
	@rm -f paper.bbl paper.run.xml latexmk.log paper.epoch
