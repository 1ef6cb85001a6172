#!/usr/bin/env bash
# Cost of the tyre's 5-point static load-deflection curve (tyre.load_deflection, default loads
# 10-45 kN at 758 kPa on dry asphalt), the simplified and the comprehensive model side by side in
# one run. Published reference: LS-DYNA on 8 cores, 0.2 s load-deflection, 0.83 h (simplified)
# and 3.97 h (comprehensive); goal on this 2-core machine: 10 and 45 minutes. Prints per model
# the wall time, the explicit time steps (dynamic-relaxation iterations), the peak memory, the
# cost per element-cycle, the deflection at each load and its error against the published curve.
# Usage: bench/tyre_load_deflection.sh [BUILD_DIR] [SECTORS REFINED_SECTORS] [MODELS...]
#   e.g. bench/tyre_load_deflection.sh build 96 192 simplified comprehensive
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
sectors=${2:-96}
refined=${3:-192}
shift $(($# < 3 ? $# : 3))
models=(simplified comprehensive)
[ $# -gt 0 ] && models=("$@")
tyrelab=$build/bin/tyrelab
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

for model in "${models[@]}"; do
  /usr/bin/time -f "%e %M" -o "$scratch/$model.time" "$tyrelab" run "$root/examples/tyre/load_deflection.json" \
    --out "$scratch/$model" --quiet --no-plots --set "analysis.tyre.model=$model" \
    --set "analysis.tyre.sectors=$sectors" --set "analysis.tyre.refined_sectors=$refined" \
    >"$scratch/$model.log" 2>&1 || { echo "$model failed:"; tail -3 "$scratch/$model.log"; }
done

python3 - "$scratch" "$sectors" "$refined" "${models[@]}" <<'PY'
import json, os, sys
scratch, sectors, refined, models = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
print(f"tyre.load_deflection, 295/75R22.5 at 758 kPa, {sectors}/{refined} sectors, OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', 'all cores')}")
walls = {}
for m in models:
    f = os.path.join(scratch, m, "summary.json")
    if not os.path.exists(f):
        continue
    s = json.load(open(f))
    wall, rss = open(os.path.join(scratch, m + ".time")).read().split()
    walls[m] = float(wall)
    e = s["engine"]
    inflation = json.load(open(os.path.join(scratch, m, "engine_inflation", "summary.json")))
    steps = e["time_steps"] + inflation["time_steps"]
    print(f"{m}: {float(wall):.0f} s wall, {steps} time steps, {int(rss) / 1024:.0f} MiB peak, "
          f"{e['elements']} elements, {e['us_per_element_cycle']:.2f} us per element-cycle")
    for p in s["points"]:
        err = (p["load"] - p["published_load_at_deflection"]) / p["published_load_at_deflection"]
        print(f"  F_z {p['load'] / 1e3:5.1f} kN  deflection {1e3 * p['deflection']:5.1f} mm  published F_z there "
              f"{p['published_load_at_deflection'] / 1e3:5.1f} kN ({100 * err:+.1f} %)  contact "
              f"{1e3 * p['contact_length']:.0f} x {1e3 * p['contact_width']:.0f} mm")
if len(walls) == 2:
    a, b = models[0], models[1]
    print(f"wall time ratio {b}/{a}: {walls[b] / walls[a]:.2f} (published 3.97 h / 0.83 h = 4.8)")
PY
