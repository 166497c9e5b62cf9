#!/usr/bin/env bash
# The README's Slurm example, tried on a real Slurm with the offline model: a 4-task job array
# merged by an `afterany` job must give the unsharded table byte for byte; a task cancelled
# part-way makes the merge refuse its shard by number, and re-submitted alone it resumes; a
# missing, repeated or foreign shard is refused. Exits non-zero on any mismatch.
#
#   LEARNACT=target/debug/learnact scripts/slurm-bench-check.sh [WORK_DIR]
#
# WORK_DIR (default: a new folder under the current one) must be on a filesystem every node
# sees, as the bench's --runs-dir folders must be; on one node any folder will do.
set -euo pipefail

LEARNACT=${LEARNACT:-$(command -v learnact || true)}
[ -n "$LEARNACT" ] && [ -x "$LEARNACT" ] || { echo "FAIL: no learnact binary: set LEARNACT or put learnact on PATH" >&2; exit 1; }
LEARNACT=$(cd "$(dirname "$LEARNACT")" && pwd)/$(basename "$LEARNACT")
command -v sbatch >/dev/null || { echo "FAIL: sbatch not found: this check needs a running Slurm" >&2; exit 1; }
sinfo -h >/dev/null 2>&1 || { echo "FAIL: no Slurm controller answers (sinfo failed)" >&2; exit 1; }
WORK=${1:-$(mktemp -d "$PWD/slurm-bench-check.XXXXXX")}
mkdir -p "$WORK"
WORK=$(cd "$WORK" && pwd)
# The jobs find learnact on PATH: sbatch passes the submitting shell's environment on (--export=ALL).
export PATH="$(dirname "$LEARNACT"):$PATH"
# Offline: the scripted model, no key, no user configuration.
unset OPENAI_API_KEY
export XDG_CONFIG_HOME=/nonexistent-learnact-slurm-check
BENCH=(--env blockworld,gripper --methods act,learnact --model scripted --seeds 2)
WAIT_LIMIT=${WAIT_LIMIT:-900}

fail() { echo "FAIL: $*" >&2; exit 1; }
say() { echo "== $*"; }

# The job scripts, as a user writes them (the README's example with four tasks).
write_scripts() { # DIR
  cat > "$1/bench.sbatch" <<SH
#!/bin/bash
#SBATCH --job-name=learnact-bench
#SBATCH --array=0-3
#SBATCH --cpus-per-task=1
#SBATCH --output=logs/bench-%A_%a.out
learnact bench ${BENCH[*]} \\
  --shard \${SLURM_ARRAY_TASK_ID}/4 --runs-dir results/shard-\${SLURM_ARRAY_TASK_ID}
SH
  cat > "$1/merge.sbatch" <<'SH'
#!/bin/bash
#SBATCH --job-name=learnact-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=logs/merge-%j.out
learnact bench --merge table.md results/shard-*
SH
  mkdir -p "$1/logs"
}

# The state of a job (or of each task of an array), from the controller.
job_states() { scontrol show job -o "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 | sort | uniq | tr '\n' ' '; }

# Waits until a job (every task of an array) has ended; prints its states.
wait_ended() { # JOBID
  local waited=0 states
  while :; do
    states=$(job_states "$1")
    if [ -n "$states" ] && ! echo "$states" | grep -qE 'PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED'; then
      echo "$states"
      return
    fi
    [ "$waited" -lt "$WAIT_LIMIT" ] || fail "job $1 still not ended after ${WAIT_LIMIT}s (states: $states)"
    sleep 2
    waited=$((waited + 2))
  done
}

runs_done() { # SHARD_DIR
  [ -f "$1/bench.json" ] || { echo 0; return; }
  python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["runs"]))' "$1/bench.json"
}

say "Slurm: $(sinfo --version); node(s): $(sinfo -h -o '%N %c CPUs %T')"
say "learnact: $LEARNACT"
say "work folder: $WORK"

say "the unsharded bench (no scheduler): learnact bench ${BENCH[*]}"
mkdir -p "$WORK/whole"
(cd "$WORK/whole" && learnact bench "${BENCH[@]}" --runs-dir runs --out table.md > /dev/null 2> bench.log) || fail "the unsharded bench failed: $(tail -3 "$WORK/whole/bench.log")"
cat "$WORK/whole/table.md"

say "A: a 4-task array and an afterany merge"
A="$WORK/a"
mkdir -p "$A"
write_scripts "$A"
cd "$A"
jid=$(sbatch --parsable bench.sbatch)
mid=$(sbatch --parsable --dependency=afterany:"$jid" merge.sbatch)
echo "array job $jid, merge job $mid (afterany:$jid)"
states=$(wait_ended "$jid")
echo "array tasks: $states"
[ "$states" = "COMPLETED " ] || fail "array tasks ended as: $states ($(tail -3 logs/bench-"$jid"_*.out))"
states=$(wait_ended "$mid")
[ "$states" = "COMPLETED " ] || fail "merge job ended as $states: $(cat logs/merge-"$mid".out)"
for f in table.md table.csv table.json; do
  cmp "$A/$f" "$WORK/whole/$f" || fail "$f of the merged shards differs from the unsharded one"
  echo "$f: byte-identical to the unsharded bench's ($(wc -c < "$A/$f") bytes, sha256 $(sha256sum < "$A/$f" | cut -c1-16))"
done
grep -q 'picked up\|resuming' logs/bench-"$jid"_*.out && fail "a first run of a shard picked up runs it never made"
echo "shard 2's own table:"
cat "$A/results/shard-2/table.md"
grep -q '^Shard 2/4 of the bench' "$A/results/shard-2/table.md" || fail "shard 2's table does not say it is a shard"

say "B: task 2 cancelled part-way"
B="$WORK/b"
mkdir -p "$B"
write_scripts "$B"
cd "$B"
jid=$(sbatch --parsable bench.sbatch)
mid=$(sbatch --parsable --dependency=afterany:"$jid" merge.sbatch)
okid=$(sbatch --parsable --dependency=afterok:"$jid" merge.sbatch)
echo "array job $jid, merge job $mid (afterany), merge job $okid (afterok)"
waited=0
until [ "$(squeue -h -j "${jid}_2" -o %T 2>/dev/null)" = RUNNING ] && [ "$(runs_done results/shard-2)" -ge 1 ]; do
  [ "$(runs_done results/shard-2)" -lt 2 ] || fail "task 2 finished both its runs before it could be cancelled; run again"
  [ "$waited" -lt "$WAIT_LIMIT" ] || fail "task 2 never got to its second run"
  sleep 0.5
  waited=$((waited + 1))
done
scancel "${jid}_2"
echo "cancelled task ${jid}_2 after $(runs_done results/shard-2) of its 2 runs"
states=$(wait_ended "$jid")
echo "array tasks: $states"
echo "$states" | grep -q CANCELLED || fail "task 2 was not cancelled (states: $states)"
states=$(wait_ended "$mid")
echo "afterany merge job: $states"
cat logs/merge-"$mid".out
[ "$states" = "FAILED " ] || fail "the merge of an unfinished shard ended as $states"
grep -q "shard 2/4 (results/shard-2) is not finished: 1 of its 2 runs is missing" logs/merge-"$mid".out || fail "the merge did not name the unfinished shard"
[ ! -e table.md ] || fail "a refused merge wrote table.md"
reason=$(squeue -h -j "$okid" -o '%T %r')
echo "afterok merge job: $reason"
[ "$reason" = "PENDING DependencyNeverSatisfied" ] || fail "the afterok merge job is '$reason', not pending forever"
scancel "$okid"
rid=$(sbatch --parsable --array=2 bench.sbatch)
mid2=$(sbatch --parsable --dependency=afterok:"$rid" merge.sbatch)
echo "task 2 re-submitted alone as $rid, merge job $mid2 (afterok:$rid)"
states=$(wait_ended "$rid")
[ "$states" = "COMPLETED " ] || fail "the re-submitted task ended as $states"
log=logs/bench-"$rid"_2.out
cat "$log"
grep -q "finished earlier in results/shard-2/.*; picked up" "$log" || fail "the re-submitted task did not pick up its finished run"
if grep -q "resuming the unfinished run" "$log"; then
  resumed=$(grep -o "resuming the unfinished run in [^ ]*" "$log" | awk '{print $NF}')
  grep -q '"run_resumed"' "$resumed/events.jsonl" || fail "$resumed was not resumed from its events"
  echo "resumed: $resumed (its events.jsonl holds run_resumed)"
fi
states=$(wait_ended "$mid2")
[ "$states" = "COMPLETED " ] || fail "the second merge ended as $states: $(cat logs/merge-"$mid2".out)"
for f in table.md table.csv table.json; do
  cmp "$B/$f" "$WORK/whole/$f" || fail "$f after the re-submit differs from the unsharded one"
  echo "$f after the re-submit: byte-identical to the unsharded bench's"
done

say "C: missing, repeated and foreign shards (the folders of A)"
cd "$A"
refused() { # NEEDLE ARGS...
  local needle=$1 out
  shift
  if out=$(learnact bench --merge refused.md "$@" 2>&1); then fail "merge of $* was not refused"; fi
  echo "$out"
  echo "$out" | grep -qF "$needle" || fail "the refusal does not say '$needle'"
  [ ! -e refused.md ] || fail "a refused merge wrote refused.md"
}
refused "shard 2/4 of the bench over blockworld, gripper is missing" results/shard-0 results/shard-1 results/shard-3
refused "shard 1/4 is given twice: results/shard-1 and results/shard-1" results/shard-0 results/shard-1 results/shard-1 results/shard-2 results/shard-3
cp -r results/shard-1 results/copy-of-1
refused "shard 1/4 is given twice: results/shard-1 and results/copy-of-1" results/shard-0 results/shard-1 results/copy-of-1 results/shard-2 results/shard-3
fid=$(sbatch --parsable --wrap "learnact bench ${BENCH[*]} --samples 2 --shard 2/4 --runs-dir foreign/shard-2" --output=logs/foreign-%j.out)
states=$(wait_ended "$fid")
[ "$states" = "COMPLETED " ] || fail "the foreign shard's job ended as $states"
refused "foreign/shard-2 is a shard of another bench than results/shard-0 (samples per step: 2, not the default)" \
  results/shard-0 results/shard-1 foreign/shard-2 results/shard-3
mkdir -p waiting
refused "waiting holds no bench.json: no bench has started there" results/shard-0 results/shard-1 waiting results/shard-3

say "all checks passed"
