#!/usr/bin/env bash
# The smoke pipeline through SLURM on a one-node cluster (issue 7): submit
# it with --executor slurm --wait into its own store, then check that every
# run's output hash equals the local run's (the SmokePipeline fixture's
# store) and that `triax check` passes against golden/. Exit 77 (ctest:
# skipped) when the cluster cannot start, with the reason on stderr.
#   smoke_through_slurm.sh TRIAX PIPELINE_FILE LOCAL_STORE SLURM_STORE
set -euo pipefail
triax=$1 pipeline=$2 local_store=$3 slurm_store=$4
here=$(cd "$(dirname "$0")" && pwd)
plan=$(basename "$pipeline" .yaml)

# One cluster at a time on this machine (the gtest cluster tests take the
# same lock): two starting together race for the same ports.
exec 9>/tmp/triax-one-node-cluster.lock
flock 9

cluster=$(mktemp -d /tmp/triax-smoke-slurm-XXXXXX)
cleanup() { "$here/one_node_cluster.sh" stop "$cluster" >/dev/null 2>&1 || true; rm -rf "$cluster"; }
trap cleanup EXIT
set +e
env_line=$("$here/one_node_cluster.sh" start "$cluster")
code=$?
set -e
if [ "$code" -ne 0 ]; then
  echo "smoke_through_slurm: SKIPPED: the one-node SLURM cluster did not start (exit $code)" >&2
  exit 77
fi
eval "$env_line"

rm -rf "$slurm_store"
started=$(date +%s%N)
"$triax" run "$pipeline" --executor slurm --wait --store "$slurm_store"
finished=$(date +%s%N)
echo "smoke_through_slurm: the pipeline through SLURM took $(( (finished - started) / 1000000 )) ms"

# Same keys, same bytes: every run's output hash as the local run's.
different=0
for run in "$local_store/by-name/$plan"/*/; do
  id=$(basename "$run")
  if ! cmp -s "$run/output.hash" "$slurm_store/by-name/$plan/$id/output.hash"; then
    echo "smoke_through_slurm: $id differs from the local run" >&2
    different=1
  fi
done
[ "$different" -eq 0 ]
echo "smoke_through_slurm: $(ls "$local_store/by-name/$plan" | wc -l) runs, every output hash equal to the local run's"
"$triax" check "$pipeline" --store "$slurm_store"
