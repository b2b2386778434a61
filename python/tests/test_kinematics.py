"""Kinematics from Python equal the CLI's JSON for the same request (to 1e-12), and the
configuration helpers behave as the CLI's flags."""
import numpy as np
import pytest

import slender

TOL = 1e-12


def frame_of(entry):
    """A transform as the CLI's JSON writes it (position_m, rotation rows) as a 4 × 4 matrix."""
    X = np.eye(4)
    X[:3, :3] = np.array(entry["rotation"])
    X[:3, 3] = entry["position_m"]
    return X


# The CLI requests and the same configuration from Python.
def configurations(robot):
    yield ("--shape", "straight"), np.zeros(robot.coordinate_count)
    yield ("--shape", "cc"), slender.joints_from_sections(robot, slender.shape(robot, "cc"))
    yield ("--shape", "cc", "--cc-radius-mm", "400"), slender.joints_from_sections(robot, slender.shape(robot, "cc", 0.4))
    rng = np.random.default_rng(7)
    lower, upper = robot.joint_limits.T
    q = rng.uniform(0.8 * lower, 0.8 * upper)
    # repr() of a float reads back to the same double; degrees back to rad as the CLI does it.
    yield ("--joints-deg", ",".join(repr(v) for v in np.degrees(q))), np.radians(np.degrees(q))


def test_robot_properties_equal_cli_robot_show(robot, cli):
    doc = cli.json("robot", "show")
    assert robot.name == doc["name"]
    assert robot.dof == doc["dof"] == 16
    assert robot.coordinate_count == doc["coordinate_count"]
    assert robot.total_length == doc["total_length_m"]
    assert robot.tool_mass == doc["tool_mass_kg"]
    np.testing.assert_array_equal(robot.gravity_W, doc["gravity_W_m_s2"])
    assert robot.cable_names == [c["name"] for c in doc["cables"]]
    assert robot.cable_count == len(robot.cable_names) == 29
    assert robot.section_count == len(robot.section_names) == 13
    assert robot.section_dofs == [s["dof"] for s in doc["sections"]]
    limits = np.array([[j["lower_rad"], j["upper_rad"]] for j in doc["joints"] for _ in range(j["dof"])])
    np.testing.assert_array_equal(robot.joint_limits, limits)
    np.testing.assert_allclose(robot.X_WB, frame_of(doc["X_WB"]), rtol=0, atol=TOL)
    np.testing.assert_allclose(robot.X_LT, frame_of(doc["X_LT"]), rtol=0, atol=TOL)
    assert robot.disk_count == robot.joint_count + 1
    assert robot.outer_diameter > 0
    assert robot.name in repr(robot)
    assert robot.path == slender.default_robot_path()
    assert slender.load_robot(slender.default_robot_path()).name == robot.name
    assert slender.parse_robot(open(robot.path).read()).name == robot.name
    assert slender.data_directory()


def test_forward_equals_cli_fk(robot, cli):
    for args, q in configurations(robot):
        doc = cli.json("fk", *args)
        kin = slender.forward(robot, q)
        np.testing.assert_allclose(kin.joint_angles, doc["joint_angles_rad"], rtol=0, atol=TOL)
        assert kin.X_WD.shape == (robot.disk_count, 4, 4)
        assert kin.X_WT.shape == (4, 4)
        assert kin.J_T_q is None
        assert len(doc["X_WD"]) == robot.disk_count
        for i, entry in enumerate(doc["X_WD"]):
            np.testing.assert_allclose(kin.X_WD[i], frame_of(entry), rtol=0, atol=TOL)
        np.testing.assert_allclose(kin.X_WT, frame_of(doc["X_WT"]), rtol=0, atol=TOL)


def test_cable_length_changes_equal_cli_cables(robot, cli):
    for args, q in configurations(robot):
        doc = cli.json("cables", *args)
        dL = slender.cable_length_changes(robot, q)
        assert dL.shape == (robot.cable_count,)
        assert [c["name"] for c in doc["cables"]] == robot.cable_names
        np.testing.assert_allclose(dL, [c["length_change_m"] for c in doc["cables"]], rtol=0, atol=TOL)


def test_jacobians_match_finite_differences(robot):
    q = slender.joints_from_sections(robot, slender.shape(robot, "cc"))
    kin = slender.forward(robot, q, with_jacobian=True)
    assert kin.J_T_q.shape == (6, robot.coordinate_count)
    J_L_q = slender.cable_jacobian(robot, q)
    assert J_L_q.shape == (robot.cable_count, robot.coordinate_count)
    # Central differences on a few coordinates away from the interlocks.
    h = 1e-6
    for c in (0, robot.coordinate_count // 2, robot.coordinate_count - 1):
        dq = np.zeros_like(q)
        dq[c] = h
        qp, qm = q + dq, q - dq
        if np.any(qp > robot.joint_limits[:, 1]) or np.any(qm < robot.joint_limits[:, 0]):
            continue
        dp = (slender.forward(robot, qp).X_WT[:3, 3] - slender.forward(robot, qm).X_WT[:3, 3]) / (2 * h)
        np.testing.assert_allclose(kin.J_T_q[:3, c], dp, atol=1e-7)
        dL = (slender.cable_length_changes(robot, qp) - slender.cable_length_changes(robot, qm)) / (2 * h)
        np.testing.assert_allclose(J_L_q[:, c], dL, atol=1e-8)


def test_sections_round_trip(robot):
    cc = slender.shape(robot, "cc")
    assert cc.shape == (robot.section_count, 2)
    assert cc[0, 0] == pytest.approx(np.pi / 2)
    np.testing.assert_array_equal(slender.shape(robot, "straight"), np.zeros((robot.section_count, 2)))
    q = slender.joints_from_sections(robot, cc)
    assert q.shape == (robot.coordinate_count,)
    back = slender.sections_from_joints(robot, q)
    np.testing.assert_allclose(back[:, 0], cc[:, 0], atol=1e-12)
    x = slender.configuration_numbers(robot, cc)
    assert x.shape == (robot.dof,)
    # A list of lists is taken as well as an array.
    np.testing.assert_array_equal(slender.joints_from_sections(robot, cc.tolist()), q)


def test_clamp_keeps_joints_within_their_interlocks(robot):
    far = slender.shape(robot, "cc")
    far[1, 0] = -3.0
    with pytest.raises(slender.InvalidArgument, match="interlock"):
        slender.joints_from_sections(robot, far)
    q = slender.joints_from_sections(robot, far, clamp=True)
    assert np.all(q <= robot.joint_limits[:, 1] + 1e-12) and np.all(q >= robot.joint_limits[:, 0] - 1e-12)


def test_a_continuous_robot_names_its_twist_coordinates(cli):
    """The TDCR's joints have three coordinates each (bend_x, bend_y, twist); the CLI's JSON names
    them in the same order, and a twist turns the tool about the straight backbone's axis."""
    import pathlib
    path = str(pathlib.Path(__file__).resolve().parents[2] / "robots" / "tdcr-two-segment.yaml")
    tdcr = slender.load_robot(path)
    assert tdcr.coordinate_count == 60
    assert tdcr.coordinate_names[:3] == ["s1j1.bend_x", "s1j1.bend_y", "s1j1.twist"]
    assert cli.json("robot", "show", "--robot", path)["joint_coordinates"] == tdcr.coordinate_names
    lower, upper = tdcr.joint_limits[2]
    assert np.isinf(lower) and np.isinf(upper)
    q = np.zeros(60)
    q[2::3] = 0.01
    X = slender.forward(tdcr, q).X_WT
    assert abs(np.arctan2(X[1, 0], X[0, 0]) - 0.2) < 1e-12
    with pytest.raises(ValueError, match="3 per continuous joint: bend_x, bend_y, twist"):
        slender.forward(tdcr, np.zeros(40))
