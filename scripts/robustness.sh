#!/usr/bin/env bash
# The statics' robustness matrix (issue 13): the default insertion (`slender navigate`) and its
# retraction (`--retract`) at feed steps × payloads × the scene's walls in the statics or not, one
# row per run: how it ended and why. Every run must complete or stop with exit 1 for a physical
# reason that its output shows (a tension above a rating, a joint beyond its interlock, a
# collision); "did not converge", "stalled" or "no equilibrium" is the solver's failure.
#
# Usage: scripts/robustness.sh [build-dir] [out-file]
#   STEPS="0.25 0.5 1 2 5" PAYLOADS="0 45.4 90.8 125 150" WALLS="in out" to choose a subset.
#   JOBS=2 runs that many at once; PORT_WALL=penalty|rim chooses the port wall's model (walls in).
# Runs for as long as it needs (about an hour on two cores at the default matrix); not in CI. A
# two-minute subset is the `long` test tests/cli/robustness_long_test.cpp.
set -u
build=${1:-build}
out=${2:-robustness.md}
cli="$build/apps/slender/slender"
[ -x "$cli" ] || { echo "no $cli: build the slender_cli target first" >&2; exit 2; }
steps=${STEPS:-"0.25 0.5 1 2 5"}
payloads=${PAYLOADS:-"0 45.4 90.8 125 150"}
walls=${WALLS:-"in out"}
jobs=${JOBS:-1}
port_wall=${PORT_WALL:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run_one() {  # step payload walls → one table row
  local step=$1 payload=$2 wall=$3 flag
  [ "$wall" = in ] && flag="--port-contact${port_wall:+ --port-wall $port_wall}" || flag=--no-port-contact
  local log="$work/run-$step-$payload-$wall"
  local t0 t1 code
  t0=$(date +%s.%N)
  # shellcheck disable=SC2086  # $flag is one or three words
  "$cli" navigate --retract --step-mm "$step" --payload-g "$payload" $flag --table-every-mm 1000 >"$log.out" 2>"$log.err"
  code=$?
  t1=$(date +%s.%N)
  local insertion retraction reason
  insertion=$(grep -m1 -o 'insertion stopped: .*' "$log.err" | cut -c1-160)
  retraction=$(grep -m1 -o 'retraction stopped: .*' "$log.err" | cut -c1-160)
  reason="${insertion}${insertion:+; }${retraction}"
  [ -z "$reason" ] && [ "$code" != 0 ] && reason=$(tail -n1 "$log.err" | cut -c1-160)
  local verdict=complete
  [ "$code" != 0 ] && verdict="exit $code"
  if grep -qiE 'did not converge|stalled|no equilibrium' "$log.err"; then verdict="SOLVER FAILURE (exit $code)"; fi
  printf '| %s | %s | %s | %s | %.0f | %s |\n' "$step" "$payload" "$wall" "$verdict" "$(echo "$t1 - $t0" | bc)" "${reason:--}"
}
export -f run_one
export cli work port_wall

{
  echo "# Robustness matrix: \`slender navigate --retract${port_wall:+ --port-wall $port_wall}\` ($(date -u +%Y-%m-%dT%H:%MZ), $(git rev-parse --short HEAD 2>/dev/null))"
  echo
  echo "| step mm | payload g | walls | result | s | reason |"
  echo "|---|---|---|---|---|---|"
  for s in $steps; do for p in $payloads; do for w in $walls; do echo "$s $p $w"; done; done; done |
    xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ | sort -t'|' -k2,2n -k3,3n -k4,4
  echo
  if [ -x "$build/bench/statics_robustness" ]; then
    echo "## Random admissible shapes through the inverse and the displacement round trip"
    echo
    echo '```'
    "$build/bench/statics_robustness" --shapes "${SHAPES:-10000}"
    echo '```'
  fi
} | tee "$out"
