#!/usr/bin/env bash
# campaign_mpi.sh AFSMC MPIEXEC SCENARIO WORKDIR: `mpirun -n P afsmc campaign` (P = 1, 2, 3: the
# runs split in contiguous blocks over the ranks) writes the same runs.csv as the threaded run.
set -euo pipefail
afsmc="$1"; mpiexec="$2"; scenario="$3"; work="$4"
rm -rf "$work"; mkdir -p "$work"
# Open MPI as root (CI in a container): allowed explicitly; no CMA single-copy between ranks
# (ptrace is restricted in containers). Other MPIs ignore these variables.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none
launch=("$mpiexec")
# More ranks than cores, each free to use every core.
if "$mpiexec" --version 2>&1 | grep -Eqi "open ?(mpi|rte)"; then launch+=(--oversubscribe --bind-to none); fi
args=(campaign "$scenario" --runs 12 --no-figures --set simulation.duration_s=20
      --vary 'vehicle.fin_coefficient_factor=uniform(1,2.5)' --vary 'current.max_mps=choice(0.3,0.6,0.9)')
"$afsmc" "${args[@]}" --threads 2 --out "$work/threads" > /dev/null
for p in 1 2 3; do
  "${launch[@]}" -n "$p" "$afsmc" "${args[@]}" --threads 1 --out "$work/ranks$p" > "$work/ranks$p.stdout"
  grep -q "on 1 thread × $p process" "$work/ranks$p.stdout"
  grep -q "\"processes\": $p," "$work/ranks$p/summary.json"
  cmp "$work/threads/runs.csv" "$work/ranks$p/runs.csv"
done
# bad input under mpirun: exit 2 from every rank, one message
set +e
output=$("${launch[@]}" -n 2 "$afsmc" campaign "$scenario" --runs 0 --out "$work/bad" 2>&1); status=$?
set -e
if [ "$status" -ne 2 ]; then echo "bad input under mpirun: exit $status"; echo "$output"; exit 1; fi
test "$(grep -c -- '--runs: must be' <<<"$output")" -eq 1
test ! -e "$work/bad"
# a launched process without its MPI plugin: a clear error from every rank, no output, instead
# of every rank flying the whole campaign
set +e
output=$(AFSMC_MPI_PLUGIN=/nonexistent/libafsmc_mpi.so "${launch[@]}" -n 2 \
           "$afsmc" campaign "$scenario" --runs 2 --out "$work/noplugin" 2>&1); status=$?
set -e
if [ "$status" -ne 1 ]; then echo "missing plugin: exit $status"; echo "$output"; exit 1; fi
test "$(grep -c 'MPI plugin could not be loaded' <<<"$output")" -eq 2
test ! -e "$work/noplugin"
# the commands that do not split their work refuse several ranks (each would run all of it into
# one folder): exit 2, one message, nothing written
for cmd in "run $scenario" "compare $scenario --controllers afsmc,smc" "sweep $scenario --grid current.mean_mps=0:1:2"; do
  set +e
  # shellcheck disable=SC2086
  output=$("${launch[@]}" -n 2 "$afsmc" $cmd --no-figures --out "$work/one" 2>&1); status=$?
  set -e
  if [ "$status" -ne 2 ]; then echo "$cmd under mpirun: exit $status"; echo "$output"; exit 1; fi
  test "$(grep -c 'runs in one process; under mpirun' <<<"$output")" -eq 1
  test ! -e "$work/one" && test ! -e "$work/.one.lock"
done
echo "ok: runs.csv identical for 1, 2, 3 MPI ranks and the threaded campaign"
