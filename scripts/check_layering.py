#!/usr/bin/env python3
"""Check that every folder of the tree includes only the folders it may (docs/architecture.md, "Layers").

Reads every .h and .cc file under the layered folders, takes each `#include "folder/..."` and `#include <safegym/...>`
(the installed API, include/safegym/), and fails naming the file, line and rule for each include a rule forbids.
Folders not listed (apps/, python/, tests/, bench/) may include anything. Run from anywhere:

    scripts/check_layering.py [--root DIR]
    scripts/check_layering.py --self-test   # the check catches a forbidden include in a scratch tree
"""
import argparse
import pathlib
import re
import sys
import tempfile

# What each folder may include besides itself. "include" is the public API (<safegym/...>); "common" the internal
# helpers beneath everything (worker pool), which include nothing of ours.
ALLOWED = {
    "include": set(),
    "common": set(),
    "core": {"include", "common"},
    "render": {"include"},
    "video": {"include"},
    "environments": {"include", "render"},
    "harness": {"include"},
    "leaderboard": {"include", "harness"},
    "baselines": {"include", "harness", "common"},
}
# Folders whose includes are checked against ALLOWED when they are the target of an include.
OURS = set(ALLOWED) | {"apps", "python", "tests", "bench"}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def folder_of_include(bracket, path):
    """The folder of ours an include names, or None for a system or third-party header."""
    if path.startswith("safegym/"):
        return "include"
    if bracket == '"' and "/" in path:
        top = path.split("/", 1)[0]
        if top in OURS:
            return top
    return None


def check(root):
    problems = []
    checked = 0
    for folder, allowed in ALLOWED.items():
        base = root / folder
        if not base.is_dir():
            problems.append(f"{folder}/: missing (the layering rules name it)")
            continue
        for path in sorted(base.rglob("*")):
            if path.suffix not in (".h", ".cc") or not path.is_file():
                continue
            checked += 1
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                target = folder_of_include(match.group(1), match.group(2))
                if target is None or target == folder or target in allowed:
                    continue
                may = ", ".join(sorted(allowed)) or "nothing of ours"
                problems.append(f"{path.relative_to(root)}:{number}: includes {match.group(2)} ({target}/); "
                                f"{folder}/ may include {may}")
    return checked, problems


def self_test():
    """Build a scratch tree with one allowed and two forbidden includes; the check must name exactly the two."""
    with tempfile.TemporaryDirectory() as scratch:
        root = pathlib.Path(scratch)
        for folder in ALLOWED:
            (root / folder).mkdir()
        (root / "environments" / "task.h").write_text('#include <safegym/env.h>\n#include "render/canvas.h"\n')
        (root / "core" / "env.cc").write_text('#include <vector>\n#include "render/canvas.h"\n')
        (root / "baselines" / "agent.cc").write_text('#include "environments/classic/cartpole/cartpole.h"\n')
        checked, problems = check(root)
        expected = ["core/env.cc:2:", "baselines/agent.cc:1:"]
        found = sorted(p.split(" ")[0] for p in problems)
        if checked != 3 or found != sorted(expected):
            print(f"check_layering --self-test: expected problems at {expected} in 3 files, got {problems} in "
                  f"{checked}", file=sys.stderr)
            return 1
    print("check_layering --self-test: the two forbidden includes were found, the allowed ones passed")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=pathlib.Path, default=pathlib.Path(__file__).resolve().parent.parent,
                        help="the repository (default: this script's)")
    parser.add_argument("--self-test", action="store_true", help="check the checker on a scratch tree")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    checked, problems = check(args.root)
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        print(f"check_layering: {len(problems)} forbidden include(s) in {checked} files", file=sys.stderr)
        return 1
    if checked == 0:
        print("check_layering: no files found under the layered folders", file=sys.stderr)
        return 1
    print(f"check_layering: {checked} files, every include allowed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
