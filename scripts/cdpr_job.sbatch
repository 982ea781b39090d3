#!/bin/bash
# `cdpr run` as a Slurm job, one MPI rank per task (docs/cluster.md "A Slurm job").
#   sbatch [--nodes=N --ntasks-per-node=K --cpus-per-task=T ...] scripts/cdpr_job.sbatch PLAN.toml OUT [cdpr run options...]
# sbatch's options override the #SBATCH lines below. Submit from the repository root (or set
# CDPR to the binary); OUT must be on a file system every node sees, since every rank writes
# its checkpoint there. Tested by scripts/slurm_smoke.sh.
#SBATCH --job-name=cdpr
#SBATCH --ntasks=2
#SBATCH --output=cdpr-%j.log
#SBATCH --requeue
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: sbatch $0 PLAN.toml OUT [cdpr run options...]" >&2; exit 2; }
plan=$1 out=$2
shift 2
cdpr=${CDPR:-./build/cdpr}

# A requeued job (node failure, preemption) or one submitted again after scancel or its time
# limit finds the checkpoint its ranks left and goes on from it; the rank count must be the
# same as before, or a sampling plan recomputes its batches.
resume=()
if [ -d "$out/.checkpoint" ]; then
  resume=(--resume)
  echo "cdpr_job: resuming from $out/.checkpoint"
fi
# Without --cpus-per-task cdpr divides each node's cores among the ranks on it.
threads=()
[ -z "${SLURM_CPUS_PER_TASK:-}" ] || threads=(--threads "$SLURM_CPUS_PER_TASK")

# Slurm's PMIx server wires up Debian's OpenMPI (4.1, built on PMIx 4): every task is a rank.
exec srun --mpi=pmix "$cdpr" run "$plan" --out "$out" "${threads[@]}" "$@" "${resume[@]}"
