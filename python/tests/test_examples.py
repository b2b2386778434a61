"""The examples of python/examples run with small sample counts and write what they say; the
tolerance study gives the same result on a 2-worker LocalCluster as on a 1-worker one."""
import json
import os
import pathlib
import subprocess
import sys

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"


def run(name, *args):
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *args], capture_output=True, text=True,
                          env=dict(os.environ), check=False, timeout=120)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_cc_shape_writes_its_plot(tmp_path):
    out = tmp_path / "cc.png"
    assert "converged" in run("cc_shape.py", "--out", str(out))
    assert out.stat().st_size > 10_000


def test_friction_fit_from_the_test_i_file(tmp_path):
    out = tmp_path / "friction.png"
    stdout = run("friction_fit.py", "--out", str(out))
    assert "75 samples at 5 cable angles" in stdout
    assert "c0 = 0.124102" in stdout  # the robot file's fitted law (robots/aeroengine-16dof.yaml)
    assert out.stat().st_size > 10_000


def test_reach_set_at_full_insertion(tmp_path):
    out = tmp_path / "reach.png"
    stdout = run("reach_set.py", "--samples", "300", "--step-mm", "5", "--out", str(out))
    assert "work site: feed 769.0 mm" in stdout
    clear = int(stdout.split(" clear of the scene")[0].rsplit(" ", 1)[1])
    assert 0 < clear < 300  # some poses clear of the liners, not all
    assert out.stat().st_size > 10_000


@pytest.fixture(scope="module")
def one_worker(tmp_path_factory):
    out = tmp_path_factory.mktemp("study") / "one.json"
    run("tolerance_study.py", "--samples", "6", "--seed", "7", "--workers", "1", "--out", str(out))
    return json.loads(out.read_text())


def test_tolerance_study_is_the_same_on_two_workers(tmp_path, one_worker):
    out = tmp_path / "two.json"
    plot = tmp_path / "study.png"
    stdout = run("tolerance_study.py", "--samples", "6", "--seed", "7", "--workers", "2", "--out", str(out),
                 "--plot", str(plot))
    two = json.loads(out.read_text())
    assert two == one_worker  # every sample's numbers, bit for bit
    assert [s["sample"] for s in two["samples"]] == list(range(6))
    assert two["summary"]["converged"] == 6, stdout
    assert plot.stat().st_size > 10_000
    # Another seed draws other robots.
    other = tmp_path / "other.json"
    run("tolerance_study.py", "--samples", "6", "--seed", "8", "--workers", "1", "--out", str(other))
    assert json.loads(other.read_text())["samples"] != two["samples"]


def test_tolerance_study_on_worker_processes(tmp_path, one_worker):
    out = tmp_path / "processes.json"
    run("tolerance_study.py", "--samples", "6", "--seed", "7", "--workers", "2", "--processes", "--out", str(out))
    assert json.loads(out.read_text()) == one_worker


def test_tolerance_study_on_a_scheduler_address(tmp_path, one_worker):
    # --scheduler: a dask.distributed cluster reached by its address (here one started for the test).
    from dask.distributed import LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, protocol="tcp://", host="127.0.0.1",
                      dashboard_address=None) as cluster:
        out = tmp_path / "remote.json"
        run("tolerance_study.py", "--samples", "6", "--seed", "7", "--scheduler", cluster.scheduler_address,
            "--out", str(out))
    assert json.loads(out.read_text()) == one_worker
