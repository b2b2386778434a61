"""Scenes, navigation and reach from Python equal the CLI's JSON for the same request (to 1e-12);
progress callbacks; bad scenes and planning requests refused with the CLI's message."""
import json

import numpy as np
import pytest
import yaml

import slender

from documents import assert_same_document

TOL = 1e-12
STEP_MM, TO_FEED_MM = 5, 240  # a short insertion (a second or so) whose loaded arm meets the port (no wall)


@pytest.fixture(scope="module")
def scene():
    return slender.load_scene()


@pytest.fixture(scope="module")
def planner(robot, scene):
    return slender.Planner(robot, scene, step=STEP_MM * 1e-3, final_feed=TO_FEED_MM * 1e-3)


@pytest.fixture(scope="module")
def plan(planner):
    return planner.insert()


@pytest.fixture(scope="module")
def cli_plan(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("navigate") / "plan"
    summary = cli.json("navigate", "--step-mm", str(STEP_MM), "--to-feed-mm", str(TO_FEED_MM), "--out", str(out),
                       "--quiet")
    partial = out.with_name(out.name + ".partial")
    written = out if out.exists() else partial
    with open(written / "insertion.json") as f:
        return summary, json.load(f)


def assert_close(a, b):
    np.testing.assert_allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), rtol=0, atol=TOL)


def test_scene_geometry_is_the_file_in_si(scene):
    with open(slender.default_scene_path()) as f:
        doc = yaml.safe_load(f)
    assert scene.name == doc["name"]
    assert scene.port.diameter == pytest.approx(doc["port"]["diameter_mm"] * 1e-3, rel=1e-15)
    assert scene.combustor.annulus_height == pytest.approx(doc["combustor"]["annulus_height_mm"] * 1e-3, rel=1e-15)
    assert scene.combustor.outer_radius - scene.combustor.inner_radius == pytest.approx(scene.combustor.annulus_height)
    assert scene.tool.mass == pytest.approx(doc["tool"]["mass_g"] * 1e-3, rel=1e-15)
    assert np.linalg.norm(scene.port.direction_W) == pytest.approx(1.0)
    np.testing.assert_allclose(scene.port.inner_end_W, scene.port.entry_W + scene.port.length * scene.port.direction_W)
    assert scene.port_offset > 0
    assert scene.repair_patch_offset == pytest.approx(-0.020)
    again = slender.parse_scene(open(slender.default_scene_path()).read(), "combustor.yaml")
    assert again.port.entry_W.tolist() == scene.port.entry_W.tolist()


def test_bad_scene_files(cli, tmp_path):
    missing = str(tmp_path / "no-such-scene.yaml")
    with pytest.raises(slender.ParseError) as e:
        slender.load_scene(missing)
    assert str(e.value) == cli.error("navigate", "--scene", missing)
    text = open(slender.default_scene_path()).read()
    bad = text.replace("diameter_mm: 16", "diameter_mm: -16", 1)
    assert bad != text
    path = tmp_path / "bad.yaml"
    path.write_text(bad)
    with pytest.raises(slender.ParseError) as e:
        slender.load_scene(str(path))
    assert str(e.value) == cli.error("navigate", "--scene", str(path))
    with pytest.raises(slender.ParseError):
        slender.parse_scene("port: [\n")


def test_plan_summary_equals_navigate_json(plan, cli_plan):
    summary, _ = cli_plan
    assert plan.status == summary["insertion"]["status"]
    assert plan.complete == summary["insertion"]["complete"]
    assert_same_document(plan.summary_json(), summary["insertion"])


def test_plan_steps_equal_the_written_plan(robot, plan, cli_plan):
    _, written = cli_plan
    steps = written["step_details"]
    n = len(steps)
    assert len(plan) == n and plan.feed.shape == (n,)
    assert_close(plan.feed, [s["feed_m"] for s in steps])
    assert plan.X_WB.shape == (n, 4, 4)
    assert_close(plan.X_WB[:, :3, 3], [s["X_WB"]["position_m"] for s in steps])
    assert_close(plan.X_WB[:, :3, :3], [s["X_WB"]["rotation"] for s in steps])
    assert_close(plan.joint_angles, [s["joint_angles_rad"] for s in steps])
    assert plan.configurations.shape == (n, robot.section_count, 2)
    assert_close(plan.configurations[:, :, 0], [[c["theta_rad"] for c in s["configuration"]] for s in steps])
    assert_close(plan.max_deviation, [s["max_deviation_m"] for s in steps])
    assert plan.deviation_disk.tolist() == [s["deviation_disk"] for s in steps]
    assert_close(plan.clearance, [s["clearance"]["clearance_m"] for s in steps])
    assert [c.surface for c in plan.clearances] == [s["clearance"]["surface"] for s in steps]
    assert [c.robot_part for c in plan.clearances] == [s["clearance"]["robot_part"] for s in steps]
    assert plan.shapes == [s["shape"] for s in steps]
    with_statics = [s for s in steps if "cables" in s]
    assert plan.statics_steps.tolist() == [s["step"] for s in with_statics]
    assert plan.tensions.shape == (len(with_statics), robot.cable_count)
    assert_close(plan.tensions, [[c["tension_n"] for c in s["cables"]] for s in with_statics])
    assert_close(plan.displacements, [[c["displacement_m"] for c in s["cables"]] for s in with_statics])
    assert_close(plan.statics_joint_angles, [s["statics_joint_angles_rad"] for s in with_statics])
    assert_close(plan.friction_fraction, [s["friction_fraction"] for s in with_statics])
    assert plan.friction == [[c["friction"] for c in s["cables"]] for s in with_statics]
    assert_same_document(plan.to_json(), written)


def test_plan_geometry_helpers(robot, planner, plan):
    # The planner's frames at a step's feed and joints are the plan's, and its checker gives the step's clearance.
    k = len(plan) - 1
    X_WD = planner.disk_frames(plan.feed[k], plan.joint_angles[k])
    assert X_WD.shape == (robot.disk_count, 4, 4)
    np.testing.assert_allclose(X_WD[0], plan.X_WB[k], atol=1e-12)
    assert planner.clearance(X_WD).distance == pytest.approx(plan.clearance[k], abs=1e-12)
    np.testing.assert_allclose(planner.X_WB(plan.feed[k]), plan.X_WB[k], atol=1e-12)
    assert planner.path_length > planner.full_feed > plan.feed[-1] - 1e-12
    assert planner.robot.cable_names == robot.cable_names
    np.testing.assert_allclose(planner.path_point(0.0), planner.X_WB(0.0)[:3, 3], atol=1e-9)
    with pytest.raises(slender.InvalidArgument, match="X_WD: expected"):
        planner.clearance(np.zeros((3, 4, 4)))


def test_progress_callback_and_its_exception(robot, scene):
    calls = []
    p = slender.Planner(robot, scene, step=0.01, final_feed=0.05, with_statics=False,
                        progress=lambda step, count: calls.append((step, count)))
    plan = p.insert()
    assert plan.status == "complete" and len(plan) == 6
    assert calls and calls[-1][1] == 6 and all(c == 6 for _, c in calls)

    def boom(step, count):
        raise RuntimeError(f"stop at {step}")

    with pytest.raises(RuntimeError, match="stop at"):
        slender.Planner(robot, scene, step=0.01, final_feed=0.05, with_statics=False, progress=boom).insert()


def test_retraction_reverses_the_shapes(robot, scene):
    p = slender.Planner(robot, scene, step=0.01, final_feed=0.05, with_statics=False)
    plan = p.insert()
    back = p.retract(plan)
    assert back.retraction and len(back) == len(plan)
    np.testing.assert_allclose(back.feed, plan.feed[::-1])


def test_bad_planning_requests(robot, scene, cli):
    with pytest.raises(slender.InvalidArgument) as e:
        slender.Planner(robot, scene, final_feed=0.9)
    assert "beyond the full insertion" in str(e.value)
    assert "beyond the full insertion" in cli.error("navigate", "--to-feed-mm", "900")
    with pytest.raises(slender.InvalidArgument, match=r"step: 1e-06 is out of range"):
        slender.Planner(robot, scene, step=1e-6)
    with pytest.raises(slender.InvalidArgument, match="follow: 'sideways'"):
        slender.Planner(robot, scene, follow="sideways")
    with pytest.raises(slender.InvalidArgument, match="needs the statics"):
        slender.Planner(robot, scene, with_statics=False, port_contact=True)
    with pytest.raises(slender.InvalidArgument, match="port_wall: 'soft' is not one of penalty, rim"):
        slender.Planner(robot, scene, port_contact=True, port_wall="soft")
    with pytest.raises(slender.InvalidArgument, match="'rim' needs port_contact"):
        slender.Planner(robot, scene, port_wall="rim")
    with pytest.raises(slender.InvalidArgument, match="payload_kg: -1 is out of range"):
        slender.Planner(robot, scene, payload_kg=-1.0)
    with pytest.raises(slender.InvalidArgument, match="waypoints_W: expected an array of shape"):
        slender.Planner(robot, scene, waypoints_W=np.zeros((4, 2)))


def test_reach_equals_cli(robot, scene, cli):
    doc = cli.json("reach")
    p = slender.Planner(robot, scene, with_statics=False)  # as `slender reach`: the work site's shapes only
    site = p.work_site()
    r = p.reach(site=site)
    assert r.status == doc["status"]
    assert_same_document(r.to_json(), doc)
    assert r.X_WT.shape == (4, 4) and r.configuration.shape == (robot.section_count, 2)
    assert site.feed == pytest.approx(p.full_feed, abs=1e-9)


def test_liner_target_refusal(robot, scene, cli):
    p = slender.Planner(robot, scene, with_statics=False)
    with pytest.raises(slender.InvalidArgument) as e:
        p.liner_target([0.0, 0.0, 0.0])
    theirs = cli.error("reach", "--target-mm", "0,0,0")
    assert str(e.value).split(": ", 1)[1] == theirs.split(": ", 1)[1]
    with pytest.raises(slender.InvalidArgument, match="patch_offset"):
        p.reach(patch_offset=10.0)


def test_plan_summary_members_equal_the_json(plan, cli_plan):
    summary, _ = cli_plan
    doc = summary["insertion"]
    s = plan.summary
    assert plan.check_message == doc["message"] and not plan.complete
    assert s.feed_travel == pytest.approx(doc["feed_travel_m"], abs=TOL)
    assert s.worst_deviation == pytest.approx(doc["worst_deviation"]["deviation_m"], abs=TOL)
    assert (s.worst_deviation_step, s.worst_deviation_disk, s.worst_deviation_section + 1) == (
        doc["worst_deviation"]["step"], doc["worst_deviation"]["disk"], doc["worst_deviation"]["section"])
    assert s.least_clearance == pytest.approx(doc["least_clearance"]["clearance_m"], abs=TOL)
    assert s.least_clearance_step == doc["least_clearance"]["step"]
    assert s.least_clearance_where.surface == doc["least_clearance"]["surface"]
    assert s.least_clearance_where.section + 1 == doc["least_clearance"]["section"]
    assert s.least_clearance_where.disk == doc["least_clearance"]["disk"]
    assert isinstance(s.least_clearance_where.is_backbone, bool)
    loaded = doc["least_loaded_clearance"]
    assert s.least_loaded_clearance == pytest.approx(loaded["clearance_m"], abs=TOL)
    assert s.least_loaded_clearance == pytest.approx(plan.loaded_clearance.min(), abs=TOL)
    assert s.least_loaded_clearance_step == loaded["step"]
    assert s.least_loaded_clearance_where.robot_part == loaded["robot_part"]
    assert s.loaded_collision_steps == loaded["steps_below_zero"] == int((plan.loaded_clearance < 0).sum())
    assert s.worst_loaded_deviation == pytest.approx(loaded["worst_deviation"]["deviation_m"], abs=TOL)
    assert s.worst_loaded_deviation_step == loaded["worst_deviation"]["step"]
    assert [(p.stage, p.cable, p.step) for p in s.peaks] == [
        (p["stage"], p["cable"], p["step"]) for p in doc["peak_tensions"]]
    for p, d in zip(s.peaks, doc["peak_tensions"]):
        assert p.tension == pytest.approx(d["tension_n"], abs=TOL) and p.rated_load == d["rated_load_n"]
    assert max(p.tension for p in s.peaks) == pytest.approx(plan.tensions.max(), abs=TOL)
    assert s.sticking_steps == doc["sticking"]["steps"]
    assert s.least_friction_fraction == pytest.approx(doc["sticking"]["least_friction_fraction"], abs=TOL)
    assert s.below_pretension_steps == doc["below_pretension"]["steps"]
    if s.below_pretension_steps:
        assert s.least_tension_cable == doc["below_pretension"]["cable"]
        assert s.least_tension == pytest.approx(doc["below_pretension"]["least_tension_n"], abs=TOL)
    # No port wall in this plan's statics: nothing pushed.
    assert "port_wall" not in doc and s.wall_steps == 0 and s.peak_wall_force == 0 and s.peak_wall_force_step == 0
    assert not plan.wall_force.any()
    assert plan.has_statics == [True] * len(plan)


def test_scene_members(scene):
    with open(slender.default_scene_path()) as f:
        doc = yaml.safe_load(f)
    c = scene.combustor
    np.testing.assert_array_equal(c.axis_point_W, np.array(doc["combustor"]["engine_axis"]["point_mm"]) * 1e-3)
    np.testing.assert_array_equal(c.axis_direction_W, doc["combustor"]["engine_axis"]["direction"])
    assert c.midline_radius == pytest.approx(doc["combustor"]["midline_radius_mm"] * 1e-3, rel=1e-15)
    assert c.axial_depth == pytest.approx(doc["combustor"]["axial_depth_mm"] * 1e-3, rel=1e-15)
    assert scene.feed.tube_diameter == pytest.approx(doc["feed"]["tube_diameter_mm"] * 1e-3, rel=1e-15)
    assert scene.feed.travel == pytest.approx(doc["feed"]["travel_mm"] * 1e-3, rel=1e-15)
    assert scene.tool.nozzle_offset == pytest.approx(doc["tool"]["nozzle_offset_mm"] * 1e-3, rel=1e-15)
    assert scene.tool.stand_off == pytest.approx(doc["tool"]["stand_off_mm"] * 1e-3, rel=1e-15)
    for key in ("offset", "start", "ramp"):
        assert getattr(scene.c_path, key) == pytest.approx(doc["c_path"][f"{key}_mm"] * 1e-3, rel=1e-15)
    assert scene.obstacles == []


def test_obstacles_of_a_scene_file():
    text = open(slender.default_scene_path()).read().replace(
        "obstacles: []",
        "obstacles:\n  - {name: probe, cylinder: {from_mm: [0, 0, 500], to_mm: [10, 0, 500], radius_mm: 3}}")
    scene = slender.parse_scene(text, "with-obstacle.yaml")
    (o,) = scene.obstacles
    assert (o.name, o.kind) == ("probe", "cylinder")
    np.testing.assert_allclose(o.point_W, [0, 0, 0.5]) and np.testing.assert_allclose(o.point2_W, [0.01, 0, 0.5])
    assert o.radius == pytest.approx(0.003)
    assert o.normal_W.shape == (3,) and o.half_extents.shape == (3,) and o.R_WB.shape == (3, 3)


def test_reach_members_and_the_patch(robot, scene, cli):
    doc = cli.json("reach")
    p = slender.Planner(robot, scene, with_statics=False)
    site = p.work_site()
    r = p.reach(site=site)
    assert (r.reached, r.held, r.clear, r.success) == (doc["reached"], doc["held"], doc["clear"], doc["success"])
    assert r.position_error == pytest.approx(doc["position_error_m"], abs=TOL)
    assert r.angle_error == pytest.approx(doc["angle_error_rad"], abs=TOL)
    assert r.statics_offset == pytest.approx(doc["statics_offset_m"], abs=TOL)
    np.testing.assert_allclose(r.p_nozzle_W, doc["nozzle_m"], rtol=0, atol=TOL)
    assert r.peak_tension == pytest.approx(doc["peak_tension_n"], abs=TOL) and r.peak_cable == doc["peak_cable"]
    assert (r.starts, r.statics_solves) == (doc["starts"], doc["statics_solves"])
    assert r.has_statics and r.statics.converged and r.iterations > 0
    assert r.peak_tension == pytest.approx(r.statics.tensions.max(), abs=TOL)
    assert np.linalg.norm(site.heading_W) == pytest.approx(1.0)
    # The patch's grid: its targets on the outer liner, their normals into the annulus.
    targets = p.patch_targets(site, size=0.02, points=2)
    assert len(targets) == 4
    for t in targets:
        radius = np.hypot(t.point_W[1], t.point_W[2])
        assert radius == pytest.approx(scene.combustor.outer_radius, abs=1e-9)
        assert np.dot(t.normal_W, t.point_W - [t.point_W[0], 0, 0]) < 0
    patch = p.map_patch(site, size=0.02, points=2)
    assert patch.size == 0.02 and patch.offset == scene.repair_patch_offset
    assert [(q.axial, q.circumferential) for q in patch.points] == [(-0.01, -0.01), (-0.01, 0.01), (0.01, -0.01), (0.01, 0.01)]
    np.testing.assert_allclose([q.target.point_W for q in patch.points], [t.point_W for t in targets], atol=1e-12)
    assert patch.reachable == sum(q.result.success for q in patch.points)
    assert_same_document(patch.to_json(), cli.json("reach", "--patch", "--patch-size-mm", "20", "--patch-points", "2"))


def test_plans_in_threads_and_patch_progress(robot, scene):
    # The GIL is released while a plan runs: two planners in two threads give the serial answers.
    import concurrent.futures
    planners = [slender.Planner(robot, scene, step=0.01, final_feed=0.1) for _ in range(2)]
    serial = planners[0].insert()
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        plans = list(pool.map(lambda p: p.insert(), planners))
    for p in plans:
        np.testing.assert_array_equal(p.tensions, serial.tensions)
        np.testing.assert_array_equal(p.joint_angles, serial.joint_angles)


def test_a_path_of_waypoints_equals_navigate_path_csv(robot, scene, cli, tmp_path):
    # The scene's own path as waypoints: its start, then every 5 mm from the end of its straight
    # piece down the port (along which the feed runs).
    planner = slender.Planner(robot, scene, with_statics=False)
    sampled = np.array([planner.path_point(s) for s in np.arange(0.0, planner.path_length, 0.005)])
    axis = (sampled[1] - sampled[0]) / np.linalg.norm(sampled[1] - sampled[0])
    off_axis = np.linalg.norm(np.cross(sampled - sampled[0], axis), axis=1) > 1e-9
    turn = int(np.argmax(off_axis)) - 1
    points = np.vstack([sampled[:1], sampled[turn:]])

    def write(name, rows):
        path = tmp_path / name
        path.write_text("x_mm,y_mm,z_mm\n" + "".join(f"{x!r},{y!r},{z!r}\n" for x, y, z in rows * 1e3))
        return str(path)

    csv = write("path.csv", points)
    from_csv = slender.Planner(robot, scene, path_csv=csv, step=0.005, with_statics=False)
    doc = cli.json("navigate", "--path-csv", csv, "--step-mm", "5", "--no-statics", "--quiet")
    plan = from_csv.insert()
    assert_same_document(plan.summary_json(), doc["insertion"])
    from_points = slender.Planner(robot, scene, waypoints_W=np.loadtxt(csv, delimiter=",", skiprows=1) * 1e-3,
                                  step=0.005, with_statics=False)
    np.testing.assert_allclose(from_points.insert().joint_angles, plan.joint_angles, atol=1e-9)
    with pytest.raises(slender.InvalidArgument, match="not both"):
        slender.Planner(robot, scene, path_csv=csv, waypoints_W=points)
    short = write("short.csv", sampled[:21])  # 100 mm down the port
    with pytest.raises(slender.InvalidArgument) as e:
        slender.Planner(robot, scene, path_csv=short)
    assert str(e.value) == cli.error("navigate", "--path-csv", short)
