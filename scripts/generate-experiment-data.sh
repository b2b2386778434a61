#!/bin/sh
# Regenerates the SYNTHETIC measurement files of tests ii-iv in data/ (docs/experiments.md).
#
# They are NOT measurements: the model itself, run with a perturbed robot (the 'true' robot: the
# default robot with every cable's EA x 0.8 and the friction law x 1.3), plus seeded Gaussian noise.
# `slender fit` on them should recover cable_EA = 0.8 and mu = 1.3 within its standard errors.
# The noise generator is mt19937_64 with Box-Muller (calibration::standard_normal), so the files are
# the same on every platform for a given model.
#
#   scripts/generate-experiment-data.sh [path/to/slender]      (default: build/apps/slender/slender)
set -eu
cd "$(dirname "$0")/.."
SLENDER=${1:-build/apps/slender/slender}
TRUTH=cable_EA=0.8,mu=1.3

# Test ii: vision-measured disk centres, sigma 0.05 mm per coordinate.
"$SLENDER" experiment section --write-synthetic data/section-test-ii-synthetic.csv --noise-mm 0.05 --seed 1 --perturb "$TRUTH"
# Test iii: motion-capture section frames, sigma 0.3 mm per coordinate and 0.2 deg on the heading.
"$SLENDER" experiment cc --write-synthetic data/cc-test-iii-synthetic.csv --noise-mm 0.3 --noise-deg 0.2 --seed 2 --perturb "$TRUTH"
# Test iv: tool deflections under the motors' displacement hold, sigma 0.2 mm.
"$SLENDER" experiment stiffness --write-synthetic data/stiffness-test-iv-synthetic.csv --noise-mm 0.2 --seed 3 --perturb "$TRUTH"
