#!/usr/bin/env bash
# Set up from nothing (packages, configure, build), then run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600
# The fast unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/).
bash scripts/sanitize.sh
