"""A tolerance study on Dask: how manufacturing and model tolerances spread the tool's position and
the peak cable tension of the default robot holding the C-c shape open loop under the 125 g tool.

The motors play the nominal robot's motor displacements (its inverse statics at C-c with the tool);
each sample is a robot drawn from these distributions, solved by the displacement-controlled forward
statics from the nominal joint angles:

  cable EA            every cable's effective modulus × N(1, 0.05²)         (per cable, 5 % spread)
  friction μ          the law μ(ψ)'s coefficients × U(0.8, 1.2)           (one factor per sample)
  pretension          U(4 N, 6 N)                                          (per cable; nominal 5 N)
  hole pitch radius   nominal + N(0, (0.02 mm)²)                           (per cable, machining)

Sample i draws from numpy's generator seeded with (seed, i), so a run's numbers depend on the seed
and the sample count only, never on how many workers ran it or in which order.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/tolerance_study.py [--samples 40] [--seed 1]
        [--workers 2] [--scheduler ADDRESS] [--processes] [--out study.json] [--plot study.png]

Without --scheduler it runs on a dask.distributed LocalCluster of this machine (--workers workers,
one thread each; threads by default — every solve releases the GIL — or processes with
--processes); with --scheduler tcp://HOST:PORT on that cluster, whose workers must import slender.
"""
import argparse
import json
import logging

import numpy as np
import yaml

import slender

PAYLOAD_KG = 0.125
EA_SPREAD = 0.05          # relative σ of each cable's EA
MU_RANGE = (0.8, 1.2)     # the friction law's scale, uniform
PRETENSION_N = (4.0, 6.0)  # each cable's pretension, uniform [N]
PITCH_SIGMA_MM = 0.02     # σ of each hole's pitch radius [mm]


def nominal_robot_text():
    with open(slender.default_robot_path()) as f:
        return f.read()


def perturbed_robot(text, rng):
    """The robot file with one draw of the distributions above, as text for slender.parse_robot."""
    doc = yaml.safe_load(text)
    stage_cables = {name: stage["cable"] for name, stage in doc["stages"].items()}
    stage_of = [doc["sections"][c["section"] - 1]["stage"] for c in doc["cables"]]
    n = len(doc["cables"])
    ea = rng.normal(1.0, EA_SPREAD, n)
    mu = rng.uniform(*MU_RANGE)
    pretension = rng.uniform(*PRETENSION_N, n)
    pitch = rng.normal(0.0, PITCH_SIGMA_MM, n)
    for k, cable in enumerate(doc["cables"]):
        defaults = stage_cables[stage_of[k]]
        cable["effective_modulus_gpa"] = float(defaults["effective_modulus_gpa"] * ea[k])
        cable["pretension_n"] = float(pretension[k])
        cable["hole"]["pitch_radius_mm"] = float(cable["hole"]["pitch_radius_mm"] + pitch[k])
    doc["friction"]["mu_coefficients"] = [float(c * mu) for c in doc["friction"]["mu_coefficients"]]
    return yaml.safe_dump(doc, sort_keys=False)


def nominal():
    """The nominal robot's inverse at C-c with the tool: the motor displacements every sample plays."""
    robot = slender.load_robot()
    q = slender.joints_from_sections(robot, slender.shape(robot, "cc"))
    r = slender.inverse(robot, q=q, payload_kg=PAYLOAD_KG)
    if not r.converged:
        raise SystemExit(f"the nominal inverse did not converge: {r.brief_report()}")
    return r


def run_sample(index, seed, text, displacements, q_start):
    """One sample: a perturbed robot under the nominal motor displacements (runs on a worker)."""
    rng = np.random.default_rng([seed, index])
    robot = slender.parse_robot(perturbed_robot(text, rng), f"sample-{index}")
    r = slender.forward_displacement(robot, np.asarray(displacements), q_start=np.asarray(q_start),
                                     payload_kg=PAYLOAD_KG)
    return {"sample": index, "status": r.status, "converged": r.converged,
            "p_WT_m": r.X_WT[:3, 3].tolist(), "peak_tension_n": float(r.tensions.max()),
            "peak_cable": robot.cable_names[int(r.tensions.argmax())]}


def make_client(args):
    from dask.distributed import Client, LocalCluster
    if args.scheduler:
        return Client(args.scheduler), None
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=args.processes,
                           dashboard_address=None, silence_logs=logging.ERROR)
    return Client(cluster), cluster


def study(args):
    base = nominal()
    text = nominal_robot_text()
    client, cluster = make_client(args)
    try:
        futures = client.map(run_sample, range(args.samples), seed=args.seed, text=text,
                             displacements=base.displacements.tolist(), q_start=base.joint_angles.tolist())
        samples = client.gather(futures)  # in sample order, whichever worker ran each
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    ok = [s for s in samples if s["converged"]]
    p = np.array([s["p_WT_m"] for s in ok]).reshape(-1, 3)
    dp = p - base.X_WT[:3, 3]
    peak = np.array([s["peak_tension_n"] for s in ok])
    summary = {
        "samples": args.samples, "seed": args.seed, "converged": len(ok),
        "nominal_p_WT_m": base.X_WT[:3, 3].tolist(), "nominal_peak_tension_n": float(base.tensions.max()),
        "tool_offset_mean_m": dp.mean(axis=0).tolist() if len(ok) else None,
        "tool_offset_std_m": dp.std(axis=0, ddof=1).tolist() if len(ok) > 1 else None,
        "tool_offset_p95_m": float(np.percentile(np.linalg.norm(dp, axis=1), 95)) if len(ok) else None,
        "peak_tension_mean_n": float(peak.mean()) if len(ok) else None,
        "peak_tension_std_n": float(peak.std(ddof=1)) if len(ok) > 1 else None,
        "peak_tension_max_n": float(peak.max()) if len(ok) else None,
    }
    return {"schema": "slender-example.tolerance-study/1", "summary": summary, "samples": samples}, base, dp, peak


def plot(path, dp, peak, base):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.plot(dp[:, 1] * 1e3, dp[:, 2] * 1e3, ".", markersize=4)
    a.plot([0], [0], "k+", markersize=12, label="nominal")
    a.set_xlabel("Δy of the tool in W [mm]")
    a.set_ylabel("Δz of the tool in W [mm]")
    a.set_aspect("equal", adjustable="datalim")
    a.grid(True, linewidth=0.3)
    a.legend(loc="best")
    b.hist(peak, bins=max(5, len(peak) // 5))
    b.axvline(base.tensions.max(), color="k", linestyle="--", label="nominal")
    b.set_xlabel("peak cable tension [N]")
    b.set_ylabel("samples")
    b.legend(loc="best")
    fig.suptitle("Tolerance study: C-c with the 125 g tool, motors at the nominal displacements")
    fig.tight_layout()
    fig.savefig(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=40, help="robots drawn")
    parser.add_argument("--seed", type=int, default=1, help="sample i draws from numpy's generator of (seed, i)")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster workers (without --scheduler)")
    parser.add_argument("--scheduler", default=None, help="a dask.distributed scheduler's address, tcp://HOST:PORT")
    parser.add_argument("--processes", action="store_true", help="LocalCluster workers as processes, not threads")
    parser.add_argument("--out", default=None, help="write every sample and the summary as JSON here")
    parser.add_argument("--plot", default=None, help="plot the tool offsets and the peak tensions here (PNG, SVG)")
    args = parser.parse_args()
    if args.samples < 2 or args.workers < 1:
        parser.error("--samples must be at least 2 and --workers at least 1")

    doc, base, dp, peak = study(args)
    s = doc["summary"]
    print(f"{s['samples']} samples (seed {s['seed']}): {s['converged']} converged")
    print("nominal tool at", np.round(np.array(s["nominal_p_WT_m"]) * 1e3, 3).tolist(),
          f"mm, peak tension {s['nominal_peak_tension_n']:.2f} N")
    if s["converged"] > 1:
        print("tool offset mean", np.round(np.array(s["tool_offset_mean_m"]) * 1e3, 3).tolist(), "mm, std",
              np.round(np.array(s["tool_offset_std_m"]) * 1e3, 3).tolist(), "mm (x, y, z in W);",
              f"95 % within {s['tool_offset_p95_m'] * 1e3:.2f} mm")
        print(f"peak tension {s['peak_tension_mean_n']:.2f} ± {s['peak_tension_std_n']:.2f} N (mean ± std), "
              f"largest {s['peak_tension_max_n']:.2f} N")
    if args.out:
        with open(args.out, "w") as f:
            json.dump(doc, f, indent=1)
        print(f"wrote {args.out}")
    if args.plot:
        plot(args.plot, dp, peak, base)
        print(f"wrote {args.plot}")


if __name__ == "__main__":
    main()
