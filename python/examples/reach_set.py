"""The tool's reachable set at full insertion: the body held at the work site (the tip-following
insertion's last step), the three tip sections' bends sampled uniformly over their interlocks' box, every
sample's tool position kept when the arm is clear of the scene; plotted in the engine's
cross-section (the y-z plane of W) with the liners, and, with --patch-points, the repair patch's
points placed by the reach solver (judged on the loaded arm, as `slender reach --patch`).

    PYTHONPATH=build/python /usr/bin/python3 python/examples/reach_set.py [--samples 2000] [--seed 1]
        [--step-mm 1] [--patch-points 0] [--out reach-set.png]

Kinematic: the even split of each sampled section bend, no load (the reach solver's verdict is the
loaded one).
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # a file, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import slender  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=2000, help="tip configurations sampled")
    parser.add_argument("--seed", type=int, default=1, help="of the sampler")
    parser.add_argument("--step-mm", type=float, default=1.0, help="feed step of the insertion to the work site [mm]")
    parser.add_argument("--patch-points", type=int, default=0, help="repair-patch grid points a side (0: none)")
    parser.add_argument("--out", default="reach-set.png", help="the image to write (PNG, SVG or PDF)")
    args = parser.parse_args()

    robot = slender.load_robot()
    planner = slender.Planner(robot, step=args.step_mm * 1e-3, with_statics=False)
    mounted = planner.robot  # the robot on the feed: its disk frames are in W
    scene = planner.scene
    site = planner.work_site()
    tip = [s for s, dof in enumerate(mounted.section_dofs) if dof == 2]
    # Each tip section's bending sums (θ·cos φ, θ·sin φ) range over a box: every joint at its
    # interlock gives its corner.
    corner = slender.sections_from_joints(mounted, mounted.joint_limits[:, 1])[tip]
    half_side = corner[:, 0] * np.cos(corner[:, 1]) * (1 - 1e-9)
    rng = np.random.default_rng(args.seed)

    tools, clear, refused = [], [], 0
    for _ in range(args.samples):
        sections = site.configuration.copy()
        bend = rng.uniform(-half_side, half_side, (2, len(tip)))  # (θ·cos φ, θ·sin φ) per tip section
        sections[tip, 0] = np.hypot(bend[0], bend[1])
        sections[tip, 1] = np.arctan2(bend[1], bend[0])
        try:
            q = slender.joints_from_sections(mounted, sections)
        except slender.InvalidArgument:  # a joint beyond its interlock: not a pose of the arm
            refused += 1
            continue
        X_WD = planner.disk_frames(site.feed, q)
        tools.append((X_WD[-1] @ mounted.X_LT)[:3, 3])
        clear.append(planner.clearance(X_WD).distance >= 0.0)
    tools, clear = np.array(tools), np.array(clear)
    print(f"work site: feed {site.feed * 1e3:.1f} mm, tool at {np.round(site.p_WT * 1e3, 1).tolist()} mm")
    print(f"{args.samples} tip configurations: {refused} beyond an interlock, {len(tools)} poses, "
          f"{clear.sum()} clear of the scene")
    if clear.any():
        radius = np.hypot(tools[clear, 1], tools[clear, 2])
        print(f"clear tool positions: radius {radius.min() * 1e3:.1f} to {radius.max() * 1e3:.1f} mm from the engine axis, "
              f"x {tools[clear, 0].min() * 1e3:.1f} to {tools[clear, 0].max() * 1e3:.1f} mm")

    fig, ax = plt.subplots(figsize=(6, 6))
    angle = np.linspace(0.0, 2 * np.pi, 720)
    for r, name in ((scene.combustor.inner_radius, "inner liner"), (scene.combustor.outer_radius, "outer liner")):
        ax.plot(r * 1e3 * np.cos(angle), r * 1e3 * np.sin(angle), "k-", linewidth=0.8)
    ax.plot(tools[~clear, 1] * 1e3, tools[~clear, 2] * 1e3, ".", color="0.75", markersize=2, label="tool, arm in collision")
    ax.plot(tools[clear, 1] * 1e3, tools[clear, 2] * 1e3, ".", color="tab:blue", markersize=2, label="tool, arm clear")
    ax.plot(site.p_WT[1] * 1e3, site.p_WT[2] * 1e3, "k*", markersize=10, label="tool at full insertion")
    if args.patch_points > 0:
        patch = planner.map_patch(site, points=args.patch_points)
        print(f"repair patch: {patch.reachable} of {len(patch.points)} points reached and held")
        for p in patch.points:
            ok = p.result.success
            ax.plot(p.target.point_W[1] * 1e3, p.target.point_W[2] * 1e3, "o" if ok else "x",
                    color="tab:green" if ok else "tab:red", markersize=5)
    ax.set_xlim(site.p_WT[1] * 1e3 - 150, site.p_WT[1] * 1e3 + 150)
    ax.set_ylim(site.p_WT[2] * 1e3 - 150, site.p_WT[2] * 1e3 + 150)
    ax.set_xlabel("y in W [mm]")
    ax.set_ylabel("z in W [mm]")
    ax.set_aspect("equal")
    ax.grid(True, linewidth=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title("The tool's reachable set at full insertion (tip sections)")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
