"""Statics from Python equal the CLI's JSON for the same request (to 1e-12); options, warm starts,
workspaces, summaries and threads."""
import concurrent.futures

import numpy as np
import pytest

import slender

TOL = 1e-12


@pytest.fixture(scope="module")
def cc_q(robot):
    return slender.joints_from_sections(robot, slender.shape(robot, "cc"))


@pytest.fixture(scope="module")
def cc_loaded(robot, cc_q):
    return slender.inverse(robot, q=cc_q, payload_kg=0.125)


def assert_same_as_cli(result, doc):
    assert result.status == doc["status"]
    assert result.converged == doc["converged"]
    assert result.message == doc["message"]
    assert result.iterations == doc["iterations"]
    assert result.residual == pytest.approx(doc["residual_nm"], rel=0, abs=TOL)
    assert result.friction_fraction == doc["friction_fraction"]
    cables = doc["cables"]
    np.testing.assert_allclose(result.tensions, [c["tension_n"] for c in cables], rtol=0, atol=TOL)
    np.testing.assert_allclose(result.displacements, [c["displacement_m"] for c in cables], rtol=0, atol=TOL)
    np.testing.assert_allclose(result.length_changes, [c["length_change_m"] for c in cables], rtol=0, atol=TOL)
    np.testing.assert_allclose(result.stretches, [c["stretch_m"] for c in cables], rtol=0, atol=TOL)
    np.testing.assert_allclose(result.joint_angles, doc["joint_angles_rad"], rtol=0, atol=TOL)
    np.testing.assert_allclose(result.contact_moments, doc["contact_moments_nm"], rtol=0, atol=TOL)
    np.testing.assert_allclose(result.X_WT[:3, 3], doc["X_WT"]["position_m"], rtol=0, atol=TOL)
    np.testing.assert_allclose(result.X_WT[:3, :3], doc["X_WT"]["rotation"], rtol=0, atol=TOL)
    assert result.stability_checked == doc["stability"]["checked"]
    assert result.stable == doc["stability"]["stable"]
    assert result.control_mode == doc["stability"]["control"]
    assert result.min_stiffness_eigenvalue == pytest.approx(
        doc["stability"]["min_stiffness_eigenvalue_nm_per_rad"], rel=1e-12, abs=TOL)
    assert result.slack_cables == doc["slack_cables"]


def cable_list(values, scale=1.0):
    return ",".join(repr(float(v) * scale) for v in values)


def test_inverse_equals_cli(robot, cli, cc_loaded):
    doc = cli.json("statics", "inverse", "--shape", "cc", "--payload-g", "125")
    assert cc_loaded.converged
    assert_same_as_cli(cc_loaded, doc)
    assert cc_loaded.tensions.shape == (robot.cable_count,)
    assert cc_loaded.joint_angles.shape == (robot.coordinate_count,)
    assert len(cc_loaded.at_limit) == robot.coordinate_count


def test_inverse_unloaded_and_released_equals_cli(robot, cli, cc_q):
    doc = cli.json("statics", "inverse", "--shape", "cc", "--friction", "release")
    assert_same_as_cli(slender.inverse(robot, q=cc_q, friction="release"), doc)


def test_inverse_from_sections_is_the_same_shape(robot, cc_loaded):
    from_sections = slender.inverse(robot, slender.shape(robot, "cc"), payload_kg=0.125)
    assert from_sections.converged
    np.testing.assert_allclose(from_sections.tensions, cc_loaded.tensions, atol=1e-9)
    straight = slender.inverse(robot)
    assert straight.converged
    np.testing.assert_allclose(straight.joint_angles, np.zeros(robot.coordinate_count), atol=1e-6)


def test_forward_tension_equals_cli(robot, cli, cc_loaded):
    doc = cli.json("statics", "forward", "--tensions-n", cable_list(cc_loaded.tensions), "--payload-g", "125")
    result = slender.forward_tension(robot, cc_loaded.tensions, payload_kg=0.125)
    assert_same_as_cli(result, doc)


def test_forward_displacement_equals_cli(robot, cli, cc_loaded):
    mm = cable_list(cc_loaded.displacements, 1e3)
    doc = cli.json("statics", "forward", "--displacements-mm", mm, "--payload-g", "125")
    u = np.array([float(v) * 1e-3 for v in mm.split(",")])  # as the CLI reads --displacements-mm
    result = slender.forward_displacement(robot, u, payload_kg=0.125)
    assert_same_as_cli(result, doc)
    # From the inverse's own solution: it stays there.
    warm = slender.forward_displacement(robot, cc_loaded.displacements, start=cc_loaded, payload_kg=0.125)
    assert warm.converged and warm.summary.warm_start
    np.testing.assert_allclose(warm.joint_angles, cc_loaded.joint_angles, atol=1e-7)


def test_options_reach_the_solver(robot, cc_q):
    o = slender.Options()
    assert o.max_iterations == 200 and o.fallbacks and o.stability == "eigenvalue"
    o.stability = "none"
    r = slender.inverse(robot, q=cc_q, payload_kg=0.125, options=o)
    assert r.converged and not r.stability_checked
    o.max_iterations = 1
    o.fallbacks = False
    r = slender.inverse(robot, q=cc_q, payload_kg=0.125, options=o)
    assert r.status == "not converged (iteration limit)" and not r.converged
    assert r.summary.solves == 1
    o.sum_sensitivity = True
    o.max_iterations = 200
    r = slender.inverse(robot, q=cc_q, payload_kg=0.125, options=o)
    assert r.sum_sensitivity.shape == (robot.coordinate_count, robot.dof)
    with pytest.raises(slender.InvalidArgument, match="stability"):
        o.stability = "sometimes"
    o.residual_tolerance = -1.0
    with pytest.raises(slender.InvalidArgument):
        o.validate()
    with pytest.raises(slender.InvalidArgument):
        slender.inverse(robot, q=cc_q, options=o)


def test_warm_start_with_a_workspace(robot, cc_q, cc_loaded):
    nearby = slender.shape(robot, "cc")
    nearby[1:, 0] += np.radians(np.where(np.array(robot.section_dofs[1:]) == 1, -1.0, 1.0))
    o = slender.Options()
    o.stability = "none"
    start = slender.inverse(robot, nearby, payload_kg=0.125, options=o)
    w = slender.Workspace()
    warm = slender.inverse(robot, q=cc_q, payload_kg=0.125, options=o, warm_start=start, workspace=w)
    again = slender.inverse(robot, q=cc_q, payload_kg=0.125, options=o, warm_start=start, workspace=w)
    assert warm.converged and warm.summary.warm_start
    np.testing.assert_array_equal(warm.tensions, again.tensions)
    np.testing.assert_allclose(warm.tensions, cc_loaded.tensions, atol=1e-7)
    assert "converged" in warm.brief_report()
    assert warm.full_report().startswith(warm.brief_report())


def test_solves_in_threads_give_the_same_answers(robot, cc_q, cc_loaded):
    # The GIL is released inside a solve; each thread has its own (default) workspace.
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda _: slender.inverse(robot, q=cc_q, payload_kg=0.125), range(4)))
    for r in results:
        np.testing.assert_array_equal(r.tensions, cc_loaded.tensions)


def test_external_force_and_moment(robot, cc_q, cc_loaded):
    # 0.125 kg under gravity as an external force in W is the same load.
    force = 0.125 * robot.gravity_W
    r = slender.inverse(robot, q=cc_q, tool_force_W=force, tool_moment_W=[0.0, 0.0, 0.0])
    np.testing.assert_allclose(r.tensions, cc_loaded.tensions, atol=1e-6)


def test_stiffness_sweep(robot):
    sweep = slender.stiffness(robot, slender.shape(robot, "cc"), [0.0, 0.0454])
    assert sweep.ok, sweep.message
    assert sweep.status == "complete"
    assert len(sweep.points) == 2
    assert sweep.points[0].deflection == pytest.approx(0.0, abs=1e-9)
    assert sweep.points[1].deflection > 0
    assert sweep.points[1].displacement_W.shape == (3,)
    assert sweep.points[1].result.converged


def test_mixed_hold_equals_cli(robot, cli, cc_loaded):
    # Body cables on displacement, the tip cables on tension, at the C-c inverse's own values: the
    # same request as `statics forward --hold tension,s1+=displacement,... --displacements-mm --tensions-n`.
    body = [n for n in robot.cable_names if "c" not in n]
    hold = "tension," + ",".join(f"{n}=displacement" for n in body)
    # The displacements exactly as the CLI reads its mm list (each value × 1e-3), so both solve the same request.
    u = np.array([float(repr(float(v))) for v in cc_loaded.displacements * 1e3]) * 1e-3
    T = cc_loaded.tensions
    doc = cli.json("statics", "forward", "--shape", "cc", "--payload-g", "125", "--hold", hold,
                   "--displacements-mm", cable_list(cc_loaded.displacements * 1e3), "--tensions-n", cable_list(T))
    q_start = slender.joints_from_sections(robot, slender.shape(robot, "cc"))  # as --shape cc
    r = slender.forward_mixed(robot, hold, displacements=u, tensions=T, q_start=q_start, payload_kg=0.125)
    assert r.converged, r.message
    assert_same_as_cli(r, doc)
    # Every cable on displacement is the displacement-controlled solve.
    every = slender.forward_mixed(robot, "displacement", displacements=u, payload_kg=0.125)
    plain = slender.forward_displacement(robot, u, payload_kg=0.125)
    np.testing.assert_array_equal(every.joint_angles, plain.joint_angles)


def test_mixed_hold_refusals(robot, cli, cc_loaded):
    with pytest.raises(slender.InvalidArgument) as e:
        slender.forward_mixed(robot, "s1+=sideways", displacements=cc_loaded.displacements)
    assert str(e.value) == cli.error("statics", "forward", "--hold", "s1+=sideways", "--displacements-mm",
                                     cable_list(cc_loaded.displacements, 1e3))
    with pytest.raises(slender.InvalidArgument, match="needs the held values"):
        slender.forward_mixed(robot, "tension")
    # A tension hold with no tensions given: the library names the missing values.
    with pytest.raises(slender.InvalidArgument):
        slender.forward_mixed(robot, "tension,s1+=displacement", displacements=cc_loaded.displacements)


def test_friction_reversals_equal_cli(robot, cli, cc_q):
    doc = cli.json("statics", "reversal", "--shape", "cc", "--payload-g", "125")
    o = slender.Options()
    o.stability = "none"
    report = slender.friction_reversals(robot, q=cc_q, payload_kg=0.125, options=o)
    assert report.base.converged
    np.testing.assert_allclose(report.base.tensions, [c["tension_n"] for c in doc["base"]["cables"]], rtol=0, atol=TOL)
    assert len(report.cables) == len(doc["reversals"])
    for r, d in zip(report.cables, doc["reversals"]):
        assert robot.cable_names[r.cable] == d["cable"]
        assert r.status == d["status"]
        assert r.tension_after == pytest.approx(d["tension_after_n"], rel=0, abs=TOL)
        assert r.tool_displacement == pytest.approx(d["tool_displacement_m"], rel=0, abs=TOL)
        assert r.tool_rotation == pytest.approx(d["tool_rotation_rad"], rel=0, abs=TOL)
    assert report.all.cable == -1
    assert report.all.tool_displacement == pytest.approx(doc["all_reversed"]["tool_displacement_m"], rel=0, abs=TOL)
    assert robot.cable_names[report.cables[report.largest].cable] == doc["largest"]


def test_every_member_of_a_result_reads(robot, cc_loaded):
    # A solve without walls: no wall forces or contacts, no gap; the summary's counts add up.
    assert cc_loaded.wall_forces == [] and cc_loaded.wall_contacts == [] and cc_loaded.min_wall_gap == float("inf")
    s = cc_loaded.summary
    assert s.solves >= 1 and s.newton_steps >= cc_loaded.iterations > 0
    for name in ("cold_restart", "min_map_restart"):
        assert isinstance(getattr(s, name), bool)
    for name in ("continuation_steps", "friction_continuation_steps", "line_search_backtracks",
                 "levenberg_marquardt_steps", "watchdog_steps", "pseudo_time_steps", "pseudo_time_rejections"):
        assert getattr(s, name) >= 0
    assert s.final_pseudo_time >= 0 and isinstance(s.stall_reasons, list) and isinstance(s.attempts, list)
    o = slender.Options()
    for name in dir(o):
        if not name.startswith("_") and not callable(getattr(o, name)):
            setattr(o, name, getattr(o, name))  # every option reads and writes back
    o.validate()


def test_stiffness_and_reversal_members(robot, cli, cc_q):
    sweep = slender.stiffness(robot, slender.shape(robot, "cc"), [0.0, 0.0454])
    assert sweep.unloaded.converged and [p.payload_mass for p in sweep.points] == [0.0, 0.0454]
    assert sweep.points[1].max_tension == pytest.approx(sweep.points[1].result.tensions.max(), abs=1e-12)
    assert sweep.points[0].start == "unloaded"
    doc = cli.json("statics", "reversal", "--shape", "cc", "--payload-g", "125")
    o = slender.Options()
    o.stability = "none"
    report = slender.friction_reversals(robot, q=cc_q, payload_kg=0.125, options=o)
    for r, d in zip(report.cables, doc["reversals"]):
        assert r.tension_before == pytest.approx(d["tension_before_n"], abs=TOL)
        assert r.largest_disk_displacement == pytest.approx(d["largest_disk_displacement_m"], abs=TOL)
        assert r.largest_disk == d["largest_disk"]


def test_hold_equals_cli_and_keeps_its_state(robot, cli, cc_q):
    # From the inverse of the C-c shape, unloaded and pulled (the CLI's start without --state),
    # 15 g added with the motors fixed, then taken off: the holes keep some of it.
    start = slender.inverse(robot, q=cc_q)
    loaded = slender.hold(robot, start, payload_kg=15 * 1e-3)  # as the CLI reads --payload-g 15
    assert loaded.converged and loaded.summary.warm_start
    np.testing.assert_array_equal(loaded.displacements, start.displacements)
    doc = cli.json("statics", "forward", "--shape", "cc", "--friction", "stick", "--payload-g", "15")
    assert loaded.iterations == doc["iterations"]
    np.testing.assert_allclose(loaded.joint_angles, doc["joint_angles_rad"], rtol=0, atol=TOL)
    np.testing.assert_allclose(loaded.tensions, [c["tension_n"] for c in doc["cables"]], rtol=0, atol=TOL)
    state = loaded.friction_state
    assert len(state) == len(robot.cable_names)
    for cable, d in zip(state, doc["friction_state"]["cables"]):
        assert cable.rest_lengths.shape == (cable.slips.shape[0] + 1,)
        np.testing.assert_allclose(cable.rest_lengths, d["rest_lengths_m"], rtol=0, atol=TOL)
        np.testing.assert_allclose(cable.slips, d["slips_m"], rtol=0, atol=TOL)
    assert any(np.any(c.slips != 0) for c in state) and any(np.any(c.slips == 0) for c in state)
    unloaded = slender.hold(robot, loaded)
    assert unloaded.converged
    assert np.linalg.norm(unloaded.X_WT[:3, 3] - start.X_WT[:3, 3]) >= 1e-5  # it does not return
    # A cable left sliding slips nowhere of its own; a bad law refused with the CLI's words.
    mixed = slender.hold(robot, start, payload_kg=0.01, friction="stick,s1+=pull")
    assert mixed.converged and np.all(mixed.friction_state[robot.cable_names.index("s1+")].slips == 0)
    assert slender.inverse(robot, q=cc_q).friction_state == []
    with pytest.raises(slender.InvalidArgument, match="is not pull, release, none or stick"):
        slender.hold(robot, start, friction="glue")
