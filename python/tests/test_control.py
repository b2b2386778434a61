"""The simulated closed loop from Python equals the CLI's JSON for the same request (to 1e-12)."""
import numpy as np
import pytest

import slender

from documents import assert_same_document


def test_hold_shape_equals_cli(robot, cli):
    doc = cli.json("control", "hold", "--shape", "cc", "--payload-g", "125")
    hold = slender.hold_shape(robot, slender.shape(robot, "cc"), payload_kg=0.125)
    assert hold.met == doc["met"] and hold.met
    assert_same_document(hold.to_json(), doc)
    assert hold.tracking.cycles == doc["tracking"]["cycles"]
    assert hold.tracking.error < 0.5e-3 < hold.tracking.errors[0]
    assert hold.targets.shape == (2, 3) and hold.motors.shape == (robot.cable_count,)
    assert hold.open_loop.converged and hold.arm.converged


def test_hold_shape_options_and_refusals(robot, cli):
    tip = slender.hold_shape(robot, slender.shape(robot, "cc"), payload_kg=0.125, measure="tip", cycles=2)
    assert tip.tracking.cycles <= 2 and tip.targets.shape == (1, 3)
    with pytest.raises(slender.InvalidArgument, match="measure: 'eyes'"):
        slender.hold_shape(robot, measure="eyes")
    with pytest.raises(slender.InvalidArgument):
        slender.hold_shape(robot, gain=0.0)
    with pytest.raises(slender.InvalidArgument) as e:
        slender.hold_shape(robot, payload_kg=-1.0)
    assert str(e.value) == cli.error("control", "hold", "--payload-g", "-1").replace(
        "--payload-g", "payload_kg").replace("[g]", "[kg]")


def test_closed_loop_insertion_equals_cli(robot, cli):
    doc = cli.json("control", "insert", "--step-mm", "10", "--to-feed-mm", "100")
    planner = slender.Planner(robot, step=0.01, final_feed=0.1, midline_c=True)  # as control insert plans
    plan = planner.insert()
    progress = []
    loop = slender.run_closed_loop(plan, progress=lambda i, n: progress.append(n))
    assert loop.status == doc["status"]
    assert_same_document(loop.to_json(), doc)
    n = len(loop)
    assert loop.feed.shape == (n,) and loop.tensions.shape == (n, robot.cable_count)
    assert loop.p_WT.shape == (n, 3) and progress
    np.testing.assert_allclose(loop.feed, plan.feed[:n], atol=1e-12)
    assert loop.summary.steps == n
