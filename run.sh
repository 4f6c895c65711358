#!/usr/bin/env bash
# One entry point for a fresh Debian machine: installs what is missing, builds, and runs.
#   ./run.sh quick   the quick study end to end (engine -> packstat -> figures -> report -> check)
#   ./run.sh test    the unit and end-to-end tests (ctest), the workflow lint and dry run
#   ./run.sh full    the full reproduction in the recommended settings (studies/table2_recommended.yaml;
#                    about 10 minutes on 2 cores)
#   ./run.sh full-explicit   the same in the paper's explicit scheme (studies/table2.yaml; days)
#   ./run.sh study studies/NAME.yaml   any study
#   ./run.sh publish NAME              copy a finished study's report, tables and figures (no HDF5)
#                                      from paper/generated/NAME and results/NAME to paper/published/NAME
#   ./run.sh fuzz [SECONDS]            the fuzz targets, SECONDS each (default 30)
#   ./run.sh setup | build
# Each command does its own set-up. Environment: JOBS (default: nproc), BUILD_DIR (build),
# SNAKEMAKE (/usr/bin/snakemake).
# quick, full and study build packsim and packstat only; test builds everything.
# FINEPACK_SLURM_TEST=1 ./run.sh test also installs munge and SLURM (slurmctld, slurmd) for the
# test that runs the SLURM profile on a private one-node cluster (otherwise it is skipped).

set -euo pipefail
cd "$(dirname "$0")"

# Debian packages only (no PyPI): the Python side runs on /usr/bin/python3.
PACKAGES=(cmake ninja-build g++ libeigen3-dev libhdf5-dev libyaml-cpp-dev libgtest-dev
  libbenchmark-dev snakemake python3-pandas python3-matplotlib python3-h5py python3-yaml
  python3-jsonschema python3-numpy python3-scipy python3-pytest hdf5-tools git)
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
PY=/usr/bin/python3
SNAKEMAKE=${SNAKEMAKE:-/usr/bin/snakemake}
# apt-get waits this long (s) for a package lock another program holds, instead of failing.
APT_LOCK_WAIT=600

# dpkg's lock: held while another apt or dpkg installs something (FINEPACK_DPKG_LOCK: tests).
DPKG_LOCK=${FINEPACK_DPKG_LOCK:-/var/lib/dpkg/lock-frontend}

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }

# lock_held: another process holds dpkg's lock (F_GETLK: needs neither root nor the lock itself).
lock_held() {
  [ -e "$DPKG_LOCK" ] || return 1
  "$PY" - "$DPKG_LOCK" 2>/dev/null <<'PYEOF'
import fcntl, struct, sys
with open(sys.argv[1], "rb") as f:
    query = struct.pack("hhqqi", fcntl.F_WRLCK, 0, 0, 0, 0)
    sys.exit(0 if struct.unpack("hhqqi", fcntl.fcntl(f, fcntl.F_GETLK, query))[0] != fcntl.F_UNLCK else 1)
PYEOF
}

# What is installed is decided only once no other apt is at work: a package another apt is
# installing right now is not "installed" yet, and deciding then would ask for its conflict.
wait_for_package_lock() {
  local waited=0
  while lock_held; do
    if ((waited == 0)); then echo "run.sh: waiting for the package lock another program holds ($DPKG_LOCK)" >&2; fi
    if ((waited >= APT_LOCK_WAIT)); then echo "run.sh: the package lock is still held after ${APT_LOCK_WAIT} s" >&2; exit 1; fi
    sleep 1; waited=$((waited + 1))
  done
}

setup() {
  wait_for_package_lock
  # VTK's Python modules for the .vtp test: python3-paraview (pvpython) carries the same
  # modules and conflicts with python3-vtk9, so apt would remove ParaView to install it.
  installed python3-paraview || PACKAGES+=(python3-vtk9)
  local missing=()
  for p in "${PACKAGES[@]}"; do installed "$p" || missing+=("$p"); done
  if ((${#missing[@]})); then
    echo "run.sh: installing Debian packages: ${missing[*]}" >&2
    echo "run.sh: (apt-get waits up to ${APT_LOCK_WAIT} s if another program holds the package lock)" >&2
    local sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
    local apt=(apt-get -o "DPkg::Lock::Timeout=${APT_LOCK_WAIT}")
    $sudo "${apt[@]}" update -qq
    # --no-remove: should ParaView arrive after all, apt stops rather than remove it.
    DEBIAN_FRONTEND=noninteractive $sudo "${apt[@]}" install -y -qq --no-install-recommends --no-remove "${missing[@]}"
  fi
}

# build [TARGET ...]: the named ninja targets (default: everything, the tests included).
build() {
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  ninja -C "$BUILD_DIR" -j "$JOBS" "$@"
}

# study_name STUDY.yaml: its `name` (results/<name>/), or nothing when it cannot be read.
study_name() {
  "$PY" -c 'import sys, yaml; print(yaml.safe_load(open(sys.argv[1]))["name"])' "$1" 2>/dev/null || true
}

# The last lines of a study run, whatever its outcome: the report, the check, the figures.
summary() {
  local name=$1 started=$2 rc=$3 results="results/$1" verdict
  local log="$results/logs/check/check_reference.log"
  if [ -f "$log" ] && [ "$(stat -c %Y "$log")" -ge "$started" ]; then
    verdict=$(grep -o -m1 'Reference check [A-Z]*' "$log" || echo "see $log")
    verdict="$verdict ($results/check/check.md)"
  elif [ -f "$results/check/passed.txt" ]; then
    verdict="Reference check PASSED earlier, nothing to redo ($results/check/check.md)"
  elif [ "$rc" -ne 0 ]; then
    verdict="not reached: the workflow stopped before the check (see the messages above)"
  else
    verdict="none asked for by this study"
  fi
  local report="paper/generated/$name/report.md"
  [ -f "$report" ] || report="$report (not written)"
  echo
  echo "run.sh: report:  $report"
  echo "run.sh: check:   $verdict"
  echo "run.sh: figures: $results/figures/"
}

run_study() {
  # The Snakefile's own build rule builds the tools again if needed (a no-op here).
  local name started rc=0
  name=$(study_name "$1"); started=$(date +%s)
  PATH="/usr/bin:$PATH" "$SNAKEMAKE" --profile profiles/local --cores "$JOBS" \
    --config study="$1" --rerun-incomplete || rc=$?
  [ -z "$name" ] || summary "$name" "$started" "$rc"
  return "$rc"
}

# publish NAME: the report and what it quotes, as text and PNG, into a tracked folder.
publish() {
  local name=$1 src="paper/generated/$1" res="results/$1" dst="paper/published/$1"
  [ -f "$src/report.md" ] || { echo "run.sh: publish: $src/report.md does not exist: run the study first" >&2; exit 2; }
  local tmp="$dst.tmp-$$"
  rm -rf "$tmp"; mkdir -p "$tmp"
  cp -r "$src/." "$tmp/"
  for part in tables fits check sensitivity tradeoff aggregate force_ratio size_distribution finite_size; do
    [ -d "$res/$part" ] || continue
    mkdir -p "$tmp/$part"
    find "$res/$part" -maxdepth 1 -type f \( -name '*.md' -o -name '*.csv' -o -name '*.yaml' \) \
      -exec cp {} "$tmp/$part/" \;
  done
  find "$tmp" \( -name '*.h5' -o -name .snakemake_timestamp \) -delete  # no HDF5, no Snakemake markers
  [ ! -f "studies/$1.yaml" ] || cp "studies/$1.yaml" "$tmp/study.yaml"  # the settings, as run
  rm -rf "$dst"; mv "$tmp" "$dst"
  echo "run.sh: published $dst (report.md, figures, tables, study.yaml; no HDF5)"
  # The README's headline table comes from the published reproduction (headline.py).
  # The reproduction's report carries the sensitivity sections of the published screen and
  # of its confirmation.
  if [ "$1" = table2_recommended ]; then
    [ ! -f paper/published/sensitivity/report.md ] || /usr/bin/python3 workflow/scripts/attach_section.py \
      "$dst/report.md" paper/published/sensitivity/report.md "Sensitivity"
    [ ! -f paper/published/sensitivity_confirm/report.md ] || /usr/bin/python3 workflow/scripts/attach_section.py \
      "$dst/report.md" paper/published/sensitivity_confirm/report.md "Sensitivity" \
      "Sensitivity confirmed: three seeds at 2, 10, 100 and 1000 µm"
    /usr/bin/python3 workflow/scripts/headline.py
  fi
}

usage() {
  # The comment block at the top of this file, up to its first blank line.
  sed -n '2,/^$/{/^#/s/^# \{0,1\}//p}' "$0" >&2
  exit 2
}

case "${1:-}" in
  setup) setup ;;
  build) setup; build ;;
  test)
    [ "${FINEPACK_SLURM_TEST:-0}" = 1 ] && PACKAGES+=(munge slurmctld slurmd slurm-client)
    setup; build
    (cd "$BUILD_DIR" && ctest --output-on-failure -j "$JOBS")
    PATH="/usr/bin:$PATH" "$SNAKEMAKE" --lint --config study=studies/quick.yaml
    PATH="/usr/bin:$PATH" "$SNAKEMAKE" -n --quiet --config study=studies/table2.yaml >/dev/null
    ;;
  quick) setup; build packsim packstat; run_study studies/quick.yaml ;;
  full) setup; build packsim packstat; run_study studies/table2_recommended.yaml ;;
  full-explicit) setup; build packsim packstat; run_study studies/table2.yaml ;;
  publish)
    [ -n "${2:-}" ] || usage
    publish "$2"
    ;;
  study)
    [ -n "${2:-}" ] || usage
    setup; build packsim packstat; run_study "$2"
    ;;
  fuzz)
    PACKAGES+=(clang libclang-rt-14-dev); setup
    bash fuzz/run.sh "${2:-30}"
    ;;
  *) usage ;;
esac
