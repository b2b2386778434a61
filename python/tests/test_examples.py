"""The examples of python/examples run and write what they say."""
import os
import pathlib
import subprocess
import sys

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"


def test_cc_shape_writes_its_plot(tmp_path):
    out = tmp_path / "cc.png"
    done = subprocess.run([sys.executable, str(EXAMPLES / "cc_shape.py"), "--out", str(out)],
                          capture_output=True, text=True, env=dict(os.environ), check=False)
    assert done.returncode == 0, done.stderr
    assert "converged" in done.stdout
    assert out.stat().st_size > 10_000
