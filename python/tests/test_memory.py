"""Memory stays flat over many calls: the bindings keep nothing per call."""
import numpy as np

import slender


def rss_bytes():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    raise AssertionError("no VmRSS in /proc/self/status")


def test_rss_flat_over_ten_thousand_calls(robot):
    q = slender.joints_from_sections(robot, slender.shape(robot, "cc"))
    for _ in range(500):  # allocator and numpy caches warm
        slender.forward(robot, q)
    before = rss_bytes()
    for _ in range(10_000):
        kin = slender.forward(robot, q, with_jacobian=True)
        dL = slender.cable_length_changes(robot, q)
    growth = rss_bytes() - before
    assert kin.X_WD.shape == (robot.disk_count, 4, 4) and dL.shape == (robot.cable_count,)
    assert growth < 5 * 1024 * 1024, f"RSS grew by {growth / 1e6:.1f} MB over 10,000 calls"


def test_rss_flat_over_warm_inverse_solves(robot):
    q = slender.joints_from_sections(robot, slender.shape(robot, "cc"))
    o = slender.Options()
    o.stability = "none"
    start = slender.inverse(robot, q=q, payload_kg=0.125, options=o)
    w = slender.Workspace()
    for _ in range(50):
        slender.inverse(robot, q=q, payload_kg=0.125, options=o, warm_start=start, workspace=w)
    before = rss_bytes()
    for _ in range(1000):
        r = slender.inverse(robot, q=q, payload_kg=0.125, options=o, warm_start=start, workspace=w)
    assert r.converged
    assert rss_bytes() - before < 5 * 1024 * 1024
    # Errors leave nothing behind either.
    before = rss_bytes()
    for _ in range(10_000):
        try:
            slender.forward(robot, np.zeros(3))
        except slender.InvalidArgument:
            pass
    assert rss_bytes() - before < 5 * 1024 * 1024


def test_rss_flat_over_planning_calls(robot):
    # The planner's frames and clearance, and a short plan's arrays, called many times.
    planner = slender.Planner(robot, step=0.01, final_feed=0.05, with_statics=False)
    plan = planner.insert()
    q = plan.joint_angles[-1]
    for _ in range(200):
        planner.clearance(planner.disk_frames(plan.feed[-1], q))
    before = rss_bytes()
    for _ in range(10_000):
        c = planner.clearance(planner.disk_frames(plan.feed[-1], q))
    for _ in range(1_000):
        arrays = (plan.X_WB, plan.joint_angles, plan.clearances, plan.summary_json())
    growth = rss_bytes() - before
    assert abs(c.distance - plan.clearance[-1]) < 1e-12 and arrays[0].shape == (len(plan), 4, 4)
    assert growth < 5 * 1024 * 1024, f"RSS grew by {growth / 1e6:.1f} MB"
