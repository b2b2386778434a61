"""Test i's friction fit from a test-i file (paper Sec. IV.A): μ per cable angle from the load cell's
readings at slip, the quadratic μ(ψ) through them with its standard errors, plotted with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/friction_fit.py [--data FILE.csv] [--out friction.png]

Without --data it reads data/friction-test-i-synthetic.csv, a SYNTHETIC data set (its comments say
how it was made).
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # a file, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import slender  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=None, help="test-i CSV (default: data/friction-test-i-synthetic.csv)")
    parser.add_argument("--out", default="friction.png", help="the image to write (PNG, SVG or PDF)")
    args = parser.parse_args()

    data = slender.load_friction_data(args.data)
    fit = slender.fit_friction(data.cable_angle, data.weight_force, data.load_cell_force, rows=data.rows,
                               source=data.source)
    for comment in data.comments:
        print(f"# {comment}")
    print(f"{data.source}: {fit.sample_count} samples at {len(fit.angles)} cable angles")
    print(" angle °   μ        se(μ)    R²")
    for a in fit.angles:
        print(f"{np.degrees(a.cable_angle):7.2f}  {a.mu:.5f}  {a.mu_standard_error:.5f}  {a.r_squared:.4f}")
    c, se = fit.coefficients_per_degree, fit.standard_errors_per_degree
    print("mu(psi) = c0 + c1*psi + c2*psi^2, psi in deg:")
    for k in range(3):
        print(f"  c{k} = {c[k]:.6g} ± {se[k]:.2g}")
    print(f"chi^2 = {fit.chi_square:.3f} on {fit.degrees_of_freedom} degrees of freedom")

    psi = np.linspace(0.0, max(a.cable_angle for a in fit.angles) * 1.05, 200)
    mu = np.array([fit.mu(p) for p in psi])
    band = np.array([fit.mu_standard_error(p) for p in psi])
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.errorbar([np.degrees(a.cable_angle) for a in fit.angles], [a.mu for a in fit.angles],
                yerr=[a.mu_standard_error for a in fit.angles], fmt="o", capsize=3, label="μ per angle ± se")
    ax.plot(np.degrees(psi), mu, "-", label="fitted μ(ψ)")
    ax.fill_between(np.degrees(psi), mu - band, mu + band, alpha=0.25, label="± se of the curve")
    ax.set_xlabel("cable angle ψ [°]")
    ax.set_ylabel("friction coefficient μ")
    ax.grid(True, linewidth=0.3)
    ax.legend(loc="best")
    ax.set_title("Test i: friction at a hole")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
