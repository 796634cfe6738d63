#!/usr/bin/env python3
"""Benchmark ratios from the Google Benchmark JSON files of one scripts/bench.sh run.

Usage: bench_summary.py RESULTS_DIR [--out SUMMARY.md]

Reads RESULTS_DIR/{rollout,controller_step,fuzzy_inference}_benchmark.json (standard
library only), takes the median over the repetitions of every benchmark and writes a
Markdown table of the measured figures and of the goals:

  scalar vs straightforward  BM_RolloutDouble/smc time / BM_RolloutStraightforward/smc time
  batched per core vs straightforward
                             BM_Population/smc/threads:1 steps/s / BM_RolloutStraightforward/smc steps/s
  2 threads vs 1 thread      BM_Population/smc/threads:2 rollouts/s / threads:1 (real time)
  FSMC vs SMC rollout        BM_RolloutDouble/fsmc time / BM_RolloutDouble/smc time
  exact centroid vs fuzzylite BM_Fuzzylite/resolution:100 time / BM_ScheduleExact time

BM_Population runs the widest path the CPU has (16 lanes with AVX-512, else 4);
BM_PopulationLanes/smc/lanes:{4,16} gives the two side by side.

Single-threaded ratios use CPU time (less disturbed by other processes on a shared
machine); the thread-scaling ratio uses real time, as the benchmarks are UseRealTime.
RESULTS_DIR/cores.json (scripts/bench.sh: each CPU's time for one straightforward rollout,
pinned, before and after the benchmarks) adds a line saying whether the CPUs were equally
fast, within 5 %. Exit status 0 even when a goal is missed: this reports, it does not judge.
"""
import json
import os
import statistics
import sys

TIME_UNIT_S = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def load(path):
    """name -> {cpu_s, real_s, items_per_second, rollouts_per_s} (medians over repetitions)."""
    # Missing, or empty: Google Benchmark leaves --benchmark_out empty when --benchmark_filter
    # (scripts/bench.sh --filter) matches none of the binary's benchmarks.
    if not os.path.exists(path) or os.path.getsize(path) == 0:
        return {}, {}
    with open(path) as f:
        doc = json.load(f)
    runs = {}
    # In registration order (bench.sh runs the repetitions interleaved in random order).
    order = lambda b: (b.get("family_index", 0), b.get("per_family_instance_index", 0))
    for b in sorted(doc.get("benchmarks", []), key=order):
        if b.get("run_type", "iteration") != "iteration":
            continue  # aggregates are recomputed here from the repetitions
        if b.get("error_occurred"):
            continue  # skipped (e.g. the 16-lane path on a CPU without AVX-512)
        name = b.get("run_name", b["name"])
        unit = TIME_UNIT_S[b.get("time_unit", "ns")]
        r = runs.setdefault(name, {"cpu_s": [], "real_s": [], "items_per_second": [], "rollouts_per_s": []})
        r["cpu_s"].append(b["cpu_time"] * unit)
        r["real_s"].append(b["real_time"] * unit)
        for key in ("items_per_second", "rollouts_per_s"):
            if key in b:
                r[key].append(b[key])
    med = {name: {k: statistics.median(v) for k, v in r.items() if v} for name, r in runs.items()}
    return med, doc.get("context", {})


CORES_EQUAL_WITHIN = 0.05


def core_line(path):
    """The summary's line on cores.json (None without one): each CPU's time before / after,
    and whether the slowest took more than CORES_EQUAL_WITHIN longer than the fastest."""
    if not os.path.exists(path):
        return None
    with open(path) as f:
        doc = json.load(f)
    before, after = doc.get("before") or {}, doc.get("after") or {}
    cpus = sorted(set(before) | set(after), key=int)
    times = [t for side in (before, after) for t in side.values() if t]
    if not cpus or not times:
        return "Per-CPU check: no CPU could be timed."
    ms = lambda t: "n/a" if t is None else f"{t * 1e3:.3g}"
    each = ", ".join(f"cpu {c} {ms(before.get(c))} / {ms(after.get(c))} ms" for c in cpus)
    spread = max(times) / min(times) - 1
    if spread <= CORES_EQUAL_WITHIN:
        verdict = f"equally fast within {CORES_EQUAL_WITHIN * 100:.0f} %"
    else:
        verdict = (f"**not equally fast: the slowest took {spread * 100:.0f} % longer than the fastest**, so the "
                   "2-thread figures are bounded by the slower CPU and the single-thread ones depend on "
                   "which CPU ran them")
    return (f"Per-CPU check ({doc.get('benchmark', 'one benchmark')} pinned to each CPU, before / after "
            f"the run): {each}: {verdict}.")


def fmt(x, digits=3):
    if x is None:
        return "n/a"
    if abs(x) >= 1e6:
        return f"{x / 1e6:.{digits}g} M"
    if abs(x) >= 1e3:
        return f"{x / 1e3:.{digits}g} k"
    return f"{x:.{digits}g}"


def get(results, name, key):
    return results.get(name, {}).get(key)


def ratio(a, b):
    return None if a is None or b is None or b == 0 else a / b


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    results_dir = argv[1]
    out_path = os.path.join(results_dir, "summary.md")
    if "--out" in argv:
        out_path = argv[argv.index("--out") + 1]
    rollout, ctx = load(os.path.join(results_dir, "rollout_benchmark.json"))
    step, _ = load(os.path.join(results_dir, "controller_step_benchmark.json"))
    fuzzy, _ = load(os.path.join(results_dir, "fuzzy_inference_benchmark.json"))

    pop1 = "BM_Population/smc/threads:1/real_time"
    pop2 = "BM_Population/smc/threads:2/real_time"
    loop1 = "BM_Population/smc_scalar_loop/threads:1/real_time"
    loop2 = "BM_Population/smc_scalar_loop/threads:2/real_time"
    # Per-core throughput of the batched path: steps/s over CPU time of the one thread.
    batched_steps_cpu = None
    if pop1 in rollout and "items_per_second" in rollout[pop1]:
        # items_per_second is per real second; rescale to CPU seconds of the single thread.
        batched_steps_cpu = rollout[pop1]["items_per_second"] * rollout[pop1]["real_s"] / rollout[pop1]["cpu_s"]
    straightforward_steps = get(rollout, "BM_RolloutStraightforward/smc", "items_per_second")
    scalar_steps = get(rollout, "BM_RolloutDouble/smc", "items_per_second")
    goals = [
        ("project's scalar vs straightforward scalar 40 s SMC rollout time (double)",
         ratio(get(rollout, "BM_RolloutDouble/smc", "cpu_s"), get(rollout, "BM_RolloutStraightforward/smc", "cpu_s")),
         "<= 1", lambda r: r <= 1),
        ("batched (1 thread) vs straightforward scalar, SMC steps/s per core",
         ratio(batched_steps_cpu, straightforward_steps), ">= 8", lambda r: r >= 8),
        ("2 threads vs 1 thread, batched SMC population rollouts/s",
         ratio(get(rollout, pop2, "rollouts_per_s"), get(rollout, pop1, "rollouts_per_s")), ">= 1.9",
         lambda r: r >= 1.9),
        ("FSMC vs SMC nominal 40 s rollout time (double)",
         ratio(get(rollout, "BM_RolloutDouble/fsmc", "cpu_s"), get(rollout, "BM_RolloutDouble/smc", "cpu_s")),
         "<= 1.3", lambda r: r <= 1.3),
        ("fuzzylite (resolution 100) vs exact-centroid inference time",
         ratio(get(fuzzy, "BM_Fuzzylite/resolution:100", "cpu_s"), get(fuzzy, "BM_ScheduleExact", "cpu_s")),
         ">= 50", lambda r: r >= 50),
    ]
    lines = []
    lines.append("# Benchmark summary")
    lines.append("")
    host = ctx.get("host_name", "?")
    cpus = ctx.get("num_cpus", "?")
    mhz = ctx.get("mhz_per_cpu", "?")
    lines.append(f"Run {ctx.get('date', '?')} on `{host}` ({cpus} CPUs at {mhz} MHz, shared machine); "
                 "medians of the repetitions. Single-thread ratios on CPU time, thread scaling on real time.")
    lines.append("")
    cores = core_line(os.path.join(results_dir, "cores.json"))
    if cores is not None:
        lines.append(cores)
        lines.append("")
    lines.append("| goal | measured | target | met |")
    lines.append("| --- | ---: | ---: | :---: |")
    for label, value, target, ok in goals:
        met = "n/a" if value is None else ("yes" if ok(value) else "NO")
        lines.append(f"| {label} | {fmt(value)} | {target} | {met} |")
    lines.append("")
    lines.append("Other ratios:")
    lines.append("")
    lines.append("| ratio | value |")
    lines.append("| --- | ---: |")
    lines.append(f"| batched (1 thread) vs the project's scalar rollout, SMC steps/s per core | "
                 f"{fmt(ratio(batched_steps_cpu, scalar_steps))} |")
    lines.append(f"| project's scalar rollout vs straightforward scalar, SMC steps/s | "
                 f"{fmt(ratio(scalar_steps, straightforward_steps))} |")
    lines.append(f"| batched vs scalar OpenMP loop, SMC population, 1 thread (real time) | "
                 f"{fmt(ratio(get(rollout, pop1, 'rollouts_per_s'), get(rollout, loop1, 'rollouts_per_s')))} |")
    lines.append(f"| batched vs scalar OpenMP loop, SMC population, 2 threads (real time) | "
                 f"{fmt(ratio(get(rollout, pop2, 'rollouts_per_s'), get(rollout, loop2, 'rollouts_per_s')))} |")
    lines.append(f"| scalar OpenMP loop, 2 threads vs 1 (real time) | "
                 f"{fmt(ratio(get(rollout, loop2, 'rollouts_per_s'), get(rollout, loop1, 'rollouts_per_s')))} |")
    lines.append(f"| 16-lane (AVX-512) vs 4-lane path, SMC population, 1 thread (real time; n/a without AVX-512) | "
                 f"{fmt(ratio(get(rollout, 'BM_PopulationLanes/smc/lanes:16/real_time', 'rollouts_per_s'), get(rollout, 'BM_PopulationLanes/smc/lanes:4/real_time', 'rollouts_per_s')))} |")
    lines.append(f"| Jet<6> vs double SMC rollout time (cost of a 6-parameter gradient) | "
                 f"{fmt(ratio(get(rollout, 'BM_RolloutJet/smc', 'cpu_s'), get(rollout, 'BM_RolloutDouble/smc', 'cpu_s')))} |")
    lines.append(f"| Jet<18> vs double FSMC rollout time | "
                 f"{fmt(ratio(get(rollout, 'BM_RolloutJet/fsmc', 'cpu_s'), get(rollout, 'BM_RolloutDouble/fsmc', 'cpu_s')))} |")
    lines.append("")
    # Paper PSO wall time, extrapolated from the population throughput: 5000 rollouts of 40 s
    # = 5000 * 4 rollouts of the benchmarks' 10 s horizon.
    lines.append("Paper PSO (5 000 rollouts of 40 s), extrapolated from the 10 s population benchmarks, 2 threads:")
    lines.append("")
    for label, name in (("batched", pop2), ("scalar OpenMP loop (before)", loop2),
                        ("batched FSMC", "BM_Population/fsmc/threads:2/real_time"),
                        ("batched STA", "BM_Population/sta/threads:2/real_time")):
        rps = get(rollout, name, "rollouts_per_s")
        lines.append(f"- {label}: {fmt(None if rps is None else 5000 * 4 / rps)} s")
    lines.append("")
    lines.append("All medians:")
    lines.append("")
    lines.append("| benchmark | real time | CPU time | items/s | rollouts/s |")
    lines.append("| --- | ---: | ---: | ---: | ---: |")
    for results in (rollout, step, fuzzy):
        for name, r in results.items():
            lines.append(f"| {name} | {fmt(r.get('real_s') * 1e3)} ms | {fmt(r.get('cpu_s') * 1e3)} ms | "
                         f"{fmt(r.get('items_per_second'))} | {fmt(r.get('rollouts_per_s'))} |")
    text = "\n".join(lines) + "\n"
    with open(out_path, "w") as f:
        f.write(text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
