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


def test_hold_and_loop_members_equal_the_json(robot, cli):
    doc = cli.json("control", "hold", "--shape", "cc", "--payload-g", "125")
    hold = slender.hold_shape(robot, slender.shape(robot, "cc"), payload_kg=0.125)
    t, d = hold.tracking, doc["tracking"]
    assert (t.met, t.plant_failed, t.message, t.cycles, t.error_marker, t.saturated, t.tension_guarded) == (
        d["met"], d["plant_failed"], d["message"], d["cycles"], d["error_marker"], d["saturated"], d["tension_guarded"])
    assert t.status == "met"  # met and plant_failed are read from it
    assert t.first_error == pytest.approx(d["open_loop_error_m"], abs=1e-12)
    np.testing.assert_allclose(t.errors, d["errors_m"], rtol=0, atol=1e-12)
    assert t.commanded.shape == (robot.dof,)
    assert hold.reversals == doc["reversals"]
    asked = slender.shape(robot, "cc")
    np.testing.assert_array_equal(hold.configuration[:, 0], asked[:, 0])  # θ; φ is read for 2-DoF sections only
    np.testing.assert_array_equal(hold.configuration[10:, 1], asked[10:, 1])

    cli_loop = cli.json("control", "insert", "--step-mm", "10", "--to-feed-mm", "50")["closed_loop"]
    plan = slender.Planner(robot, step=0.01, final_feed=0.05, midline_c=True).insert()
    loop = slender.run_closed_loop(plan)
    s = loop.summary
    assert (s.steps, s.worst_tracking_step, s.steps_not_met, s.cycles, s.reversals, s.peak_tension_cable) == (
        cli_loop["steps"], cli_loop["worst_tracking_step"], cli_loop["steps_not_met"], cli_loop["cycles"],
        cli_loop["reversals"], cli_loop["peak_tension_cable"])
    for ours, key in ((s.worst_tracking_error, "worst_tracking_error_m"), (s.worst_first_move_error, "worst_first_move_error_m"),
                      (s.worst_deviation, "worst_deviation_m"), (s.least_clearance, "least_clearance_m"),
                      (s.peak_tension, "peak_tension_n")):
        assert ours == pytest.approx(cli_loop[key], abs=1e-12), key
    assert loop.complete and loop.message == ""
    assert loop.tracking_error.max() == pytest.approx(s.worst_tracking_error, abs=1e-15)
    assert loop.deviation.max() == pytest.approx(s.worst_deviation, abs=1e-15)
    assert loop.clearance.min() == pytest.approx(s.least_clearance, abs=1e-15)
    assert loop.tensions.max() == pytest.approx(s.peak_tension, abs=1e-15)
    assert loop.joint_angles.shape == (len(loop), robot.coordinate_count)
    assert loop.displacements.shape == (len(loop), robot.cable_count)
