#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine:
#   scripts/tyrelab-dev.sh example   install missing packages, build, run the main example
#   scripts/tyrelab-dev.sh test      install missing packages, build, run the whole test suite
#   scripts/tyrelab-dev.sh deps      only install missing packages
#   scripts/tyrelab-dev.sh build     install missing packages and build
# Environment: BUILD_DIR (default build), JOBS (default: number of cores).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$root/build}
jobs=${JOBS:-$(nproc)}

# Debian packages the build, the tests and the plots need. Add new dependencies here only.
packages=(
  cmake make g++
  libboost-dev libboost-program-options-dev   # Boost.DLL (header-only) and program_options
  libeigen3-dev nlohmann-json3-dev doctest-dev
  libsuitesparse-dev libsundials-dev          # CHOLMOD, UMFPACK; KINSOL (tyrelab_sparse)
  libopenblas0-serial                         # the BLAS of CHOLMOD and UMFPACK (2-5x the reference BLAS); serial:
                                              # threaded BLAS under ctest -j2 or OpenMP oversubscribes the cores
  libspectra-dev                              # tests: an independent eigensolver beside our Lanczos
  calculix-ccx                                # tests and benchmarks: the same decks in CalculiX
  gnuplot-nox                                 # PNG plots (pngcairo terminal)
  python3-jsonschema                          # tests: the emitted config schema checked independently
  python3-meshio                              # tests: VTK output read back independently
)

install_deps() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "installing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build_all() {
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j "$jobs"
}

run_example() {
  local out=$root/results/driven_slip_sweep
  mkdir -p "$root/results"
  "$build/bin/tyrelab" run "$root/examples/terramechanics/driven_slip_sweep.json" --out "$out" --force --jobs "$jobs"
  echo
  echo "drawbar pull and torque vs slip at 284 N load ($out/sweep.csv):"
  /usr/bin/python3 - "$out/sweep.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print(f"{'slip':>6} {'sinkage [mm]':>13} {'Fx [N]':>9} {'My [N m]':>9} {'F_sigma [N]':>12}")
for r in rows[::3]:
    print(f"{float(r['analysis.state.slip']):6.3f} {1000 * float(r['sinkage']):13.2f} {float(r['Fx']):9.1f} "
          f"{float(r['My']):9.1f} {float(r['F_sigma']):12.1f}")
PY
  echo "plots: $(ls "$out"/*.png 2>/dev/null | tr '\n' ' ')"
}

run_tests() {
  (cd "$build" && ctest --output-on-failure -j "$jobs")
}

case "${1:-}" in
  deps) install_deps ;;
  build) install_deps; build_all ;;
  example) install_deps; build_all; run_example ;;
  test) install_deps; build_all; run_tests ;;
  *) echo "usage: $0 {example|test|deps|build}" >&2; exit 2 ;;
esac
