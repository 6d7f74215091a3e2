#!/usr/bin/env bash
# Table 3 at Table 3's counts: packs every row of data/table3_specimens.csv
# (exact coarse and fine counts, 10 kPa, frictionless, the study preset)
# with triax-pack and writes golden/table3.csv (columns: INTERFACES.md, "The
# distance to the paper") and, beside it, golden/table3_runs.csv with each
# pack's wall time, threads and steps/s.
#
#   bash pipeline/table3.sh [--jobs N] [--threads T] [--seed S] [--spread S]
#                           [--work DIR] [--out CSV] [--only F,F,...]
#                           [--set KEY=VALUE]...
#
# --set passes a key to every pack (e.g. pack.settle_window_steps=100000
# for the settled-void-ratio rule); the runs table records which rule
# ended each pack (stopped_by).
#
# Long (40 to 90 min a row on one core): each pack checkpoints every 5
# minutes into DIR (default .triax/table3) and a rerun resumes it (stop a
# pack with Ctrl-C or SIGINT: it writes its checkpoint first); a row whose
# artifact is already there is not packed again (delete it to redo). Rows
# packed elsewhere stay in the table: a row is replaced only when DIR has
# its result.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=1 threads=2 seed=1 spread=0 work=.triax/table3 out=golden/table3.csv only="" sets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --spread) spread=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    *) echo "table3.sh: unknown option $1 (see the comment at the top)" >&2; exit 2 ;;
  esac
done
bin=${TRIAX_BIN:-build/bin}
mkdir -p "$work"

pack_row() {  # f coarse fine
  local name="f$1_s${seed}_spread${spread}"
  local h5="$work/$name.h5"
  [ -f "$h5" ] && return 0
  local resume=()
  [ -f "$work/$name.checkpoint.h5" ] && resume=(--resume)
  local started=$SECONDS rc=0
  "$bin/triax-pack" --config pipeline/presets/study.yaml --set "specimen.coarse_count=$2" \
    --set "specimen.fine_count=$3" --set "specimen.seed=$seed" --set "specimen.size_spread=$spread" \
    "${sets[@]}" --threads "$threads" --checkpoint-every 300 "${resume[@]}" --out "$h5" \
    >"$work/$name.out" 2>"$work/$name.log" || rc=$?
  # Wall time over every piece, a stopped one too (it leaves a checkpoint
  # and no run record); the log keeps only the last piece's progress.
  echo $((SECONDS - started)) >>"$work/$name.seconds"
  return $rc
}

# Largest first, so that side-by-side packs end together.
rows=$(tail -n +2 data/table3_specimens.csv | sort -t, -k2,2nr)
running=0
while IFS=, read -r f total coarse fine e_paper; do
  if [ -n "$only" ] && ! [[ ",$only," == *",$f,"* ]]; then continue; fi
  pack_row "$f" "$coarse" "$fine" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
done <<<"$rows"
wait || true  # a stopped pack leaves its checkpoint; the table gets the rows that finished

value() { awk -v k="$1:" '$1 == k {print $2}' "$2"; }
# kept CSV COL VALUE [COL VALUE]...: the CSV's rows whose columns hold these
# values, so that a run with --only (or in a new --work folder) adds its
# rows to the table instead of dropping the ones measured before.
kept() {
  local csv=$1; shift
  [ -f "$csv" ] || return 0
  awk -F, -v want="$*" 'BEGIN {n = split(want, w, " ")}
    NR > 1 {ok = 1; for (i = 1; i < n; i += 2) if ($(w[i]) + 0 != w[i + 1] + 0) ok = 0; if (ok) print}' "$csv"
}
{
  echo "fines_content,coarse_count,fine_count,cell_over_d_max,void_ratio,void_ratio_paper,steps,seed,size_spread"
  while IFS=, read -r f total coarse fine e_paper; do
    o="$work/f${f}_s${seed}_spread${spread}.out"
    if ! { [ -f "$o" ] && grep -q '^void_ratio:' "$o"; }; then
      # Not packed in this work folder: keep the row the table already has.
      kept "$out" 2 "$coarse" 3 "$fine" 8 "$seed" 9 "$spread"
      continue
    fi
    printf '%s,%s,%s,%s,%s,%s,%s,%s,%s\n' "$(value fines_content "$o")" "$(value coarse_count "$o")" \
      "$(value fine_count "$o")" "$(value cell_size_over_d_max "$o")" "$(value void_ratio "$o")" "$e_paper" \
      "$(awk '/^triax-pack: packed/ {print $(NF-1)}' "$o")" "$seed" "$spread"
  done <<<"$rows"
} >"$out.tmp"
mv "$out.tmp" "$out"
runs="${out%.csv}_runs.csv"
{
  echo "fines_content,particles,steps,precompression_steps,stopped_by,wall_seconds,threads,particle_steps_per_second"
  while IFS=, read -r f total coarse fine e_paper; do
    n="$work/f${f}_s${seed}_spread${spread}"
    if ! [ -f "$n.seconds" ] || ! grep -q '^void_ratio:' "$n.out"; then
      kept "$runs" 2 "$total"
      continue
    fi
    s=$(awk '{t += $1} END {printf "%.1f", t}' "$n.seconds")
    st=$(awk '/^triax-pack: packed/ {print $(NF-1)}' "$n.out")
    echo "$f,$total,$st,$(value precompression_steps "$n.out"),$(value stopped_by "$n.out"),$s,$threads,$(awk -v n="$total" -v st="$st" -v s="$s" 'BEGIN {printf "%.3g", n * st / s}')"
  done <<<"$rows"
} >"$runs.tmp"
mv "$runs.tmp" "$runs"
echo "table3.sh: wrote $out and $runs"
