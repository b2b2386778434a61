"""Comparing a document the module returns with the CLI's JSON: the same keys, the same strings and
flags, numbers to 1e-12 absolute or 1e-10 relative (a closed loop's tensions, after eight plant
solves, differ between the module's and the CLI's runs in their last four digits)."""
import pytest

TOL = 1e-12
REL = 1e-10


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
        assert ours == pytest.approx(theirs, rel=REL, abs=TOL), path
    else:
        assert ours == theirs, path
