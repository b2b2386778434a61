"""Comparing a document the module returns with the CLI's JSON: the same keys, the same strings and
flags, numbers to 1e-12 (absolute, or relative for numbers above 1: a 41 N tension's last digits
are round-off between the module's and the CLI's builds)."""
import pytest

TOL = 1e-12


def assert_same_document(ours, theirs, path=""):
    if isinstance(theirs, dict):
        assert isinstance(ours, dict) and ours.keys() == theirs.keys(), (path, set(ours) ^ set(theirs))
        for k in theirs:
            assert_same_document(ours[k], theirs[k], f"{path}.{k}")
    elif isinstance(theirs, list):
        assert isinstance(ours, list) and len(ours) == len(theirs), path
        for i, (a, b) in enumerate(zip(ours, theirs)):
            assert_same_document(a, b, f"{path}[{i}]")
    elif isinstance(theirs, float):
        assert ours == pytest.approx(theirs, rel=TOL, abs=TOL), path
    else:
        assert ours == theirs, path
