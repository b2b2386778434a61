#!/usr/bin/env python3
"""The two-segment TDCR's tip under a 0.05 N out-of-plane tip force, with and without the twist of
its backbone (issue 17): the Markdown table of docs/validation.md, "Continuous backbones: twist".

Every number comes from `slender statics forward --json` on robots/tdcr-two-segment.yaml (torsion
free, the default) and on a copy with `torsion: rigid` in its backbone (no twist coordinate).

    scripts/twist-validation.py --slender build/apps/slender/slender [--write docs/validation.md]

Without --write it prints the table; with it, it replaces the table between the markers
`<!-- twist table: begin -->` and `<!-- twist table: end -->` of that file.
"""
import argparse
import json
import math
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
ROBOT = ROOT / "robots" / "tdcr-two-segment.yaml"
CABLES = ["seg1t0", "seg1t1", "seg1t2", "seg2t0", "seg2t1", "seg2t2"]
FORCE_N = 0.05

# (case, tensions by cable [N], force direction in W, what the force is relative to the shape)
CASES = [
    ("segment 1 bent towards +y, segment 2 straight", {"seg1t0": 2.0}, (1, 0, 0), "out of plane (+x)"),
    ("segment 1 bent towards +y, segment 2 straight", {"seg1t0": 2.0}, (0, 1, 0), "in plane (+y)"),
    ("both bent towards +y (a C in the y–z plane)", {"seg1t0": 2.0, "seg2t0": 1.0}, (1, 0, 0), "out of plane (+x)"),
    ("segment 1 towards +y, segment 2 towards −30° (spatial)", {"seg1t0": 2.0, "seg2t1": 1.0}, (1, 0, 0),
     "along +x"),
    ("segment 1 towards +y, segment 2 towards −30° (spatial)", {"seg1t0": 2.0, "seg2t1": 1.0}, (0, 0, -1),
     "along −z"),
]


def solve(slender, robot, tensions, force):
    command = [str(slender), "statics", "forward", "--robot", str(robot), "--friction", "none", "--json",
               "--tensions-n", ",".join(str(tensions.get(c, 0.0)) for c in CABLES),
               "--tool-force-n", ",".join(str(FORCE_N * f) for f in force)]
    out = subprocess.run(command, check=True, capture_output=True, text=True).stdout
    result = json.loads(out)
    if result.get("status") != "converged":
        sys.exit(f"not converged: {' '.join(command)}: {result.get('message')}")
    twist = sum(s.get("twist_rad", 0.0) for s in result["sections"])
    return [1e3 * x for x in result["X_WT"]["position_m"]], math.degrees(twist)


def table(slender):
    rigid_text = ROBOT.read_text().replace("material: NiTi}", "material: NiTi, torsion: rigid}")
    if rigid_text == ROBOT.read_text():
        sys.exit("could not make the torsion-rigid copy of the robot file")
    with tempfile.TemporaryDirectory() as scratch:
        rigid = pathlib.Path(scratch) / "tdcr-two-segment-rigid.yaml"
        rigid.write_text(rigid_text)
        rows = ["| shape (tensions) | force 0.05 N | tip unloaded [mm] | tip, twist [mm] | tip, rigid [mm] | "
                "twist − rigid [mm] | backbone twist [°] |",
                "|---|---|---|---|---|---|---|"]
        for case, tensions, force, relative in CASES:
            unloaded, _ = solve(slender, ROBOT, tensions, (0, 0, 0))
            free, twist = solve(slender, ROBOT, tensions, force)
            stiff, _ = solve(slender, rigid, tensions, force)
            fmt = lambda p: "(" + ", ".join(f"{x:.3f}" for x in p) + ")"
            gap = math.dist(free, stiff)
            given = ", ".join(f"{c} {t:g} N" for c, t in tensions.items())
            rows.append(f"| {case} ({given}) | {relative} | {fmt(unloaded)} | {fmt(free)} | {fmt(stiff)} | "
                        f"{gap:.3f} | {twist:.3f} |")
    return "\n".join(rows) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--slender", required=True, help="the slender executable")
    parser.add_argument("--write", help="a Markdown file whose twist table to replace")
    args = parser.parse_args()
    text = table(args.slender)
    if not args.write:
        sys.stdout.write(text)
        return
    path = pathlib.Path(args.write)
    doc = path.read_text()
    begin, end = "<!-- twist table: begin -->\n", "<!-- twist table: end -->"
    if begin not in doc or end not in doc:
        sys.exit(f"{path}: no {begin.strip()} … {end} markers")
    head, rest = doc.split(begin, 1)
    _, tail = rest.split(end, 1)
    path.write_text(head + begin + text + end + tail)


if __name__ == "__main__":
    main()
