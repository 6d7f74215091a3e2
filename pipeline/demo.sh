#!/usr/bin/env bash
# The main job until the pipeline runner lands: one specimen through the
# study's three stages with a preset (default: demo), one shear test per
# consolidated pressure. Usage: pipeline/demo.sh [PRESET] [OUTDIR]
# Artifacts (HDF5) and their run records land in OUTDIR (default out/PRESET).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
preset=${1:-demo}
config="$here/presets/$preset.yaml"
out=${2:-out/$preset}
bin=${TRIAX_BIN:-$here/../build/bin}
[ -f "$config" ] || { echo "demo.sh: no preset $config" >&2; exit 2; }
mkdir -p "$out"

"$bin/triax-pack" --config "$config" --out "$out/pack.h5"
"$bin/triax-consolidate" --config "$config" --in "$out/pack.h5" --out "$out/consolidate.h5"
# One shear test per consolidation pressure of the preset.
pressures=$(sed -n 's/^ *pressures_kpa: *\[\(.*\)\].*/\1/p' "$config" | tr ',' ' ')
shears=()
for p in $pressures; do
  "$bin/triax-shear" --config "$config" --set shear.confining_pressure_kpa="$p" \
    --in "$out/consolidate.h5" --out "$out/shear-${p}kpa.h5"
  shears+=("$out/shear-${p}kpa.h5")
done
# The micro-mechanics of every state made above (micro.h5, micro.*.csv,
# micro.xdmf for ParaView).
"$bin/triax-micro" --config "$config" --in "$out/pack.h5" "$out/consolidate.h5" "${shears[@]}" \
  --out "$out/micro.h5"
echo "demo.sh: artifacts in $out"
