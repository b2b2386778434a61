"""Times one warm inverse statics from Python, the case of the C++ benchmark BM_InverseStatics_Warm
(bench/statics_bench.cpp): the default robot at C-c with 125 g, friction pulling, no stability
check, warm-started from the solution of a configuration 1° away, one workspace reused.

    PYTHONPATH=build/python /usr/bin/python3 python/tools/time_inverse.py [--calls N]
"""
import argparse
import statistics
import time

import numpy as np

import slender


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=2000, help="timed calls per round")
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()

    robot = slender.load_robot()
    target = slender.shape(robot, "cc")
    nearby = target.copy()
    one_dof = np.array(robot.section_dofs[1:]) == 1
    nearby[1:, 0] += np.radians(np.where(one_dof, -1.0, 1.0))
    options = slender.Options()
    options.stability = "none"
    at_nearby = slender.inverse(robot, nearby, payload_kg=0.125, options=options)
    workspace = slender.Workspace()

    def solve():
        return slender.inverse(robot, target, payload_kg=0.125, options=options, warm_start=at_nearby,
                               workspace=workspace)

    for _ in range(100):
        r = solve()
    assert r.converged, r.brief_report()
    per_call = []
    for _ in range(args.rounds):
        start = time.perf_counter()
        for _ in range(args.calls):
            solve()
        per_call.append((time.perf_counter() - start) / args.calls)
    print(f"warm inverse statics from Python: {statistics.median(per_call) * 1e6:.1f} µs per call "
          f"(median of {args.rounds} rounds of {args.calls}; best {min(per_call) * 1e6:.1f} µs; "
          f"{r.iterations} iterations)")


if __name__ == "__main__":
    main()
