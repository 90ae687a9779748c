#!/usr/bin/env python3
"""Times arcid.fit_circles on 10^5 noisy 60° arcs of 20 points (σ = 0.06 R), the batch of the
Python module's speed goal, against the C++ benchmark circle2/<method>/arc60/20 (arcid-bench
reports CPU ns per fit on one thread). Prints the median of --repeat runs, on one thread (the
like-for-like comparison) and on all cores.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py [--method hyper] [--repeat 5]
"""
import argparse
import time

import numpy as np

import arcid


def arcs(k, n, sigma, seed):
    rng = np.random.default_rng(seed)
    t = np.deg2rad(60.0 + 60.0 * np.arange(n) / (n - 1))
    unit = np.stack([np.cos(t), np.sin(t)], axis=-1)
    return np.ascontiguousarray(unit[None] + rng.normal(scale=sigma, size=(k, n, 2)))


def median_seconds(fn, repeat):
    times = []
    for _ in range(repeat):
        start_cpu, start = time.process_time(), time.perf_counter()
        fn()
        times.append((time.perf_counter() - start, time.process_time() - start_cpu))
    times.sort()
    return times[len(times) // 2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--method", default="hyper")
    parser.add_argument("--arcs", type=int, default=100_000)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    batch = arcs(args.arcs, 20, 0.06, 1)
    for threads in (1, 0):
        wall, cpu = median_seconds(lambda: arcid.fit_circles(batch, args.method, threads=threads),
                                   args.repeat)
        label = "1 thread" if threads == 1 else "all cores"
        print(f"{args.method} {args.arcs} arcs x 20 points, {label}: wall {wall:.3f} s "
              f"({1e9 * wall / args.arcs:.0f} ns/fit), process CPU {cpu:.3f} s "
              f"({1e9 * cpu / args.arcs:.0f} ns/fit)")


if __name__ == "__main__":
    main()
