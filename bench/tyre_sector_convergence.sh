#!/usr/bin/env bash
# Grid convergence of the tyre's load-deflection with the circumferential division: the
# simplified 295/75R22.5 at 758 kPa pressed by the road to fixed deflections (14.7 and 33.9 mm,
# the published deflections of 10 and 26.7 kN), for sectors/refined sectors 12/24, 24/48, 48/96
# and 96/192 (or the pairs given). Prints the road force at each deflection, its change from
# the next coarser mesh, and the wall time.
# Usage: bench/tyre_sector_convergence.sh [BUILD_DIR] [COARSE ...]   e.g. bench/tyre_sector_convergence.sh build 12 24 48
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
shift $(($# > 0 ? 1 : 0))
coarse=(12 24 48 96)
[ $# -gt 0 ] && coarse=("$@")
tyrelab=$build/bin/tyrelab
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# The example's test at fixed deflections instead of its loads.
python3 - "$root/examples/tyre/load_deflection.json" "$scratch/config.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
del c["analysis"]["loads"]
c["analysis"]["deflections"] = [0.0147, 0.0339]
json.dump(c, open(sys.argv[2], "w"))
PY
for n in "${coarse[@]}"; do
  start=$(date +%s%N)
  "$tyrelab" run "$scratch/config.json" --out "$scratch/$n" --quiet --no-plots \
    --set analysis.tyre.sectors="$n" --set analysis.tyre.refined_sectors=$((2 * n)) >"$scratch/$n.log" 2>&1 ||
    { echo "$n/$((2 * n)) failed:"; tail -3 "$scratch/$n.log"; continue; }
  echo $((($(date +%s%N) - start) / 1000000)) >"$scratch/$n.ms"
done

python3 - "$scratch" "${coarse[@]}" <<'PY'
import json, os, sys
scratch, sizes = sys.argv[1], sys.argv[2:]
print("simplified 295/75R22.5, 758 kPa: road force at fixed deflections vs circumferential division")
previous = None
for n in sizes:
    f = os.path.join(scratch, n, "summary.json")
    if not os.path.exists(f):
        continue
    s = json.load(open(f))
    forces = [p["load"] for p in s["points"]]
    wall = int(open(os.path.join(scratch, n + ".ms")).read()) / 1000
    change = "" if previous is None else "  change " + ", ".join(f"{100 * (a - b) / b:+.1f} %" for a, b in zip(forces, previous))
    print(f"{n:>4}/{2 * int(n):<4} " + ", ".join(f"{1e3 * p['deflection']:.1f} mm: {p['load'] / 1e3:.2f} kN" for p in s["points"])
          + f"  ({wall:.0f} s){change}")
    previous = forces
PY
