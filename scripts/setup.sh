#!/usr/bin/env bash
# Set up, build and run rotorsim on Debian 12 (bookworm). Run from anywhere, as root (or with sudo).
#
#   bash scripts/setup.sh run  [CASE.yaml] [-DVAR=VALUE ...]
#       install the Debian packages (if any is missing), configure and build the rotorsim executable
#       (Release) and run CASE (default cases/seed_rotating_beam.yaml), writing to out/<case file name>/.
#   bash scripts/setup.sh test [-L LABEL_REGEX] [-DVAR=VALUE ...]
#       install the packages (if missing), configure and build everything, run ctest --output-on-failure.
#   bash scripts/setup.sh work-precision
#       install the packages and python3-matplotlib, build and run the seed beam's work-precision benchmark
#       (bench/bench_work_precision.cpp, about 10 minutes) into build/bench_out/work_precision.csv and draw
#       docs/work_precision.png (scripts/plot_work_precision.py); then error against unknowns over h and p
#       (bench/bench_order_convergence.cpp) into docs/order_convergence.png.
#   bash scripts/setup.sh deps
#       only install the packages.
#
# -D arguments go to cmake (they stay in the build directory's cache). Environment:
#   ROTORSIM_BUILD_DIR  build directory (default: build)       JOBS  parallel build jobs (default: 2)
#   ROTORSIM_SKIP_APT=1 do not check or install Debian packages
#   ROTORSIM_VENV       the Python venv (default: .venv; made with --system-site-packages, pip adds pyarrow)
# -DROTORSIM_PYTHON=OFF (or -DROTORSIM_SANITIZE=ON) builds without the Python package, its packages and venv.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

# Everything the build and the tests need, from Debian's own packages (see README.md).
packages=(g++ make cmake libeigen3-dev libsuitesparse-dev libspectra-dev libsundials-dev libyaml-cpp-dev catch2)
# The Python package (python/, docs/python.md): pybind11 for Debian's python3 and its numpy, pandas,
# matplotlib, Dask and pytest; python3-venv for the project's venv (.venv), which adds pyarrow from PyPI for
# the sweeps' Parquet tables (Debian 12 has no pyarrow).
python_packages=(pybind11-dev python3-dev python3-venv python3-numpy python3-pandas python3-matplotlib python3-yaml
  python3-dask python3-distributed python3-pytest)
default_case=cases/seed_rotating_beam.yaml
build_dir=${ROTORSIM_BUILD_DIR:-build}
jobs=${JOBS:-2}

usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}" >&2; exit 2; }
log() { printf '[setup] %s\n' "$*" >&2; }

install_packages() {
  [[ ${ROTORSIM_SKIP_APT:-0} == 1 ]] && return 0
  [[ $cmd == work-precision ]] && packages+=(python3-matplotlib python3-pandas python3-yaml)
  want_python && packages+=("${python_packages[@]}")
  local missing=() p
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${db:Status-Status}\n' "$p" 2>/dev/null | grep -qx installed || missing+=("$p")
  done
  if ((${#missing[@]} == 0)); then
    log "Debian packages already installed"
    return 0
  fi
  local sudo=()
  if ((EUID != 0)); then
    command -v sudo >/dev/null || { log "need root to install: ${missing[*]}"; exit 1; }
    sudo=(sudo)
  fi
  log "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update
  "${sudo[@]}" apt-get install -y --no-install-recommends "${packages[@]}"
}

want_python() {
  local a
  for a in "${cmake_args[@]}"; do
    [[ $a == -DROTORSIM_PYTHON=OFF || $a == -DROTORSIM_SANITIZE=ON ]] && return 1
  done
  return 0
}

# The project's venv: Debian's python3 with its packages (--system-site-packages) plus pyarrow (Parquet);
# pinned below 19, the last series that runs with Debian's numpy 1.24.
python_env() {
  want_python || return 0
  local venv=${ROTORSIM_VENV:-$root/.venv}
  if [[ ! -x $venv/bin/python ]]; then
    log "making the Python venv $venv"
    /usr/bin/python3 -m venv --system-site-packages "$venv"
  fi
  if ! "$venv/bin/python" -c 'import pyarrow' 2>/dev/null; then
    log "installing pyarrow into $venv"
    "$venv/bin/python" -m pip install --disable-pip-version-check -q 'pyarrow>=14,<19' ||
      { log "pip could not install pyarrow (PyPI unreachable?): sweeps will write CSV only"; }
  fi
  cmake_args+=("-DPython_EXECUTABLE=$venv/bin/python")
}

configure() {
  python_env
  log "configuring $build_dir"
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${cmake_args[@]}"
}

cmd=${1:-}
[[ -n $cmd ]] || usage
shift
cmake_args=()
ctest_args=()
case_file=$default_case
while (($#)); do
  case $1 in
    -D*) cmake_args+=("$1") ;;
    -L | --label) [[ $cmd == test && $# -ge 2 ]] || usage; ctest_args+=(-L "$2"); shift ;;
    -h | --help) usage ;;
    *) [[ $cmd == run ]] || usage; case_file=$1 ;;
  esac
  shift
done

start=$SECONDS
case $cmd in
  deps)
    install_packages
    ;;
  run)
    install_packages
    [[ -f $case_file ]] || { log "no case file $case_file"; exit 1; }
    configure
    targets=(rotorsim)
    want_python && targets+=(_rotorsim)  # the Python package, build/python/rotorsim (docs/python.md)
    cmake --build "$build_dir" --target "${targets[@]}" --parallel "$jobs"
    name=$(basename "$case_file" .yaml)
    log "running $case_file -> out/$name/"
    "$build_dir/rotorsim" run "$case_file" -o "out/$name"
    log "done in $((SECONDS - start)) s: results in $root/out/$name/"
    ;;
  test)
    install_packages
    configure
    cmake --build "$build_dir" --parallel "$jobs"
    log "running ctest"
    ctest --test-dir "$build_dir" --output-on-failure --no-tests=error -j "$jobs" "${ctest_args[@]}"
    log "done in $((SECONDS - start)) s"
    ;;
  work-precision)
    install_packages
    configure
    cmake --build "$build_dir" --target rotorsim_bench_work_precision --parallel "$jobs"
    mkdir -p "$build_dir/bench_out"
    "$build_dir/bench/rotorsim_bench_work_precision" "$build_dir/bench_out/work_precision.csv"
    /usr/bin/python3 scripts/plot_work_precision.py "$build_dir/bench_out/work_precision.csv" docs/work_precision.png
    cmake --build "$build_dir" --target rotorsim_bench_order_convergence --parallel "$jobs"
    "$build_dir/bench/rotorsim_bench_order_convergence" >"$build_dir/bench_out/order_convergence.csv"
    /usr/bin/python3 scripts/plot_order_convergence.py "$build_dir/bench_out/order_convergence.csv" \
      docs/order_convergence.png
    log "done in $((SECONDS - start)) s: $build_dir/bench_out/{work_precision,order_convergence}.csv," \
      "docs/work_precision.png, docs/order_convergence.png"
    ;;
  *) usage ;;
esac
