#!/bin/bash
# An operability study as a Slurm job array: one shard per array task.
#
#   sbatch --array=1-16 deploy/slurm/operability.sbatch
#   # when all tasks are done (or: sbatch --wait ...):
#   gangway operability merge operability-shards --out operability
#
# The environment picks the study (sbatch passes the submitting shell's environment on):
#   GANGWAY      the gangway binary (default: gangway on PATH)
#   STUDY_ARGS   the study's flags, the same for every task (default: the default study),
#                for example "--hs-m 0.5:4:0.5 --tp-s 4:12:1 --mode both"
#   OUT          the shared folder the shards are written to (default: operability-shards)
# Each task runs `gangway operability $STUDY_ARGS --shard K/N` with K its array index and N
# the array's size, so any --array=1-N splits the same study N ways; the merge checks that
# every shard 1...N is there, once, and of the same study.
#SBATCH --job-name=gangway-operability
#SBATCH --array=1-8
#SBATCH --cpus-per-task=2
#SBATCH --output=operability-%A_%a.log
set -euo pipefail

GANGWAY=${GANGWAY:-gangway}
OUT=${OUT:-operability-shards}
K=${SLURM_ARRAY_TASK_ID:?"run me as a job array: sbatch --array=1-N"}
N=${SLURM_ARRAY_TASK_COUNT:?"run me as a job array: sbatch --array=1-N"}
if [ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 ] || [ "${SLURM_ARRAY_TASK_MAX:-$N}" != "$N" ]; then
    echo "operability.sbatch: the array must be 1-N (got ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX})" >&2
    exit 2
fi

# shellcheck disable=SC2086 # STUDY_ARGS is a list of flags
exec "$GANGWAY" operability ${STUDY_ARGS:-} \
    --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$K/$N" --out "$OUT"
