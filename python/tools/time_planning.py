"""Times the default insertion from Python, the case of the C++ benchmark BM_PlanInsertion/0
(bench/planning_bench.cpp): the default robot and scene with the C on the mid-line, 1 mm steps, no statics (the configurations
and clearances of 770 steps), wall-clock and CPU time, and then what the bindings add: every
per-step array of the plan.

    PYTHONPATH=build/python /usr/bin/python3 python/tools/time_planning.py [--rounds 3]
"""
import argparse
import statistics
import time

import slender


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()

    # The benchmark's scene is planning::default_scene(): the C on the liner mid-line (midline_c).
    planner = slender.Planner(slender.load_robot(), with_statics=False, midline_c=True)
    inserts, cpu, arrays = [], [], []
    for _ in range(args.rounds):
        start, start_cpu = time.perf_counter(), time.process_time()
        plan = planner.insert()
        inserts.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
        start = time.perf_counter()
        for name in ("feed", "X_WB", "configurations", "joint_angles", "max_deviation", "clearance", "p_WT",
                     "clearances", "shapes"):
            getattr(plan, name)
        arrays.append(time.perf_counter() - start)
    assert plan.status == "complete", plan.message
    print(f"default insertion without statics from Python: {statistics.median(inserts) * 1e3:.0f} ms, "
          f"CPU {statistics.median(cpu) * 1e3:.0f} ms (median of {args.rounds}; {len(plan)} steps); "
          f"every per-step array of the plan: "
          f"{statistics.median(arrays) * 1e3:.2f} ms")


if __name__ == "__main__":
    main()
