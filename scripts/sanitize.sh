#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of the fast unit tests (model, laws,
# rollouts, lanes, fuzzy scheduler, scenario parser, problems, tuners' budget wrapper,
# PSO, random search) in build-asan/, then runs them; any report fails the run. The CLI
# and tournament tests stay in the release suite (they spawn many processes and would
# take most of CI's time under ASan). scripts/test.sh runs it after the release suite. The
# build is -O1 and leaves the lanes kernel unflattened (AUVTUNE_NO_FLATTEN): flattened and
# instrumented at -O2, that one function took GCC more than 15 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
tests=(plant_test rollout_test lanes_test batch_rollout_test fuzzy_scheduler_test fsmc_test
       control_sampling_test problems_test tuners_evaluation_budget_test pso_test random_search_test
       streaming_trace_test early_abandoning_test)
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DAUVTUNE_BUILD_BENCHMARKS=OFF \
      -DAUVTUNE_BUILD_PYTHON=OFF \
      -DAUVTUNE_WITH_MPI=OFF -DAUVTUNE_SANITIZE=ON "${launcher[@]}" >/dev/null
cmake --build build-asan -j"$(nproc)" --target "${tests[@]}"
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${tests[@]}"; do
  echo "sanitize: $t"
  "build-asan/$t" --gtest_brief=1
done
echo "sanitize: ${#tests[@]} test binaries clean under ASan+UBSan"
