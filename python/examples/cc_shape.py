"""The C-c shape (model-notes §5) of the default robot, plotted with matplotlib: the backbone as
kinematics gives it (the even split of each section's bend) and as the inverse statics gives it
under a payload (the real split, sagging under gravity), in the world frame's y-z plane.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/cc_shape.py [--payload-g 125] [--out cc.png]
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # a file, no display needed
import matplotlib.pyplot as plt  # noqa: E402

import slender  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--payload-g", type=float, default=125.0, help="payload at the tool [g]")
    parser.add_argument("--out", default="cc-shape.png", help="the image to write (PNG, SVG or PDF)")
    args = parser.parse_args()

    robot = slender.load_robot()
    q_even = slender.joints_from_sections(robot, slender.shape(robot, "cc"))
    statics = slender.inverse(robot, q=q_even, payload_kg=args.payload_g * 1e-3)
    if not statics.converged:
        raise SystemExit(f"the inverse did not converge: {statics.brief_report()}")

    fig, ax = plt.subplots(figsize=(6, 6))
    for q, label, style in ((q_even, "kinematics (even split)", "--"),
                            (statics.joint_angles, f"statics, {args.payload_g:g} g payload", "-")):
        p_WD = slender.forward(robot, q).X_WD[:, :3, 3] * 1e3  # disk origins in W [mm]
        ax.plot(p_WD[:, 1], p_WD[:, 2], style, marker=".", markersize=3, label=label)
    tool = statics.X_WT[:3, 3] * 1e3
    ax.plot(tool[1], tool[2], "k*", markersize=10, label="tool (statics)")
    ax.set_xlabel("y in W [mm]")
    ax.set_ylabel("z in W [mm]")
    ax.set_aspect("equal")
    ax.grid(True, linewidth=0.3)
    ax.legend(loc="best")
    ax.set_title(f"{robot.name}: C-c, max tension {statics.tensions.max():.1f} N")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}: {statics.brief_report()}")


if __name__ == "__main__":
    main()
