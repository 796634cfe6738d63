#!/usr/bin/env python3
"""Compares the interleaved A/B benchmark samples that scripts/bench_ab.sh collected.

Reads DIR/a-<rep>.json and DIR/b-<rep>.json (Google Benchmark JSON, one repetition each),
and for every benchmark compares the base (a) and new (b) samples of its time (real time
for UseRealTime benchmarks, else CPU time) with a two-sided Mann-Whitney U test. A change
is significant when p < alpha AND the medians differ by more than `threshold` of the base
median. Prints a plain-text table; exit 1 if any benchmark got significantly slower.
"""
import argparse
import glob
import json
import os
import statistics
import sys

from scipy.stats import mannwhitneyu


def load(directory, side):
    samples = {}
    for path in sorted(glob.glob(os.path.join(directory, f"{side}-*.json"))):
        with open(path) as f:
            for b in json.load(f)["benchmarks"]:
                if b.get("run_type") == "aggregate":
                    continue
                # Google Benchmark marks UseRealTime() benchmarks with a "/real_time" suffix.
                key = "real_time" if "/real_time" in b["name"] else "cpu_time"
                samples.setdefault(b["name"], []).append((b[key], b.get("time_unit", "ns")))
    return samples


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("directory")
    ap.add_argument("--threshold", type=float, default=0.03)
    ap.add_argument("--alpha", type=float, default=0.01)
    ap.add_argument("--header", default="")
    args = ap.parse_args()
    a, b = load(args.directory, "a"), load(args.directory, "b")
    names = [n for n in a if n in b]
    if not names:
        print("bench_ab: no benchmark ran on both sides (check --filter)", file=sys.stderr)
        return 2
    lines = []
    if args.header:
        lines.append(args.header)
    lines.append(f"{'benchmark':40s} {'base median':>12s} {'new median':>12s} {'change':>8s} {'p':>8s}  verdict")
    slower = 0
    for n in names:
        xa = [t for t, _ in a[n]]
        xb = [t for t, _ in b[n]]
        unit = a[n][0][1]
        ma, mb = statistics.median(xa), statistics.median(xb)
        change = mb / ma - 1.0
        p = mannwhitneyu(xa, xb, alternative="two-sided").pvalue
        if p < args.alpha and abs(change) > args.threshold:
            verdict = "SLOWER" if change > 0 else "faster"
            slower += change > 0
        else:
            verdict = "no significant change"
        lines.append(f"{n:40s} {ma:10.4g}{unit:>2s} {mb:10.4g}{unit:>2s} {100 * change:+7.1f}% {p:8.2g}  {verdict}")
    lines.append(f"{slower} significant slowdown(s) (U test p < {args.alpha} and |change| > {100 * args.threshold:g} %, "
                 f"{min(len(a[n]) for n in names)} samples per side)")
    print("\n".join(lines))
    return 1 if slower else 0


if __name__ == "__main__":
    sys.exit(main())
