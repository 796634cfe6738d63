#!/usr/bin/env bash
# Set up from nothing (packages, configure, build), then reproduce the paper into a new
# runs/reproduce-<UTC time>/reproduction.md (its name is printed at the end) with its
# tables and plots. Extra arguments go to `auvtune reproduce` (e.g. --quick, --out DIR).
# The committed reference results/reproduction is refreshed only by
# scripts/refresh_reference.sh reproduction.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/auvtune reproduce "$@"
