#!/usr/bin/env bash
# Installs the Debian packages slender needs to build, test and benchmark.
# Skips what is already present; uses sudo when not run as root.
set -euo pipefail

packages=(
  cmake make g++ pkg-config
  libeigen3-dev
  libgtest-dev libgmock-dev
  libbenchmark-dev
  libcli11-dev
  libyaml-cpp-dev
  nlohmann-json3-dev
  libfmt-dev
  liburdfdom-dev liburdfdom-tools liborocos-kdl-dev
  clang
  python3 python3-jsonschema  # /usr/bin/python3 checks every output against docs/schemas (scripts/output-formats.py)
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module `slender` (python/, docs/python.md)
  python3-matplotlib  # python/examples/ plot with it
  python3-yaml  # python/tests read the scene file to compare with; python/examples/tolerance_study.py edits robot files
  python3-dask python3-distributed  # python/examples/tolerance_study.py on a dask.distributed cluster
  libcpp-httplib-dev  # `slender view`'s loopback server (apps/viewer, docs/viewer.md)
  chromium  # the viewer's end-to-end test in headless Chromium (tests/viewer)
)
# The viewer's page is bundled from npm packages (apps/viewer/package-lock.json): the machine's
# node and npm when it has them (node ≥ 20 for playwright-core), else Debian's.
if ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

# three.js, esbuild and playwright-core into apps/viewer/node_modules, exactly as locked; the build
# bundles the page from there offline. Only when node_modules is older
# than the lockfile (or missing).
npm_packages() {
  local dir
  dir="$(cd "$(dirname "$0")/.." && pwd)/apps/viewer"
  if [ "$dir/node_modules/.package-lock.json" -nt "$dir/package-lock.json" ]; then
    return 0
  fi
  echo "install-deps: npm ci in apps/viewer" >&2
  (cd "$dir" && npm ci --no-audit --no-fund >&2)
}

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  npm_packages
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi

echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
# A fresh machine has no package lists yet; update once before installing.
"${sudo_cmd[@]}" apt-get update -q >&2
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" >&2
npm_packages
