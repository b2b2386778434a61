#!/usr/bin/env bash
# The CLI's outputs before and after a refactoring (issue 19): runs `check`, `mission`, `reach`,
# every `experiment`, `fit` and the help of the commands whose defaults come from the library,
# into a directory (stdout, stderr, exit code and every file a run writes), then, given a saved
# directory, diffs the two. Timing lines ("... time  1.23 s", "planning_time_s", per-experiment
# seconds in experiment all's index) differ from run to run and are dropped before the diff.
#
# Usage: scripts/compare-outputs.sh OUT_DIR [SAVED_DIR] [build-dir]
#   OUT_DIR    where this run's outputs go (emptied first)
#   SAVED_DIR  an earlier run's OUT_DIR to diff against; without it, only the run
# Exit 0 when equal (or no SAVED_DIR), 1 when they differ. About 2 minutes on two cores.
set -u
out=${1:?usage: compare-outputs.sh OUT_DIR [SAVED_DIR] [build-dir]}
saved=${2:-}
build=${3:-build}
cli="$(cd "$build" && pwd)/apps/slender/slender"
[ -x "$cli" ] || { echo "no $cli: build the slender_cli target first" >&2; exit 2; }
data="$(cd "$(dirname "$0")/.." && pwd)/data"
rm -rf "$out" && mkdir -p "$out"
out=$(cd "$out" && pwd)

run() {  # name, then the command's arguments; the run's files go to $out/name.files/
  local name=$1
  shift
  mkdir -p "$out/$name.files"
  (cd "$out/$name.files" && "$cli" "$@" >"$out/$name.out" 2>"$out/$name.err"; echo $? >"$out/$name.rc")
}

run check check
run check-json check --json
run mission mission --quiet --out m
run mission-json mission --quiet --json --out m
run reach reach
run reach-patch reach --patch --out p
for e in friction section cc stiffness; do
  run "experiment-$e" experiment "$e" --out e
  run "experiment-$e-json" experiment "$e" --json --out e
done
run experiment-section-measured experiment section --measured "$data/section-test-ii-synthetic.csv" --out e
run experiment-cc-measured experiment cc --measured "$data/cc-test-iii-synthetic.csv" --out e
run experiment-stiffness-measured experiment stiffness --measured "$data/stiffness-test-iv-synthetic.csv" --out e
run experiment-cc-synthetic experiment cc --write-synthetic s.csv --perturb mu=1.2
run experiment-all experiment all --out a
run fit fit --measured "$data/section-test-ii-synthetic.csv,$data/cc-test-iii-synthetic.csv,$data/stiffness-test-iv-synthetic.csv"
run fit-two fit --measured "$data/section-test-ii-synthetic.csv,$data/cc-test-iii-synthetic.csv" --write-robot fitted.yaml
run fit-two-json fit --json --measured "$data/section-test-ii-synthetic.csv,$data/cc-test-iii-synthetic.csv"
for c in check mission reach navigate fit statics "statics inverse" control "experiment section" "experiment cc" \
         "experiment stiffness" "experiment friction" "experiment all"; do
  # shellcheck disable=SC2086
  run "help-${c// /-}" $c --help
done

# Timing: the mission's "planning time"/"placement time" lines and "planning_time_s", experiment
# all's seconds. Paths under the run's directory are written relative to it ($2).
strip_timing() {
  sed -E -e '/(planning|placement) time +[0-9.]+ s/d' -e '/"planning_time_s"/d' \
         -e 's/[0-9]+\.[0-9]+ s\b/<time> s/g' -e 's/"(seconds|time_s)": *[0-9.e+-]+/"\1": <time>/g' \
         -e "s#$2#<OUT>#g" "$1"
}

[ -n "$saved" ] || exit 0
saved=$(cd "$saved" && pwd)
status=0
while IFS= read -r f; do
  rel=${f#"$saved"/}
  if [ ! -e "$out/$rel" ]; then
    echo "missing: $rel"
    status=1
  elif ! diff -q <(strip_timing "$f" "$saved") <(strip_timing "$out/$rel" "$out") >/dev/null; then
    echo "differs: $rel"
    diff <(strip_timing "$f" "$saved") <(strip_timing "$out/$rel" "$out") | head -20
    status=1
  fi
done < <(find "$saved" -type f | sort)
while IFS= read -r f; do
  rel=${f#"$out"/}
  [ -e "$saved/$rel" ] || { echo "new: $rel"; status=1; }
done < <(find "$out" -type f | sort)
[ $status = 0 ] && echo "compare-outputs: equal ($(find "$saved" -type f | wc -l) files, timing lines aside)"
exit $status
