"""Every bad input the CLI refuses is an exception from Python, with the CLI's message (the
argument's name in place of the flag's)."""
import math
import re

import numpy as np
import pytest

import slender


def test_exception_hierarchy():
    assert issubclass(slender.ParseError, slender.Error)
    assert issubclass(slender.InvalidArgument, slender.Error)
    assert issubclass(slender.Error, ValueError)


def test_missing_robot_file(cli, tmp_path):
    path = str(tmp_path / "no-such-robot.yaml")
    with pytest.raises(slender.ParseError) as e:
        slender.load_robot(path)
    assert str(e.value) == cli.error("fk", "--robot", path)


def test_malformed_robot_file(cli, tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("name: broken\nsections: [\n")
    with pytest.raises(slender.ParseError) as e:
        slender.load_robot(str(path))
    assert str(e.value) == cli.error("fk", "--robot", str(path))
    assert "broken.yaml" in str(e.value)


def test_robot_file_with_a_bad_value(cli, tmp_path):
    text = open(slender.default_robot_path()).read()
    bad = re.sub(r"(length_mm:\s*)[0-9.]+", r"\g<1>-3", text, count=1)
    assert bad != text
    path = tmp_path / "bad-value.yaml"
    path.write_text(bad)
    with pytest.raises(slender.ParseError) as e:
        slender.load_robot(str(path))
    assert str(e.value) == cli.error("fk", "--robot", str(path))
    with pytest.raises(slender.ParseError) as from_text:
        slender.parse_robot(bad, str(path))
    assert str(from_text.value) == str(e.value)


def test_wrong_q_length(robot, cli):
    with pytest.raises(slender.InvalidArgument) as e:
        slender.forward(robot, [0.1, 0.2, 0.3])
    assert str(e.value) == cli.error("fk", "--joints-deg", "1,2,3").replace("--joints-deg", "q")
    for call in (slender.cable_length_changes, slender.cable_jacobian, slender.sections_from_joints):
        with pytest.raises(slender.InvalidArgument, match="q: expected"):
            call(robot, np.zeros(3))


def test_nan_in_q(robot, cli):
    q = np.zeros(robot.coordinate_count)
    q[4] = math.nan
    with pytest.raises(slender.InvalidArgument) as e:
        slender.forward(robot, q)
    degrees = ["0"] * robot.coordinate_count
    degrees[4] = "nan"
    assert str(e.value) == cli.error("fk", "--joints-deg", ",".join(degrees)).replace("--joints-deg", "q")
    q[4] = math.inf
    with pytest.raises(slender.InvalidArgument, match="item 5 'inf' is not a number"):
        slender.cable_length_changes(robot, q)


def test_q_beyond_an_interlock(robot, cli):
    q = np.zeros(robot.coordinate_count)
    q[0] = robot.joint_limits[0, 1] + 0.1
    with pytest.raises(slender.InvalidArgument) as e:
        slender.forward(robot, q)
    assert str(e.value) == cli.error("fk", "--joints-deg", ",".join(repr(v) for v in np.degrees(q)))


def test_negative_payload(robot, cli):
    with pytest.raises(slender.InvalidArgument) as e:
        slender.inverse(robot, payload_kg=-1.0)
    cli_message = cli.error("statics", "inverse", "--payload-g", "-1")
    assert str(e.value) == cli_message.replace("--payload-g", "payload_kg").replace("[g]", "[kg]")
    with pytest.raises(slender.InvalidArgument, match="payload_kg: nan is not a finite number"):
        slender.inverse(robot, payload_kg=math.nan)


def test_bad_friction(robot, cli):
    with pytest.raises(slender.InvalidArgument) as e:
        slender.inverse(robot, friction="sideways")
    assert str(e.value) == cli.error("statics", "inverse", "--friction", "sideways")


def test_bad_tensions_and_displacements(robot, cli):
    with pytest.raises(slender.InvalidArgument, match="expected 29 tensions, got 2"):
        slender.forward_tension(robot, [1.0, 2.0])
    tensions = np.full(robot.cable_count, 1.0)
    tensions[3] = -1.0
    with pytest.raises(slender.InvalidArgument):
        slender.forward_tension(robot, tensions)
    with pytest.raises(slender.InvalidArgument, match="expected 29 displacements, got 1"):
        slender.forward_displacement(robot, [0.0])
    with pytest.raises(slender.InvalidArgument, match="q_start: expected"):
        slender.forward_displacement(robot, np.zeros(robot.cable_count), q_start=[0.0])


def test_bad_configuration_arguments(robot):
    with pytest.raises(slender.InvalidArgument, match=r"sections: expected an array of shape \(13, 2\)"):
        slender.joints_from_sections(robot, np.zeros((3, 2)))
    bad = slender.shape(robot, "cc")
    bad[2, 0] = math.nan
    with pytest.raises(slender.InvalidArgument, match="section 3 is not a finite number"):
        slender.inverse(robot, bad)
    with pytest.raises(slender.InvalidArgument, match="not both"):
        slender.inverse(robot, bad, q=np.zeros(robot.coordinate_count))
    with pytest.raises(slender.InvalidArgument, match="straight or cc"):
        slender.shape(robot, "s-bend")
    with pytest.raises(slender.InvalidArgument):
        slender.shape(robot, "cc", cc_radius=-1.0)
    with pytest.raises(TypeError):
        slender.inverse(robot, tool_force_W=[1.0, 2.0])
