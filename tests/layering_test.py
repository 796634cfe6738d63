#!/usr/bin/env python3
"""The layers only depend downward: reads every project #include and fails on one that
points at the same or a higher layer than allowed.

    tests/layering_test.py [SOURCE_DIR]        # exit 1 and a list of offending lines
    tests/layering_test.py --self-test DIR     # the check catches an injected upward include

The allowed dependencies of each folder are declared below (the same order as the CMake
targets). A folder may include itself and any folder it lists."""
import pathlib
import re
import sys

ALLOWED = {
    "support": set(),
    "paper": {"support"},
    "plant": set(),
    "controllers": {"plant", "paper", "support"},
    "closed_loop": {"controllers", "plant", "paper", "support"},
    "tuners": {"support"},
    "objectives": {"closed_loop", "controllers", "plant", "paper", "tuners", "support"},
    "problems": {"objectives", "closed_loop", "controllers", "plant", "paper", "tuners", "support"},
    "experiments": {"problems", "objectives", "closed_loop", "controllers", "plant", "paper", "tuners", "support"},
    # Reports read files: no rollout, no objective, no tuner run.
    "reports": {"experiments", "paper", "tuners", "support", "controllers", "plant"},
    "cli": {"reports", "experiments", "problems", "objectives", "closed_loop", "controllers", "plant", "paper",
            "tuners", "support"},
    "python": {"experiments", "problems", "objectives", "closed_loop", "controllers", "plant", "paper", "tuners",
               "support"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def violations(root: pathlib.Path):
    for layer, allowed in ALLOWED.items():
        folder = root / layer
        if not folder.is_dir():
            continue
        for path in sorted(folder.rglob("*")):
            if path.suffix not in {".hpp", ".cpp", ".h", ".cc"}:
                continue
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = m.group(1)
                top = target.split("/", 1)[0]
                if top not in ALLOWED or top == layer:
                    continue  # a system header written with quotes, or the same layer
                if top not in allowed:
                    yield f"{path.relative_to(root)}:{number}: {layer}/ includes {target} ({top}/ is not below {layer}/)"


def self_test(root: pathlib.Path) -> int:
    """The checker must notice a model header that includes a controller: copy the tree's
    sources, add such an include to plant/auv_model.hpp, and expect exactly that line."""
    import shutil
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        copy = pathlib.Path(tmp)
        for layer in ALLOWED:
            if (root / layer).is_dir():
                shutil.copytree(root / layer, copy / layer)
        model = copy / "plant" / "auv_model.hpp"
        model.write_text('#include "controllers/smc.hpp"\n' + model.read_text(encoding="utf-8"), encoding="utf-8")
        bad = list(violations(copy))
        clean = list(violations(root))
    ok = clean == [] and len(bad) == 1 and bad[0].startswith("plant/auv_model.hpp:1: plant/ includes controllers/smc.hpp")
    print("layering self-test:", "passed" if ok else f"FAILED (clean tree: {clean}, injected: {bad})")
    return 0 if ok else 1


def main() -> int:
    if len(sys.argv) > 1 and sys.argv[1] == "--self-test":
        return self_test(pathlib.Path(sys.argv[2]))
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[1])
    bad = list(violations(root))
    for v in bad:
        print(v)
    print(f"layering: {len(bad)} upward include(s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
