#!/usr/bin/env bash
# Rewrites the generated part of docs/testing.md: every test of the build in BUILD_DIR (default
# build), per ctest label. Run after `make build` whenever tests are added, moved or renamed.
#   scripts/test-list.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
doc=docs/testing.md
begin='<!-- test-list: begin (scripts/test-list.sh) -->'
end='<!-- test-list: end -->'

list_label() {
  # `ctest -N` prints "  Test  #12: Suite.Name"; keep the names, in ctest's order. A suite that
  # ctest runs in one process ("Suite.*", tests/CMakeLists.txt) is expanded into its cases, from
  # its binary's own list. A parametrised test's "  # GetParam() = ..." suffix is left out.
  local name
  ctest --test-dir "$build" -N -L "^$1\$" | sed -n 's/^ *Test *#[0-9]*: //p' | sed 's/  # GetParam() = .*//' |
  while read -r name; do
    if [[ $name == *'.*' ]]; then
      expand_suite "${name%.\*}"
    else
      printf '%s\n' "$name"
    fi
  done
}

expand_suite() {
  local suite=$1 binary
  binary=$(ctest --test-dir "$build" -N -V -R "^$suite\\.\\*\$" | sed -n 's/.*Test command: \([^ ]*\) .*/\1/p' | head -n 1)
  # --gtest_list_tests prints "Suite." and then each case indented.
  "$binary" --gtest_list_tests --gtest_filter="$suite.*" | awk -v s="$suite" '/^  / { print s "." $1 }'
}

generated=$(mktemp)
trap 'rm -f "$generated"' EXIT
{
  echo "$begin"
  for label in unit cli python browser long; do
    names=$(list_label "$label")
    count=$(printf '%s\n' "$names" | grep -c . || true)
    echo
    echo "### \`$label\` ($count tests)"
    echo
    # One line per test suite: its tests' names after the suite's.
    printf '%s\n' "$names" | awk -F. '
      NF < 2 { print "- `" $0 "`"; next }
      { suite = $1; name = substr($0, length($1) + 2)
        if (!(suite in seen)) { seen[suite] = 1; order[++n] = suite }
        list[suite] = list[suite] (list[suite] == "" ? "" : ", ") name; cnt[suite]++ }
      END { for (i = 1; i <= n; ++i) { s = order[i]; print "- **" s "** (" cnt[s] "): " list[s] } }'
  done
  echo
  echo "$end"
} > "$generated"

awk -v begin="$begin" -v end="$end" -v file="$generated" '
  $0 == begin { while ((getline line < file) > 0) print line; skip = 1; next }
  $0 == end { skip = 0; next }
  !skip { print }' "$doc" > "$doc.new"
mv "$doc.new" "$doc"
echo "test-list: $doc updated from $build" >&2
