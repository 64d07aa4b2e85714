#!/usr/bin/env bash
# make test-cluster: the pipeline on a real workload manager. A one-node Slurm cluster (Debian's
# slurmctld, slurmd and munge, installed from env/packages-clients.txt) is started in a temporary
# directory: munged with a fresh key, the controller and the node daemon with their config, state,
# spool and logs there, on free ports of 127.0.0.1 (ProctrackType=proctrack/linuxproc,
# TaskPlugin=task/none, SelectType=select/cons_tres; job completions logged by jobcomp/filetxt).
# In a copy of the pipeline it runs
#     OMP_NUM_THREADS=1 make -j4 QUALITY=draft LAUNCH='srun -n1 -c1' fig-4 fig-6 fig-13 fig-1 fig-14
# (every task kind: sweep, critical, beads9, swim, flow, and the renders of fig 4 and fig 1 read
# what the cluster wrote), checks that every `snapdisk run` went through Slurm (one completed job
# named snapdisk per run in the job-completion log), reruns each run locally with the same
# arguments and compares the two outputs with h5diff (all but the root attributes wall_time_s and
# created). Every daemon it started is stopped by its pid, on success and on failure.
#   usage: tests/clients/cluster-check.sh SNAPDISK_BINARY
#   last line: "cluster: N runs through slurm, N identical to local, 0 failed"
set -uo pipefail
bin=$(readlink -f "${1:-bin/snapdisk}")
src=$(pwd)
T=$(mktemp -d "${TMPDIR:-/tmp}/sd_cluster_XXXXXX")
pids=()
stop() {
  # the daemons we started, by pid, newest first; then the directory
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    kill "${pids[i]}" 2>/dev/null
  done
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    for _ in $(seq 50); do kill -0 "${pids[i]}" 2>/dev/null || break; sleep 0.1; done
    kill -9 "${pids[i]}" 2>/dev/null
    wait "${pids[i]}" 2>/dev/null
  done
  [ -n "${SD_CLUSTER_KEEP:-}" ] && { echo "cluster: kept $T"; return; }
  rm -rf "$T"
}
trap stop EXIT
trap 'exit 130' INT TERM
fail() { echo "cluster: $*"; echo "cluster: 0 runs through slurm, 0 identical to local, 1 failed"; exit 1; }
# a daemon that did not come up: say which, and its own last words
refused() {
  echo "cluster: $1 did not start; the sandbox may refuse it. Its log ($2):"
  tail -n 15 "$2" 2>/dev/null | sed 's/^/  /'
  fail "$1 refused"
}
for p in munged mungekey slurmctld slurmd srun scontrol h5diff; do
  command -v "$p" > /dev/null || fail "$p not found (make test-cluster installs env/packages-clients.txt)"
done

# -- munge: a fresh key, its own socket ---------------------------------------------------------
mkdir -p "$T/munge" && chmod 700 "$T/munge"
mungekey -c -k "$T/munge/munge.key" > /dev/null 2>&1 || dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 2> /dev/null
chmod 600 "$T/munge/munge.key"
sock=$T/munge/munge.socket
munged -F -f -S "$sock" --key-file="$T/munge/munge.key" --pid-file="$T/munge/munged.pid" \
  --log-file="$T/munge/munged.log" --seed-file="$T/munge/munged.seed" > "$T/munge/stdout" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$sock" ] && break; kill -0 "${pids[-1]}" 2>/dev/null || break; sleep 0.1; done
[ -S "$sock" ] || { cat "$T/munge/stdout" >> "$T/munge/munged.log"; refused munged "$T/munge/munged.log"; }

# -- slurm: controller and node daemon on free loopback ports ----------------------------------
read -r pc pd <<< "$(/usr/bin/python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')"
host=$(hostname -s)
node=$(slurmd -C | head -1)
mkdir -p "$T/state" "$T/spool" "$T/log"
cat > "$T/slurm.conf" <<EOF
ClusterName=sdtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$pc
SlurmdPort=$pd
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$T/log/jobcomp.txt
MpiDefault=none
ReturnToService=2
SlurmdTimeout=60
InactiveLimit=0
KillWait=5
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$T/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" > "$T/log/slurmctld.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do scontrol ping 2>/dev/null | grep -q UP && break; kill -0 "${pids[-1]}" 2>/dev/null || break; sleep 0.1; done
scontrol ping 2>/dev/null | grep -q UP || { cat "$T/log/slurmctld.out" >> "$T/log/slurmctld.log"; refused slurmctld "$T/log/slurmctld.log"; }
slurmd -D -f "$SLURM_CONF" > "$T/log/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 150); do sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && break; kill -0 "${pids[-1]}" 2>/dev/null || break; sleep 0.2; done
sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)' || { cat "$T/log/slurmd.out" >> "$T/log/slurmd.log"; refused slurmd "$T/log/slurmd.log"; }
echo "cluster: one-node Slurm up in $T (slurmctld :$pc, slurmd :$pd, munged $sock): $(sinfo -h -o '%P %D %c %T')"
srun -n1 -c1 true || fail "srun true failed"

# -- the pipeline in a copy, its runs through srun ---------------------------------------------
mkdir -p "$T/tree/bin"
(cd "$src" && tar -cf - --exclude='figures/*/draft' --exclude='figures/*/paper' Makefile src/build.mk paper/paper.mk tests/tests.mk figures data/published.tsv) | tar -xf - -C "$T/tree"
cp "$bin" "$T/tree/bin/snapdisk"
targets="fig-4 fig-6 fig-13 fig-1 fig-14"
t0=$(date +%s)
(cd "$T/tree" && OMP_NUM_THREADS=1 make -j4 -o bin/snapdisk QUALITY=draft LAUNCH='srun -n1 -c1' $targets) > "$T/make.log" 2>&1
mk=$?
echo "cluster: OMP_NUM_THREADS=1 make -j4 QUALITY=draft LAUNCH='srun -n1 -c1' $targets: exit $mk in $(( $(date +%s) - t0 )) s"
[ $mk -eq 0 ] || { tail -n 20 "$T/make.log"; fail "make failed"; }
grep '^srun -n1 -c1 ./bin/snapdisk run ' "$T/make.log" | sed 's/^srun -n1 -c1 //' > "$T/runs.txt"
n=$(wc -l < "$T/runs.txt")
# every run a completed Slurm job of its own (jobcomp/filetxt: one line per job)
sleep 1
jobs=$(grep -c " Name=snapdisk JobState=COMPLETED .*WorkDir=$T/tree " "$T/log/jobcomp.txt" 2>/dev/null || true)
other=$(grep ' Name=snapdisk ' "$T/log/jobcomp.txt" 2>/dev/null | grep -vc 'JobState=COMPLETED' || true)
echo "cluster: $n snapdisk runs in make's log, $jobs completed Slurm jobs named snapdisk, ${other:-0} not completed"

# -- each output against a local run of the same command ---------------------------------------
same=0; failed=0
strip() { cp "$1" "$2" && /usr/bin/python3 -c 'import h5py, sys
f = h5py.File(sys.argv[1], "r+")
for a in ("wall_time_s", "created"):
    if a in f.attrs: del f.attrs[a]' "$2"; }
mkdir -p "$T/local"
while read -r line; do
  out=$(sed -n 's/.* -o \([^ ]*\).*/\1/p' <<< "$line")
  loc=$T/local/$(basename "$out")
  # shellcheck disable=SC2086
  (cd "$T/tree" && OMP_NUM_THREADS=1 ${line/ -o $out / -o $loc } --quiet) > "$T/local/log" 2>&1 ||
    { echo "cluster: local run failed: $line"; failed=$((failed + 1)); continue; }
  strip "$T/tree/$out" "$T/a.h5" && strip "$loc" "$T/b.h5" || { failed=$((failed + 1)); continue; }
  if h5diff "$T/a.h5" "$T/b.h5" > "$T/diff.txt" 2>&1; then
    same=$((same + 1))
  else
    echo "cluster: $out differs from the local run: $(head -3 "$T/diff.txt" | tr '\n' ' ')"
    failed=$((failed + 1))
  fi
done < "$T/runs.txt"
if [ "$jobs" -ne "$n" ] || [ "$n" -eq 0 ]; then
  echo "cluster: $n runs but $jobs Slurm jobs: not every run went through Slurm"
  failed=$((failed + 1))
fi
for f in fig-4 fig-6 fig-13 fig-1 fig-14; do
  [ -s "$T/tree/figures/$f/draft/$f.png" ] || { echo "cluster: figures/$f/draft/$f.png missing"; failed=$((failed + 1)); }
done
echo "cluster: $jobs runs through slurm, $same identical to local, $failed failed"
[ "$failed" -eq 0 ]
