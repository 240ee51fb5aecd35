"""The Python examples run as the README says (from the repository root)."""

import json
import os
import subprocess
import sys

from conftest import ROOT


def run_example(*args):
    done = subprocess.run([sys.executable, *map(str, args)], cwd=ROOT, capture_output=True,
                          text=True, env=dict(os.environ), check=False)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_the_mirror_keeper_plays_five_episodes_and_stands_at_the_ball():
    out = run_example("examples/python/mirror_keeper.py").splitlines()
    assert [line.split(":")[0] for line in out] == ["seed %d" % i for i in range(5)]
    assert all(line.split()[2] in ("goal", "save", "miss", "out", "timeout") for line in out)


def test_the_random_search_reports_its_best_aim_on_fresh_seeds():
    report = json.loads(run_example("examples/python/random_search_aim.py", "--candidates", 3,
                                    "--episodes", 4, "--final", 6, "--jobs", 2, "--json"))
    candidates = report["candidates"]
    assert len(candidates) == 3
    best = max(candidates, key=lambda c: (c["goals"], c["aim_y"]))
    assert report["best_aim_y"] == best["aim_y"]
    assert all(abs(c["aim_y"]) <= 1.2 and 0 <= c["goals"] <= 4 for c in candidates)
    for name in ("best", "planner"):
        r = report[name]
        lo, hi = r["wilson95"]
        assert r["episodes"] == 6 and 0 <= r["goals"] <= 6
        assert lo <= r["goals"] / 6 <= hi
