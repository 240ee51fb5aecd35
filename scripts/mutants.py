#!/usr/bin/env python3
"""Mutation audit: does each plausible one-line bug make a unit test fail?

Reads the catalogue scripts/mutants/*.txt (blocks of `@ id`, `file:`, `find:`, `replace:`,
`tests:`, `why:`; see scripts/mutants/README.md), copies the tracked sources to a scratch
tree, builds the unit tests there once, then for each mutant: replaces the one occurrence of
`find` in `file`, rebuilds, runs the binary named by `tests:` first and the other unit test
binaries after it, and restores the file. A mutant is killed when a test fails (or times
out), survives when every unit test passes, and is stillborn when it does not compile
(counted apart: it says nothing about the tests). Prints one line per mutant and the kill
rate. The working tree is never touched.

  scripts/mutants.sh [--only REGEX] [--list] [--work DIR] [--timeout S]
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
UNIT = ["common_tests", "vision_tests", "robot_tests", "behavior_tests", "sim_tests",
        "analysis_tests", "match_tests"]
# Where each binary is built, relative to the build folder (tests/ mirrors the sources).
BINARY_DIR = {b: "tests/" + b[: -len("_tests")] for b in UNIT}
BINARY_DIR["analysis_tests"] = "tests/sim"
BINARY_DIR["match_tests"] = "tests/sim"
KEYS = ("file", "find", "replace", "tests", "why", "survives")


def read_catalogue():
    mutants, seen = [], set()
    folder = os.path.join(ROOT, "scripts", "mutants")
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".txt"):
            continue
        path = os.path.join(folder, name)
        current = None
        with open(path, encoding="utf-8") as f:
            for line_no, raw in enumerate(f, 1):
                line = raw.rstrip("\n")
                where = f"{os.path.relpath(path, ROOT)}:{line_no}"
                if line.startswith("@ "):
                    current = {"id": line[2:].strip(), "where": where}
                    if current["id"] in seen:
                        sys.exit(f"{where}: duplicate mutant id '{current['id']}'")
                    seen.add(current["id"])
                    mutants.append(current)
                elif not line.strip() or line.startswith("#"):
                    continue
                elif current is None:
                    sys.exit(f"{where}: a line outside a '@ id' block")
                else:
                    key, sep, value = line.partition(": ")
                    if not sep or key not in KEYS:
                        sys.exit(f"{where}: expected one of {', '.join(KEYS)} then ': ', got '{line}'")
                    current[key] = value
    for m in mutants:
        for key in ("file", "find", "replace", "tests"):
            if key not in m:
                sys.exit(f"{m['where']}: mutant '{m['id']}' has no '{key}:'")
        if m["tests"] not in UNIT:
            sys.exit(f"{m['where']}: tests: '{m['tests']}' is not one of {', '.join(UNIT)}")
        text = open(os.path.join(ROOT, m["file"]), encoding="utf-8").read()
        n = text.count(m["find"])
        if n != 1:
            sys.exit(f"{m['where']}: mutant '{m['id']}': find text occurs {n} times in {m['file']} (need 1)")
    return mutants


def run(cmd, cwd, timeout=None, log=None):
    with open(log, "w") if log else open(os.devnull, "w") as out:
        try:
            return subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, timeout=timeout).returncode
        except subprocess.TimeoutExpired:
            return "timeout"


def prepare(work, jobs):
    src, build = os.path.join(work, "src"), os.path.join(work, "build")
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=ROOT, check=True,
                           capture_output=True, text=True).stdout.split()
    for rel in files:
        s, d = os.path.join(ROOT, rel), os.path.join(src, rel)
        if not os.path.isfile(s):
            continue
        os.makedirs(os.path.dirname(d), exist_ok=True)
        # Copy only what changed, so the scratch build stays incremental between runs.
        if not os.path.exists(d) or open(s, "rb").read() != open(d, "rb").read():
            shutil.copy2(s, d)
    # Tests are listed when they run, not after each link (gtest's discovery at build time
    # times out on a busy machine and would look like a mutant that does not compile).
    rc = run(["cmake", "-S", src, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
              "-DSPOTKICK_BUILD_BENCH=OFF", "-DCMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE=PRE_TEST"],
             ROOT, log=os.path.join(work, "configure.log"))
    if rc != 0:
        sys.exit(f"mutants: configure failed, see {work}/configure.log")
    return src, build


def build_units(build, jobs, log):
    return run(["cmake", "--build", build, "-j", str(jobs), "--target", *UNIT], build, log=log)


def run_units(build, first, timeout, log_dir):
    """Returns the binary that failed first, or None when all pass."""
    for binary in [first] + [b for b in UNIT if b != first]:
        exe = os.path.join(build, BINARY_DIR[binary], binary)
        rc = run([exe, "--gtest_brief=1"], os.path.dirname(exe), timeout, os.path.join(log_dir, binary + ".log"))
        if rc != 0:
            return binary + (" (timeout)" if rc == "timeout" else "")
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", default="", help="regex on mutant ids")
    ap.add_argument("--list", action="store_true", help="list the catalogue and stop")
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "mutants"))
    ap.add_argument("--timeout", type=int, default=600, help="seconds per test binary")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    args = ap.parse_args()
    mutants = [m for m in read_catalogue() if re.search(args.only, m["id"])]
    if args.list:
        for m in mutants:
            print(f"{m['id']:<34} {m['file']:<32} {m.get('why', '')}")
        return 0
    os.makedirs(args.work, exist_ok=True)
    src, build = prepare(args.work, args.jobs)
    logs = os.path.join(args.work, "logs")
    os.makedirs(logs, exist_ok=True)
    if build_units(build, args.jobs, os.path.join(logs, "build_clean.log")) != 0:
        sys.exit(f"mutants: the unmutated tree does not build, see {logs}/build_clean.log")
    failed = run_units(build, UNIT[0], args.timeout, logs)
    if failed:
        sys.exit(f"mutants: the unmutated tree fails {failed}; fix that first ({logs})")
    killed, survived, stillborn = [], [], []
    for i, m in enumerate(mutants, 1):
        path = os.path.join(src, m["file"])
        original = open(path, encoding="utf-8").read()
        t0 = time.time()
        try:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original.replace(m["find"], m["replace"], 1))
            log_dir = os.path.join(logs, m["id"])
            os.makedirs(log_dir, exist_ok=True)
            if build_units(build, args.jobs, os.path.join(log_dir, "build.log")) != 0:
                status = "stillborn (does not compile)"
                stillborn.append(m)
            else:
                by = run_units(build, m["tests"], args.timeout, log_dir)
                if by:
                    status = "killed by " + by
                    killed.append(m)
                else:
                    status = "SURVIVED" + (f" ({m['survives']})" if "survives" in m else "")
                    survived.append(m)
        finally:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original)
            os.utime(path)  # newer than the mutated build, so the next build restores it
        print(f"[{i}/{len(mutants)}] {m['id']:<34} {status}  ({time.time() - t0:.0f} s)", flush=True)
    build_units(build, args.jobs, os.path.join(logs, "build_restore.log"))
    judged = len(killed) + len(survived)
    print(f"\nmutants: {len(killed)} killed, {len(survived)} survived, {len(stillborn)} stillborn; "
          f"kill rate {len(killed)}/{judged} = {100.0 * len(killed) / max(1, judged):.0f}%")
    for m in survived:
        print(f"  survived: {m['id']} ({m['file']}): {m.get('why', '')}")
    return 0 if not survived else 1


if __name__ == "__main__":
    sys.exit(main())
