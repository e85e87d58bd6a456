#!/usr/bin/env bash
# Installs the Debian packages capkit needs (idempotent: a fast no-op when all are present).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libqhull-dev coinor-libclp-dev coinor-libipopt-dev
  libsimbody-dev libyaml-cpp-dev nlohmann-json3-dev liburdfdom-dev
  libcli11-dev  # the command line's option parsing (apps/cli/command_line.cpp)
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-jsonschema
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib python3-distributed
  python3-cvxopt  # the reference peer pycapacity's own dependency (its side-by-side Python tests)
  librsvg2-bin libpng-dev
  libjs-three  # three.js, inlined into the 3-D viewer pages (apps/cli/view/)
  chromium python3-websockets  # the viewer pages' tests in headless Chromium (tests/apps/viewer_browser_test.py)
  libcgal-dev libgmp-dev libmpfr-dev  # CGAL's alpha wrapping (capacity/src/geometry/alpha_wrap.cpp); GMP/MPFR its exact numbers
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "capkit setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
