#!/usr/bin/env bash
# No fused multiply-add instruction in a binary. The build never fuses a*b+c
# (-ffp-contract=off -mno-fma, and the 16-lane AVX-512 path adds AVX-512 without FMA), so the
# scalar rollout, the 4-lane and the 16-lane path compute the same bits on every machine. A
# compiler pass that fused anyway (GCC 12's SLP vectoriser did, with FMA enabled) shows here.
# Usage: tests/no_fma_test.sh BINARY...
set -euo pipefail
[ $# -gt 0 ] || { echo "usage: $0 BINARY..." >&2; exit 2; }
status=0
for bin in "$@"; do
  [ -f "$bin" ] || { echo "no such file: $bin" >&2; exit 2; }
  hits=$(objdump -d --no-show-raw-insn "$bin" | grep -E '[[:space:]]vf(n?m(add|sub)|maddsub|msubadd)[0-9]{3}' || true)
  if [ -n "$hits" ]; then
    echo "$bin: $(printf '%s\n' "$hits" | wc -l) fused multiply-add instruction(s), e.g.:"
    printf '%s\n' "$hits" | head -5
    status=1
  else
    echo "$bin: no fused multiply-add instruction"
  fi
done
exit $status
