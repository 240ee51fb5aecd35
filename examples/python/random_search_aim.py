"""Random search for the kicker's aim against the diving keeper, on oracle percepts.

Each candidate aim (uniform along the goal line) plays the same seeds (common random
numbers, so candidates differ by their aim, not their luck); the best one and the shipped
planner then play fresh seeds, so the comparison is not flattered by the choice.
Run from the repository root:
    PYTHONPATH=build/release/python python3 examples/python/random_search_aim.py
(--candidates 12 --episodes 16 --final 64: 12 x 16 + 2 x 64 = 320 episodes.)
"""

import argparse
import concurrent.futures
import json
import math
import os
import random

import spotkick


def wilson(k, n, z=1.959964):
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (centre - half, centre + half)


def goals(scenario, aim, seeds, pool):
    """Goals in episodes SEEDS, aiming at AIM (None: the shipped planner's choice)."""
    kicker = None if aim is None else (lambda obs: {"aim_y": aim})
    runs = pool.map(lambda s: spotkick.Episode(scenario, s, kicker=kicker).run(), seeds)
    return sum(r["outcome"] == "goal" for r in runs)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="assets/scenarios/keeper_dive.yaml")
    parser.add_argument("--candidates", type=int, default=12)
    parser.add_argument("--episodes", type=int, default=16, help="per candidate")
    parser.add_argument("--final", type=int, default=64, help="fresh episodes for the best and the planner")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()

    scenario = spotkick.load_scenario(args.scenario, perception={"source": "oracle"})
    rng = random.Random(args.seed)
    half = 1.2  # the goal's inner half width is 1.3 m: aims beyond 1.2 m hit the post
    search_seeds = list(range(1000, 1000 + args.episodes))
    final_seeds = list(range(5000, 5000 + args.final))
    # Episodes step with the GIL released: threads run them in parallel.
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        tried = []
        for _ in range(args.candidates):
            aim = round(rng.uniform(-half, half), 3)
            tried.append((goals(scenario, aim, search_seeds, pool), aim))
        best_goals, best_aim = max(tried)
        best_final = goals(scenario, best_aim, final_seeds, pool)
        planner_final = goals(scenario, None, final_seeds, pool)
    report = {
        "scenario": scenario.name,
        "candidates": [{"aim_y": a, "goals": g, "episodes": args.episodes} for g, a in sorted(tried, key=lambda t: t[1])],
        "best_aim_y": best_aim,
        "best": {"goals": best_final, "episodes": args.final, "wilson95": wilson(best_final, args.final)},
        "planner": {"goals": planner_final, "episodes": args.final, "wilson95": wilson(planner_final, args.final)},
    }
    if args.json:
        print(json.dumps(report))
        return
    for c in report["candidates"]:
        print(f"aim {c['aim_y']:+.3f} m: {c['goals']}/{c['episodes']} goals")
    for name in ("best", "planner"):
        r = report[name]
        lo, hi = r["wilson95"]
        label = f"best aim {best_aim:+.3f} m" if name == "best" else "shipped planner"
        print(f"{label:>20} on {r['episodes']} fresh seeds: {r['goals'] / r['episodes']:.0%} goals [{lo:.0%}, {hi:.0%}]")


if __name__ == "__main__":
    main()
