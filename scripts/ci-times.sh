#!/usr/bin/env bash
# Prints the total time of each CI stage and the slowest 15 tests of the last CI run.
#   scripts/ci-times.sh [STAGES_FILE]
# STAGES_FILE (default ci-times/stages.tsv) is written by .ci/run: one "stage<TAB>seconds" line
# per stage. The tests' times come from the JUnit files that `make test`, `make test-long` and
# `make test-sanitize` write into their build folders (build*/junit-*.xml).
set -euo pipefail
cd "$(dirname "$0")/.."
stages=${1:-ci-times/stages.tsv}

if [ -s "$stages" ]; then
  echo "CI stages (wall time):"
  awk -F'\t' '{ printf "  %-16s %6d s  (%d min %02d s)\n", $1, $2, $2 / 60, $2 % 60; total += $2 }
              END { printf "  %-16s %6d s  (%d min %02d s)\n", "total", total, total / 60, total % 60 }' "$stages"
else
  echo "no stage times in $stages (run .ci/run)"
fi

shopt -s nullglob
junits=(build*/junit-*.xml)
if [ ${#junits[@]} -eq 0 ]; then
  echo "no JUnit files under build*/ (run make test)"
  exit 0
fi
echo
echo "Slowest 15 tests (wall time; build folder / JUnit file):"
for f in "${junits[@]}"; do
  # One <testcase name="..." ... time="..."> per test; ctest writes each on its own line.
  sed -n 's/.*<testcase name="\([^"]*\)".* time="\([0-9.]*\)".*/\2\t\1/p' "$f" |
    awk -F'\t' -v src="${f%.xml}" '{ printf "%s\t%s\t%s\n", $1, $2, src }'
# awk, not head: head would close the pipe early and pipefail turn sort's SIGPIPE into exit 141.
done | sort -t$'\t' -k1,1 -g -r | awk 'NR <= 15' |
  awk -F'\t' '{ printf "  %8.2f s  %-60s %s\n", $1, $2, $3 }'
