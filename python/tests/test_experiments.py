"""The validation experiments and the fits from Python: the friction data and fit as numpy arrays,
and each experiment's report equal to the CLI's JSON for the same request (numbers to 1e-12)."""
import os

import numpy as np
import pytest

import slender

from documents import assert_same_document

DATA = os.path.join(slender.data_directory(), "data")
FRICTION = os.path.join(DATA, "friction-test-i-synthetic.csv")


def without_plots(doc):
    return {k: v for k, v in doc.items() if k != "plots"}


def test_friction_data_and_fit_equal_cli(cli, tmp_path):
    doc = cli.json("experiment", "friction", "--data", FRICTION, "--out", str(tmp_path))
    data = slender.load_friction_data(FRICTION)
    assert data.cable_angle.shape == data.weight_force.shape == data.load_cell_force.shape == (doc["sample_count"],)
    assert data.comments == doc["data_comments"]
    fit = slender.fit_friction(data.cable_angle, data.weight_force, data.load_cell_force, rows=data.rows,
                               source=data.source)
    assert len(fit.angles) == len(doc["angles"])
    for a, d in zip(fit.angles, doc["angles"]):
        assert a.cable_angle == pytest.approx(d["cable_angle_rad"], rel=0, abs=1e-12)
        assert a.mu == pytest.approx(d["mu"], rel=0, abs=1e-12)
        assert a.mu_standard_error == pytest.approx(d["mu_standard_error"], rel=0, abs=1e-12)
        assert a.rows == d["rows"]
        np.testing.assert_allclose(a.residuals, d["residuals_n"], rtol=0, atol=1e-12)
    q = doc["quadratic"]
    np.testing.assert_allclose(fit.coefficients, q["psi_rad"]["coefficients"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(fit.standard_errors, q["psi_rad"]["standard_errors"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(fit.covariance, q["psi_rad"]["covariance"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(fit.coefficients_per_degree, q["psi_deg"]["coefficients"], rtol=0, atol=1e-12)
    assert fit.chi_square == pytest.approx(q["chi_square"], rel=1e-12)
    assert fit.is_exact_fit == q["is_exact_fit"]
    c0, c1, c2 = fit.coefficients
    assert fit.mu(0.3) == pytest.approx(c0 + c1 * 0.3 + c2 * 0.09, rel=1e-14)
    # The whole experiment as the CLI runs it: the same document.
    report = slender.experiment_friction(FRICTION, out_dir=str(tmp_path))
    assert report.ok and report.name == "friction"
    assert report.status == "complete"  # `ok` is read from it
    assert_same_document(without_plots(report.json), without_plots(doc))
    assert report.text == cli.run("experiment", "friction", "--data", FRICTION, "--out", str(tmp_path)).stdout
    assert {name for name, _ in report.plots} == {"friction.svg", "friction-forces.svg"}
    written = report.write_plots(str(tmp_path))
    assert all(os.path.getsize(f) > 1000 for f in written) and len(report.json["plots"]) == 2


def test_friction_fit_refusals(cli, tmp_path):
    data = slender.load_friction_data(FRICTION)
    angles = data.cable_angle.copy()
    angles[3] = 4.0  # beyond π
    with pytest.raises(slender.InvalidArgument) as e:
        slender.fit_friction(angles, data.weight_force, data.load_cell_force, rows=data.rows, source=data.source)
    bad = tmp_path / "bad.csv"
    lines = open(FRICTION).read().splitlines()
    row = data.rows[3]  # its line in the file: the same sample made bad in the file
    cells = lines[row - 1].split(",")
    cells[0] = str(np.degrees(4.0))
    lines[row - 1] = ",".join(cells)
    bad.write_text("\n".join(lines) + "\n")
    theirs = cli.error("experiment", "friction", "--data", str(bad), "--out", str(tmp_path))
    assert str(e.value).replace(data.source, str(bad)) == theirs
    with pytest.raises(slender.InvalidArgument, match="one entry per sample"):
        slender.fit_friction(data.cable_angle[:3], data.weight_force, data.load_cell_force)
    missing = str(tmp_path / "none.csv")
    with pytest.raises(slender.ParseError) as e:
        slender.load_friction_data(missing)
    assert str(e.value) == cli.error("experiment", "friction", "--data", missing, "--out", str(tmp_path))


@pytest.mark.parametrize("name, measured, ours", [
    ("section", "section-test-ii-synthetic.csv", lambda m, d: slender.experiment_section(m, out_dir=d)),
    ("cc", "cc-test-iii-synthetic.csv", lambda m, d: slender.experiment_cc(m, out_dir=d)),
    ("stiffness", "stiffness-test-iv-synthetic.csv", lambda m, d: slender.experiment_stiffness(m, out_dir=d)),
])
def test_experiment_equals_cli(cli, tmp_path, name, measured, ours):
    path = os.path.join(DATA, measured)
    doc = cli.json("experiment", name, "--measured", path, "--out", str(tmp_path))
    report = ours(path, str(tmp_path))
    assert report.ok, report.message
    assert report.name == name
    assert_same_document(without_plots(report.json), without_plots(doc))
    assert report.plots


def test_stiffness_payloads_in_kg(cli, tmp_path):
    doc = cli.json("experiment", "stiffness", "--payloads-g", "0,90.8", "--out", str(tmp_path))
    report = slender.experiment_stiffness(payloads_kg=[0.0, 0.0908], out_dir=str(tmp_path))
    assert_same_document(without_plots(report.json), without_plots(doc))
    with pytest.raises(slender.InvalidArgument, match="payloads_kg: -1 is out of range"):
        slender.experiment_stiffness(payloads_kg=[-1.0])


def test_rig_as_the_cli_takes_it(cli, tmp_path):
    # --rig horizontal: the bending plane horizontal, gravity across it (issue 16).
    doc = cli.json("experiment", "stiffness", "--rig", "horizontal", "--payloads-g", "0,90.8", "--out", str(tmp_path))
    report = slender.experiment_stiffness(payloads_kg=[0.0, 0.0908], rig="horizontal", out_dir=str(tmp_path))
    assert report.json["rig"] == "horizontal"
    assert_same_document(without_plots(report.json), without_plots(doc))
    with pytest.raises(slender.InvalidArgument, match="'sideways' is not a rig"):
        slender.experiment_section(rig="sideways")


def test_parameter_fit_equals_cli(cli):
    files = [os.path.join(DATA, "section-test-ii-synthetic.csv")]
    doc = cli.json("fit", "--measured", ",".join(files), "--params", "cable_EA")
    report = slender.fit(files, params="cable_EA")
    assert report.name == "fit" and report.ok == doc["ok"]
    assert_same_document(report.json, doc)
    with pytest.raises(slender.InvalidArgument) as e:
        slender.fit(files, params="colour")
    assert str(e.value) == cli.error("fit", "--measured", ",".join(files), "--params", "colour")


def test_radius_refusals(cli):
    files = [os.path.join(DATA, "section-test-ii-synthetic.csv")]
    with pytest.raises(slender.InvalidArgument) as e:
        slender.fit(files, radius=float("inf"))
    theirs = cli.error("fit", "--measured", files[0], "--radius-mm", "inf")
    assert str(e.value) == theirs.replace("--radius-mm", "radius").replace("[mm]", "[m]")
    for call in (slender.experiment_cc, slender.experiment_stiffness):
        with pytest.raises(slender.InvalidArgument, match=r"radius: -1 is out of range \(must be > 0\) \[m\]"):
            call(radius=-1.0)


def test_report_and_fit_members(cli, tmp_path):
    report = slender.experiment_friction(FRICTION, out_dir=str(tmp_path))
    assert report.title.startswith("Test i") and "μ(ψ)" in report.headline and report.written == []
    data = slender.load_friction_data(FRICTION)
    fit = slender.fit_friction(data.cable_angle, data.weight_force, data.load_cell_force)
    for a in fit.angles:
        # F_f = F − W and F_N = (F + W)·sin(θ/2) per sample, the line through them μ.
        np.testing.assert_allclose(np.array(a.friction_forces) - a.mu * np.array(a.normal_forces), a.residuals,
                                   atol=1e-12)
    mus = np.array([a.mu for a in fit.angles])
    np.testing.assert_allclose(mus - [fit.mu(a.cable_angle) for a in fit.angles], fit.quadratic_residuals,
                               atol=1e-12)
    assert report.json["quadratic"]["residuals"] == pytest.approx(fit.quadratic_residuals, abs=1e-12)


def test_friction_experiment_writes_the_fitted_robot(cli, tmp_path):
    out = tmp_path / "fitted.yaml"
    report = slender.experiment_friction(FRICTION, write_robot=str(out), out_dir=str(tmp_path))
    assert report.ok and any(str(out) in w for w in report.written)
    fitted = slender.load_robot(str(out))  # loads back: a valid robot file
    assert fitted.cable_names == slender.load_robot().cable_names
