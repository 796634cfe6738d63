#!/usr/bin/env python3
"""Mutation test of the input parsers: feeds seeded random corruptions of the scenario
file, of `--set` values and of a parameter JSON file to `auvtune simulate` and requires,
for every one, exit 0 (the corruption happened to stay valid) or exit 2 with an
`auvtune: error:` message — never a crash (signal), never exit 1, never a traceback-like
silence.

    tests/mutation_test.py AUVTUNE_BINARY SOURCE_DIR [CASES]
"""
import json
import os
import random
import subprocess
import sys
import tempfile

JUNK = ["", "nan", "inf", "-inf", "1e308", "-1e308", "1e-320", "0", "-1", "18446744073709551616",
        "x", "\"", "[", "]", "{", "=", "==", "\\", "\x00", "1,2", "true", "é", " ", "#", "0x10", "1e", "--"]


def mutate_text(rng, text):
    chars = list(text)
    for _ in range(rng.randint(1, 4)):
        op = rng.randrange(4)
        pos = rng.randrange(len(chars) + 1)
        if op == 0 and chars:
            del chars[min(pos, len(chars) - 1)]
        elif op == 1:
            chars.insert(pos, rng.choice(["=", "\"", "[", "]", "\n", "#", ".", "-", "e", "9", "\x00", "é"]))
        elif op == 2 and chars:
            chars[min(pos, len(chars) - 1)] = rng.choice("0123456789.=-\"[]\n ")
        else:
            junk = rng.choice(JUNK)
            chars[pos:pos] = list(junk)
    return "".join(chars).replace("\x00", "")  # argv cannot carry NUL


def run(binary, args, env):
    args = [a.replace("\x00", "") for a in args]  # argv cannot carry NUL
    r = subprocess.run([binary] + args, capture_output=True, text=True, errors="replace", env=env, timeout=120)
    return r.returncode, r.stdout + r.stderr


def main():
    binary, source = sys.argv[1], sys.argv[2]
    cases = int(sys.argv[3]) if len(sys.argv) > 3 else 150
    rng = random.Random(20261213)
    scenario = open(os.path.join(source, "scenarios", "paper.toml"), encoding="utf-8").read()
    keys = [line.split("=")[0].strip() for line in scenario.splitlines()
            if "=" in line and not line.lstrip().startswith("#")]
    env = dict(os.environ)
    bad = []
    refused = 0
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(cases):
            kind = i % 3
            short = ["--set", "horizon=0.2"]
            if kind == 0:  # a corrupted scenario file
                path = os.path.join(tmp, f"s{i}.toml")
                with open(path, "w", encoding="utf-8", errors="replace") as f:
                    f.write(mutate_text(rng, scenario))
                args = ["simulate", "--controller", "smc", "--params", "paper-smc", "--scenario", path] + short
            elif kind == 1:  # a corrupted --set value or key
                key = rng.choice(keys)
                value = rng.choice(JUNK + [mutate_text(rng, "1.5")])
                text = mutate_text(rng, f"{key}={value}") if rng.random() < 0.3 else f"{key}={value}"
                args = ["simulate", "--controller", "smc", "--params", "paper-smc"] + short + ["--set", text]
            else:  # a corrupted parameter file
                path = os.path.join(tmp, f"p{i}.json")
                good = json.dumps({"controller": "sta", "params": [7.9, 8.1, 4.1, 13.4, 12.1, 13.9, 2.9, 1.2, 7.2]})
                with open(path, "w", encoding="utf-8", errors="replace") as f:
                    f.write(mutate_text(rng, good))
                args = ["simulate", "--controller", "sta", "--params", path] + short
            code, out = run(binary, args, env)
            ok = code == 0 or (code == 2 and "auvtune: error:" in out)
            refused += code == 2
            if not ok:
                bad.append((code, args, out.strip().splitlines()[-1:] if out.strip() else ["(no output)"]))
    for code, args, last in bad[:20]:
        print(f"exit {code}: {' '.join(args)}\n    {last[0]}")
    passed = cases - len(bad)
    print(f"mutation: {refused} of {cases} corrupted inputs refused with exit 2, the rest still valid")
    print(f"mutation: {passed} passed, {len(bad)} failed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
