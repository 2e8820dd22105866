#!/bin/sh
# SPDX-License-Identifier: MIT
# The farm on a real Slurm (docs/farm.md): starts munged, slurmctld and slurmd on this machine
# (a one-node cluster in a temporary folder, no systemd), submits a 4-frame animation and an
# 8-tile frame with scripts/farm/slurm-submit.sh, compares every output with a local render bit
# for bit, cancels a running task and shows that resubmitting renders only what is missing,
# then stops the daemons it started (by their process ids) and removes its files.
# Needs root and the Debian packages slurm-wlm and munge (scripts/setup.sh). Bounded: every
# wait gives up after at most 90 s. Ends with "N passed, N failed".
set -u
CLI=${LC_CLI:?LC_CLI must name the lucerna binary}
SRC=${LC_SOURCE_DIR:?LC_SOURCE_DIR must name the source tree}
case $CLI in /*) ;; *) CLI=$(pwd)/$CLI ;; esac
SUBMIT=$SRC/scripts/farm/slurm-submit.sh
PASS=0
FAIL=0
ok() { PASS=$((PASS + 1)); }
bad() { FAIL=$((FAIL + 1)); echo "FAIL: $*" >&2; }
check() { desc=$1; shift; if "$@"; then ok; else bad "$desc"; fi; }

for p in /usr/sbin/munged /usr/sbin/slurmctld /usr/sbin/slurmd /usr/bin/sbatch; do
    [ -x $p ] || { echo "FAIL: $p is missing: run scripts/setup.sh (slurm-wlm, munge)" >&2; echo "0 passed, 1 failed"; exit 1; }
done
[ "$(id -u)" = 0 ] || { echo "FAIL: the one-node Slurm runs its daemons as root" >&2; echo "0 passed, 1 failed"; exit 1; }

T=$(mktemp -d "${TMPDIR:-/tmp}/lc_slurm.XXXXXX") || exit 1
PIDS=""
cleanup() {
    for p in $PIDS; do kill "$p" 2>/dev/null; done
    for p in $PIDS; do
        i=0
        while kill -0 "$p" 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
        kill -9 "$p" 2>/dev/null
    done
    rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 1' HUP INT TERM
cd "$T" || exit 1
mkdir state spool out
H=$(hostname -s)
# Ports of this run only (a run killed earlier may still hold its own).
PORT=$((20000 + ($$ % 10000) * 2))

dd if=/dev/urandom of=munge.key bs=1024 count=1 2>/dev/null
chmod 400 munge.key
/usr/sbin/munged -F --key-file="$T/munge.key" --socket="$T/munge.sock" --pid-file="$T/munged.pid" \
    --log-file="$T/munged.log" --seed-file="$T/munge.seed" -f >munged.out 2>&1 &
PIDS="$PIDS $!"
cat >slurm.conf <<CONF
ClusterName=lctest$$
SlurmctldHost=$H
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
AuthType=auth/munge
AuthInfo=socket=$T/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
InactiveLimit=0
MinJobAge=300
KillWait=5
NodeName=$H CPUs=2 RealMemory=1000 State=UNKNOWN
PartitionName=lctest Nodes=$H Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"
i=0
while [ ! -S munge.sock ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
/usr/sbin/slurmctld -D -f "$SLURM_CONF" >slurmctld.out 2>&1 &
PIDS="$PIDS $!"
/usr/sbin/slurmd -D -f "$SLURM_CONF" >slurmd.out 2>&1 &
PIDS="$PIDS $!"

# wait_for SECONDS COMMAND...: polls every 0.2 s until the command succeeds.
wait_for() {
    n=$(($1 * 5)); shift
    while [ $n -gt 0 ]; do "$@" && return 0; sleep 0.2; n=$((n - 1)); done
    return 1
}
node_idle() { sinfo -h -o %T 2>/dev/null | grep -q idle; }
queue_empty() { [ -z "$(squeue -h 2>/dev/null)" ] && squeue >/dev/null 2>&1; }
check "the one-node Slurm comes up (node idle)" wait_for 60 node_idle

# The example scene, small, its lamp moving along x over frames 1..4 (Bezier).
sed 's/^render:$/render:\n  frame_start: 1\n  frame_end: 4/' "$SRC/examples/receding-spheres.yaml" >anim.yaml
cat >>anim.yaml <<'YAML'
animation:
  - id_root: OBJECT
    id: Lamp
    fcurves:
      - data_path: location
        index: 0
        keyframes:
          - {co: [1, 3], handle_left: [0, 3], handle_right: [2, 3]}
          - {co: [4, -6], handle_left: [3, -6], handle_right: [5, -6]}
YAML
SMALL="--set render.resolution_percentage=20"

# 1. A 4-frame animation as a job array, at most 2 tasks at once.
J=$("$SUBMIT" --lucerna "$CLI" --throttle 2 --frames 1-4 anim.yaml out/anim/f-####.exr -- $SMALL)
check "sbatch gave a job id ($J)" test -n "$J"
check "the animation job finishes" wait_for 90 queue_empty
"$CLI" render anim.yaml --frames 1-4 -o local/f-####.exr $SMALL 2>/dev/null
for f in 0001 0002 0003 0004; do
    check "frame $f from Slurm = local render" cmp -s out/anim/f-$f.exr local/f-$f.exr
done
check "per-task logs" test "$(ls out/anim/logs/lucerna-${J}_*.log 2>/dev/null | wc -l)" = 4
check "frames differ (the lamp moves)" sh -c '! cmp -s local/f-0001.exr local/f-0004.exr'

# 2. One frame in 8 tiles, merged by a dependent job.
J=$("$SUBMIT" --lucerna "$CLI" --tiles 8 --frame 2 anim.yaml out/big/frame2.exr -- $SMALL | tr '\n' ' ')
check "tiles: two job ids (array, merge) ($J)" test "$(echo $J | wc -w)" = 2
check "the tile and merge jobs finish" wait_for 90 queue_empty
check "merged frame 2 = local frame 2" cmp -s out/big/frame2.exr local/f-0002.exr
check "8 tiles were rendered" test "$(ls out/big/frame2.exr.tiles/*.exr | wc -l)" = 8

# 3. A task cancelled while it renders; a resubmission renders only the missing frame.
SLOW="--set render.resolution_percentage=100 --set render.antialiasing_samples=16"
J=$("$SUBMIT" --lucerna "$CLI" --throttle 1 --frames 1-4 anim.yaml out/kill/f-####.png -- $SLOW)
task_running() { squeue -h -t R -j "${J}_1" 2>/dev/null | grep -q .; }
check "task 1 starts" wait_for 90 task_running
scancel "${J}_1"
check "the rest of the array finishes" wait_for 90 queue_empty
check "the cancelled frame is missing (and no half-written file)" test ! -e out/kill/f-0002.png
check "no temporary file left" test -z "$(ls -A out/kill | grep '^\.')"
check "the other frames are there" test -f out/kill/f-0001.png -a -f out/kill/f-0003.png -a -f out/kill/f-0004.png
J2=$("$SUBMIT" --lucerna "$CLI" --frames 1-4 anim.yaml out/kill/f-####.png -- $SLOW)
check "the resubmission finishes" wait_for 90 queue_empty
check "the resubmission skipped 3 frames" test "$(grep -l 'exists, skipped' out/kill/logs/lucerna-${J2}_*.log | wc -l)" = 3
"$CLI" render anim.yaml --frame 2 -o local/k-####.png $SLOW 2>/dev/null
check "the completed frame 2 = local render" cmp -s out/kill/f-0002.png local/k-0002.png

echo "$PASS passed, $FAIL failed"
[ "$FAIL" -eq 0 ]
