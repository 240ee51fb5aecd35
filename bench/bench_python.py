"""What stepping an episode from Python costs: the same oracle episode (no rendering, so the
binding's share is as large as it gets) stepped to its end in C++ (Episode.run, the
baseline) and from Python (`while not ep.done: obs = ep.step()`, an observation dict built
every tick), alternating, REPEATS times each; prints both medians and their ratio. And the
same for a rendered episode on the ideal camera (an image view every tick); then episodes
in two Python threads against one thread.

    PYTHONPATH=build/release/python python3 bench/bench_python.py [--repeats 15]
"""

import argparse
import statistics
import time

import spotkick


def timed(fn):
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def compare(label, scenario, seed, repeats):
    def in_cpp():
        spotkick.Episode(scenario, seed).run()

    def in_python():
        ep = spotkick.Episode(scenario, seed)
        while not ep.done:
            ep.step()

    ref = spotkick.Episode(scenario, seed).run()
    ep = spotkick.Episode(scenario, seed)
    while not ep.done:
        ep.step()
    assert ep.result == ref, "stepping from Python changed the episode"
    cpp, py = [], []
    for _ in range(repeats):
        cpp.append(timed(in_cpp))
        py.append(timed(in_python))
    c, p = statistics.median(cpp), statistics.median(py)
    ticks = ref["trace_len"]
    print(f"{label}: {ticks} ticks, outcome {ref['outcome']}")
    print(f"  C++ Episode.run (baseline)  median {c * 1e3:8.1f} ms  ({c / ticks * 1e6:6.1f} us/tick)")
    print(f"  Python step loop            median {p * 1e3:8.1f} ms  ({p / ticks * 1e6:6.1f} us/tick)")
    print(f"  ratio Python / C++          {p / c:.3f}  (+{(p - c) / ticks * 1e6:.1f} us a tick)")
    return p / c


def threads(scenario, episodes, repeats):
    """Episodes in a pool of two Python threads against one after another: the C++ core
    steps with the GIL released, so on two cores the pool should take about half."""
    import concurrent.futures

    def sequential():
        for seed in range(episodes):
            spotkick.Episode(scenario, seed).run()

    def pooled():
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            list(pool.map(lambda seed: spotkick.Episode(scenario, seed).run(), range(episodes)))

    one, two = [], []
    for _ in range(repeats):
        one.append(timed(sequential))
        two.append(timed(pooled))
    a, b = statistics.median(one), statistics.median(two)
    print(f"{episodes} oracle episodes: one thread (baseline) median {a * 1e3:.0f} ms, "
          f"two threads {b * 1e3:.0f} ms, speed-up {a / b:.2f}x")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args()
    path = spotkick.asset_dir() + "/scenarios/no_keeper.yaml"
    oracle = spotkick.load_scenario(path, perception={"source": "oracle"})
    compare("oracle episode (no_keeper, oracle percepts)", oracle, args.seed, args.repeats)
    ideal = spotkick.load_scenario(path, camera={"model": "ideal"})
    compare("rendered episode (no_keeper, ideal camera)", ideal, args.seed, max(3, args.repeats // 5))
    threads(oracle, 16, max(3, args.repeats // 5))


if __name__ == "__main__":
    main()
