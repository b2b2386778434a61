#!/usr/bin/python3
"""Generates data/friction-test-i-synthetic.csv: a SYNTHETIC data set for the paper's test i
(friction), and its sidecar data/friction-test-i-synthetic-metadata.json (what it is and how it
was made, schema slender.csv-metadata/1: docs/interop.md), so that the CSV itself is a header and
rows that any CSV reader reads.

Stdlib only, fixed seed: running it again writes the same files. Run from anywhere:
    /usr/bin/python3 scripts/generate-friction-data.py [OUTPUT-synthetic.csv]

The rig as the project reads it (shared model-notes §5, docs/experiments.md): a cable turns
by the cable angle theta in a hole of a fixed body disk, the hole's axis bisecting the turn.
A standard weight W = m*g hangs on one end; the load cell on the other end reads F when the
cable slips (pulled towards the load cell). With both pieces leaning theta/2 from the axis,
    F_f = F - W = mu(theta) * F_N,   F_N = (F + W) * sin(theta/2),
so at slip F = W * (1 + mu*s) / (1 - mu*s) with s = sin(theta/2).
"""
import json
import math
import os
import random
import sys

SEED = 20240601
G = 9.81  # m/s², as in slender::units::kStandardGravity
MASSES_KG = [0.8908, 1.0908, 2.0908, 3.0908, 4.0908]  # the paper's standard weights
# The paper's four angles plus 15°: it says "five different angles" but lists four.
ANGLES_DEG = [1.25, 5.0, 10.25, 15.0, 20.0]
REPEATS = 3
NOISE_N = 0.02  # standard deviation of the load cell's Gaussian noise [N]


def true_mu(psi_deg):
    """The stated true law, psi in degrees."""
    return 0.12 + 0.004 * psi_deg + 0.0002 * psi_deg ** 2


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "data", "friction-test-i-synthetic.csv")
    if "synthetic" not in os.path.basename(path):
        sys.exit("generate-friction-data.py: the file's name must say it is synthetic (e.g. x-synthetic.csv)")
    rng = random.Random(SEED)
    comments = [
        "SYNTHETIC data set for the paper's test i (friction): generated, not measured.",
        "Made by scripts/generate-friction-data.py (Python stdlib, seed %d)." % SEED,
        "True law: mu(psi) = 0.12 + 0.004*psi + 0.0002*psi^2 with psi = cable angle in degrees.",
        "Load cell at slip: F = W*(1 + mu*s)/(1 - mu*s), s = sin(theta/2), W = weight_kg*9.81 N,",
        "plus Gaussian noise of standard deviation %.2f N on F; %d repeats per weight." % (NOISE_N, REPEATS),
        "Weights are the paper's; angles are the paper's 1.25, 5, 10.25, 20 deg plus 15 deg (the",
        "paper says five angles but lists four). Reading of the rig: docs/experiments.md.",
    ]
    columns = ["cable_angle_deg", "weight_kg", "load_cell_n"]
    lines = [",".join(columns)]
    for angle in ANGLES_DEG:
        s = math.sin(math.radians(angle) / 2.0)
        mu = true_mu(angle)
        for mass in MASSES_KG:
            w = mass * G
            f_true = w * (1.0 + mu * s) / (1.0 - mu * s)
            for _ in range(REPEATS):
                f = f_true + rng.gauss(0.0, NOISE_N)
                lines.append("%g,%.4f,%.4f" % (angle, mass, f))
    with open(path, "w", encoding="utf-8", newline="\n") as out:
        out.write("\n".join(lines) + "\n")
    sidecar = path[: -len(".csv")] + "-metadata.json" if path.endswith(".csv") else path + "-metadata.json"
    metadata = {"schema": "slender.csv-metadata/1", "csv": os.path.basename(path),
                "title": "test i friction measurement (synthetic)", "partial": False, "synthetic": True,
                "comments": comments, "columns": columns}
    with open(sidecar, "w", encoding="utf-8", newline="\n") as out:
        out.write(json.dumps(metadata, indent=1, ensure_ascii=False) + "\n")
    print("wrote %s (%d samples) and %s" % (os.path.normpath(path), len(lines) - 1, os.path.normpath(sidecar)),
          file=sys.stderr)


if __name__ == "__main__":
    main()
