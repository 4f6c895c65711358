#!/usr/bin/env bash
# One entry point for a fresh Debian machine: installs what is missing, builds, and runs.
#   ./run.sh quick   the quick study end to end (engine -> packstat -> figures -> report -> check)
#   ./run.sh test    the unit and end-to-end tests (ctest), the workflow lint and dry run
#   ./run.sh full    the full reproduction (studies/table2.yaml; hours)
#   ./run.sh study studies/NAME.yaml   any study
#   ./run.sh fuzz [SECONDS]            the fuzz targets, SECONDS each (default 30)
#   ./run.sh setup | build
# Each command does its own set-up. Environment: JOBS (default: nproc), BUILD_DIR (build).
set -euo pipefail
cd "$(dirname "$0")"

# Debian packages only (no PyPI): the Python side runs on /usr/bin/python3.
PACKAGES=(cmake ninja-build g++ libeigen3-dev libhdf5-dev libyaml-cpp-dev libgtest-dev
  libbenchmark-dev snakemake python3-pandas python3-matplotlib python3-h5py python3-yaml
  python3-jsonschema python3-numpy python3-scipy python3-pytest python3-vtk9 hdf5-tools git)
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
PY=/usr/bin/python3

setup() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "run.sh: installing Debian packages: ${missing[*]}" >&2
    local sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

build() {
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  ninja -C "$BUILD_DIR" -j "$JOBS"
}

run_study() {
  # The Snakefile's own build rule builds the tools again if needed (a no-op here).
  PATH="/usr/bin:$PATH" snakemake --profile profiles/local --cores "$JOBS" \
    --config study="$1" --rerun-incomplete
}

case "${1:-}" in
  setup) setup ;;
  build) setup; build ;;
  test)
    setup; build
    (cd "$BUILD_DIR" && ctest --output-on-failure -j "$JOBS")
    PATH="/usr/bin:$PATH" snakemake --lint --config study=studies/quick.yaml
    PATH="/usr/bin:$PATH" snakemake -n --quiet --config study=studies/table2.yaml >/dev/null
    ;;
  quick) setup; build; run_study studies/quick.yaml ;;
  full) setup; build; run_study studies/table2.yaml ;;
  study) setup; build; run_study "${2:?usage: ./run.sh study studies/NAME.yaml}" ;;
  fuzz)
    PACKAGES+=(clang libclang-rt-14-dev); setup
    bash fuzz/run.sh "${2:-30}"
    ;;
  *) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 2 ;;
esac
