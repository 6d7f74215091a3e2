#!/usr/bin/env bash
# A throw-away one-node SLURM cluster (munged + slurmctld + slurmd on this
# host) for tests that submit real jobs with sbatch.
#
#   one_node_cluster.sh start DIR   start the daemons; print the client env
#   one_node_cluster.sh stop DIR    stop exactly the daemons `start DIR` started
#
# Needs Debian's packages (no recommends needed):
#   apt-get install -y --no-install-recommends slurmctld slurmd slurm-client munge
#
# Everything lives under DIR: munge key and socket, slurm.conf, state and spool
# directories, logs, pid files. Nothing under /etc is read or written: clients
# find the cluster through SLURM_CONF, and slurm.conf's AuthInfo=socket= points
# every SLURM component (clients, slurmctld, slurmd, slurmstepd) at our own
# munged socket, so a system munged/slurm (if any) is neither used nor touched.
#
# `start` prints, on stdout and nothing else, the environment a client needs:
#     eval "$(tests/slurm/one_node_cluster.sh start "$dir")"   # sets SLURM_CONF
# (the same lines are kept in DIR/env.sh). Progress and errors go to stderr.
#
# Exit status of start: 0 when the node is idle and accepts jobs; 77 (the
# "skipped" status of ctest and automake) when the packages are missing or the
# daemons cannot start or the node does not become idle within
# ONE_NODE_CLUSTER_TIMEOUT seconds (default 30) -- with a loud message and the
# tail of the daemon logs, and with whatever it had started stopped again;
# 2 for bad usage; 1 when DIR already has running daemons.
#
# Environment knobs:
#   ONE_NODE_CLUSTER_TIMEOUT  seconds to wait for the node to become idle (30)
#   ONE_NODE_CLUSTER_PORT     first TCP port to try for slurmctld; slurmd gets
#                             the next one (6817; the first free pair at or
#                             above it is used, so two clusters can coexist)
#   ONE_NODE_CLUSTER_CPUS     CPUs of the node (default: nproc)
#
# DIR must be reachable by every user (o+x on DIR and all its parents): munged
# refuses a socket in a directory that is not, so `start` makes DIR itself 0755
# and fails (77) loudly if a parent is closed (e.g. a DIR under /root).
set -euo pipefail

prog=$(basename "$0")
# munged, slurmctld and slurmd live in /usr/sbin, which a non-root PATH lacks.
PATH=$PATH:/usr/sbin:/sbin
say() { printf '%s: %s\n' "$prog" "$*" >&2; }

# A loud, unmistakable skip message: tests turn exit 77 into "skipped", and a
# skipped SLURM test must not pass silently for a green one.
skip() {
    {
        echo "**********************************************************************"
        echo "*** $prog: SKIP: one-node SLURM cluster NOT available"
        echo "*** reason: $*"
        echo "*** tests that need SLURM will be SKIPPED, not run"
        echo "**********************************************************************"
    } >&2
    exit 77
}

usage() {
    echo "usage: $prog start DIR | stop DIR" >&2
    exit 2
}

[ $# -eq 2 ] || usage
cmd=$1
[ -n "$2" ] || usage
mkdir -p -- "$2"
dir=$(cd -- "$2" && pwd -P)   # absolute: it goes into slurm.conf and pid files

conf=$dir/etc/slurm.conf
run=$dir/run                  # sockets and pid files (must be o+x for munged)
log=$dir/log

# The daemons and the pid files `start` writes for them ($! of each launch,
# which is the daemon itself since it runs in the foreground: -F / -D).
daemons=(slurmd slurmctld munged)

# True if PID exists and is not a zombie. kill -0 is not enough: the daemons'
# parent is PID 1 once start's shell has exited, and a PID 1 that is not an
# init (a container's) may reap late or never.
alive() {
    local line rest
    read -r line 2>/dev/null <"/proc/$1/stat" || return 1
    rest=${line##*) }
    [ "${rest%% *}" != Z ]
}

# The pid in DIR/run/NAME.pid if that process is alive and still is NAME
# (guards against a recycled pid after a crash or a reboot).
live_pid() {
    local name=$1 pidfile=$run/$1.pid pid comm
    [ -s "$pidfile" ] || return 1
    pid=$(cat "$pidfile")
    [[ $pid =~ ^[0-9]+$ ]] || return 1
    read -r comm 2>/dev/null <"/proc/$pid/comm" || return 1
    # /proc/PID/comm is cut to 15 characters; slurmd/slurmctld/munged fit.
    # Debian installs slurmd as slurmd-wlm (via alternatives), hence the glob.
    [[ $comm == "$name"* ]] || return 1
    alive "$pid" || return 1
    echo "$pid"
}

# slurmstepd processes (one per running job step) that belong to this cluster.
# Their environment and command line are overwritten by their process title
# ("slurmstepd: [1.batch]"), but each keeps DIR/log/slurmd.log open.
# After a clean scancel there are none; this only sweeps up after a hard stop.
our_stepds() {
    local p c f
    for p in /proc/[0-9]*; do
        # `read`, not $(cat ...): a fork per process would take seconds.
        c=
        read -r c 2>/dev/null <"$p/comm" || true
        [ "$c" = slurmstepd ] || continue
        for f in "$p"/fd/*; do
            if [ "$(readlink "$f" 2>/dev/null)" = "$log/slurmd.log" ]; then
                echo "${p#/proc/}"
                break
            fi
        done
    done
}

# All descendants of the pids given (from the ppid field of /proc/PID/stat;
# the comm field before it may contain blanks, hence "after the last ')'").
descendants() {
    local p line rest ppid pid
    local -A kids=()
    for p in /proc/[0-9]*; do
        line=
        read -r line 2>/dev/null <"$p/stat" || continue
        rest=${line##*) }                # "S PPID ..."
        rest=${rest#* }
        ppid=${rest%% *}
        kids[$ppid]+=" ${p#/proc/}"
    done
    local todo=("$@")
    while [ ${#todo[@]} -gt 0 ]; do
        pid=${todo[0]}
        todo=("${todo[@]:1}")
        for p in ${kids[$pid]:-}; do
            echo "$p"
            todo+=("$p")
        done
    done
}

# Send SIG to the pids given, then wait up to SECS for all of them to be gone.
# They are not our children (start's shell has exited), so poll instead of wait.
kill_and_wait() {
    local sig=$1 secs=$2 pid deadline
    shift 2
    [ $# -gt 0 ] || return 0
    kill "-$sig" "$@" 2>/dev/null || true
    deadline=$((SECONDS + secs))
    while [ $SECONDS -lt $deadline ]; do
        local any=0
        for pid in "$@"; do
            if alive "$pid"; then any=1; fi
        done
        [ $any -eq 1 ] || return 0
        sleep 0.2
    done
    return 1
}

do_stop() {
    local name pid pids=()
    # Cancel every job first while slurmctld and slurmd are still up, so that
    # slurmstepd kills the job processes properly (proctrack/linuxproc) and
    # nothing from this cluster outlives it. Jobs may need a few seconds.
    # Without slurmd no job can be cancelled (the sweep below handles that).
    if live_pid slurmctld >/dev/null && live_pid slurmd >/dev/null &&
        [ -f "$conf" ]; then
        SLURM_CONF=$conf scancel --full --partition=debug 2>/dev/null || true
        local deadline=$((SECONDS + 15))
        while [ $SECONDS -lt $deadline ]; do
            # Only unfinished jobs: finished ones stay listed for MinJobAge.
            [ -z "$(SLURM_CONF=$conf squeue -h -t PD,CF,R,S,CG,SO -o %i \
                2>/dev/null | head -1)" ] && [ -z "$(our_stepds)" ] && break
            sleep 0.3
        done
    fi
    for name in "${daemons[@]}"; do
        if pid=$(live_pid "$name"); then pids+=("$pid"); fi
    done
    # SIGTERM to all three at once: with no job left none needs another (each
    # takes ~2 s to exit, so one after the other would triple that). Each saves
    # its state and removes its own pid file and socket. SIGKILL only for one
    # that has not exited after 15 s.
    if ! kill_and_wait TERM 15 "${pids[@]}"; then
        say "daemons ignored SIGTERM for 15 s: SIGKILL"
        kill_and_wait KILL 5 "${pids[@]}" || say "some of ${pids[*]} survived SIGKILL"
    fi
    for name in "${daemons[@]}"; do rm -f "$run/$name.pid"; done
    # Step daemons orphaned by a slurmd that was killed mid-job, and the job
    # processes under them (nobody is left to cancel those properly).
    local stepds
    stepds=$(our_stepds)
    if [ -n "$stepds" ]; then
        say "killing leftover slurmstepd $stepds and their job processes"
        # shellcheck disable=SC2086  # lists of pids
        kill_and_wait KILL 5 $stepds $(descendants $stepds) || true
    fi
    say "stopped ${pids[*]:-nothing (no daemon was running)} in $dir"
}

# First port P >= $1 such that P and P+1 are both free on 127.0.0.1 (a
# successful connect means something listens there). There is a race with
# other programs binding in between; the daemons then fail to bind and start
# reports it.
free_port_pair() {
    local p=$1 tries=0
    while [ $tries -lt 50 ]; do
        if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null &&
            ! (exec 3<>"/dev/tcp/127.0.0.1/$((p + 1))") 2>/dev/null; then
            echo "$p"
            return 0
        fi
        p=$((p + 2))
        tries=$((tries + 1))
    done
    return 1
}

# Print the last lines of every daemon's output so a CI log shows why start
# failed. In the foreground (-F/-D) each daemon logs to stderr, i.e. NAME.out,
# also what it says before it opens its log file (a bad slurm.conf, a bind).
dump_logs() {
    local f
    for f in "$log"/*.out; do
        [ -s "$f" ] || continue
        echo "----- last lines of $f -----" >&2
        tail -n 25 "$f" >&2
    done
}

# Start failed: stop what we started (the caller gets no usable cluster and
# may not call stop), show the logs, and skip.
fail_start() {
    dump_logs
    do_stop 2>/dev/null || true
    skip "$*"
}

# Launch daemon NAME with the given command line in the foreground mode of the
# daemon, in the background of this shell, recording its pid. Standard streams
# go to a file: a daemon holding the caller's stdout would make
# `eval "$(... start DIR)"` hang until the daemon exits.
launch() {
    local name=$1
    shift
    "$@" </dev/null >>"$log/$name.out" 2>&1 &
    echo $! >"$run/$name.pid"
}

# Wait up to SECS for daemon NAME's socket/port to appear (the test command is
# $3...), failing early if the daemon died.
wait_for() {
    local name=$1 secs=$2 deadline
    shift 2
    deadline=$((SECONDS + secs))
    until "$@" >/dev/null 2>&1; do
        live_pid "$name" >/dev/null || fail_start "$name exited during startup (see its log above)"
        [ $SECONDS -lt $deadline ] || fail_start "$name not ready after ${secs} s"
        sleep 0.2
    done
}

do_start() {
    local bin name
    for bin in munged slurmctld slurmd sinfo sbatch scontrol squeue scancel; do
        command -v "$bin" >/dev/null ||
            skip "'$bin' not found: apt-get install -y --no-install-recommends slurmctld slurmd slurm-client munge"
    done
    for name in "${daemons[@]}"; do
        if pid=$(live_pid "$name"); then
            say "$name already runs for $dir (pid $pid): '$prog stop $dir' first"
            exit 1
        fi
    done

    # munged insists that every directory above its socket is o+x for all
    # (clients of every user must reach it); mktemp -d makes DIR 0700.
    chmod 0755 "$dir"
    local d=$dir
    while [ "$d" != / ]; do
        d=$(dirname "$d")
        [ -x "$d" ] && [ "$(( 0$(stat -c %a "$d") & 1 ))" -eq 1 ] ||
            skip "munged needs o+x on every parent of DIR, and $d lacks it: use a DIR under /tmp"
    done
    # munge/ holds the key and PRNG seed: munged wants them private (0700).
    mkdir -p "$dir/munge" "$dir/etc" "$run" "$log" "$dir/state/slurmctld" \
        "$dir/spool/slurmd"
    chmod 0700 "$dir/munge"
    chmod 0755 "$run" "$log"

    # A fresh key per cluster (kept across a stop/start of the same DIR).
    local key=$dir/munge/munge.key
    if [ ! -s "$key" ]; then
        if command -v mungekey >/dev/null; then
            mungekey --create --keyfile="$key" 2>>"$log/munged.out" ||
                skip "mungekey could not create $key"
        else
            # munge < 0.5.14 has no mungekey; munged accepts any 32+ bytes.
            dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
        fi
    fi
    chmod 0600 "$key"

    local host cpus mem_mb port
    # slurmctld refuses to run unless SlurmctldHost names this host (it
    # compares with gethostname), and slurmd looks its NodeName up the same
    # way; NodeAddr/the "(addr)" part make all traffic go over loopback, so
    # the host name need not resolve.
    host=$(hostname -s)
    cpus=${ONE_NODE_CLUSTER_CPUS:-$(nproc)}
    # RealMemory: without it the node has 1 MB and any sbatch --mem=... is
    # rejected; 90% of MemTotal leaves room for the OS.
    mem_mb=$(awk '/^MemTotal:/ {printf "%d", $2 / 1024 * 0.9}' /proc/meminfo)
    port=$(free_port_pair "${ONE_NODE_CLUSTER_PORT:-6817}") ||
        fail_start "no free pair of TCP ports from ${ONE_NODE_CLUSTER_PORT:-6817} on"

    cat >"$conf" <<EOF
# Written by $prog for a one-node test cluster in $dir.
ClusterName=oneNode
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
# Everything runs as the user who started it (root on CI): no slurm user, no
# chown of state directories, and root may submit.
SlurmUser=$(id -un)
SlurmdUser=$(id -un)

# Our own munged, not /run/munge/munge.socket.2 (used by the clients too,
# since they read this file through SLURM_CONF).
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$run/munge.socket

StateSaveLocation=$dir/state/slurmctld
SlurmdSpoolDir=$dir/spool/slurmd
SlurmctldPidFile=$run/slurmctld.daemon.pid
SlurmdPidFile=$run/slurmd.daemon.pid
SlurmctldLogFile=$log/slurmctld.log
SlurmdLogFile=$log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# An empty plugin stack: the default is one next to this file; say so.
PlugStackConfig=$dir/etc/plugstack.conf

# No cgroups (none may be writable in a container): processes are tracked by
# parent pid, tasks are not bound to CPUs.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
# CPUs are the consumable resource (memory is not enforced).
SelectTypeParameters=CR_CPU
MpiDefault=none
# Debian ships no mail program; the default /bin/mail only logs an error.
MailProg=/bin/true

# No slurmdbd: sacct does not work. Finished jobs stay visible to squeue -t all
# and scontrol show job for MinJobAge seconds, and every finished job (also a
# cancelled one that never ran) gets a line in JobCompLoc for good.
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$log/jobcomp.log
MinJobAge=300

# A job whose dependency can never be satisfied (afterok on a failed job) is
# cancelled at once instead of pending forever with DependencyNeverSatisfied.
DependencyParameters=kill_invalid_depend
# Schedule at the next tick (slurmctld's main scheduler runs at most once a
# second) after each submission and completion: the default
# batch_sched_delay=3 lets a batch job wait up to 3 s. Backfill (bf_interval
# 30 s) is left alone: on one node the main scheduler starts everything.
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
# A job that can never run here (more CPUs or memory than the node has) is
# rejected by sbatch instead of pending forever (Reason=PartitionConfig).
EnforcePartLimits=ALL
# Jobs killed by scancel are gone within seconds, not the default 30.
KillWait=2
# The node comes back by itself when slurmd restarts (a stop/start of DIR).
ReturnToService=2
# The configured CPUs/memory are what counts, even if slurmd finds other
# hardware (a container, or ONE_NODE_CLUSTER_CPUS): the node is not drained.
SlurmdParameters=config_overrides

NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
    : >"$dir/etc/plugstack.conf"
    export SLURM_CONF=$conf

    say "starting munged, slurmctld, slurmd in $dir (ports $port, $((port + 1)), $cpus CPUs)"
    launch munged munged --foreground \
        --key-file="$key" --socket="$run/munge.socket" \
        --pid-file="$run/munged.daemon.pid" --seed-file="$dir/munge/munged.seed"
    wait_for munged 10 test -S "$run/munge.socket"

    launch slurmctld slurmctld -D -f "$conf"
    wait_for slurmctld 20 scontrol ping
    launch slurmd slurmd -D -f "$conf" -N "$host"

    # The node is usable once slurmctld has it idle (slurmd registered).
    local timeout=${ONE_NODE_CLUSTER_TIMEOUT:-30} deadline state=
    deadline=$((SECONDS + timeout))
    while :; do
        for name in "${daemons[@]}"; do
            live_pid "$name" >/dev/null || fail_start "$name exited during startup (see its log above)"
        done
        state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
        [ "$state" = idle ] && break
        [ $SECONDS -lt $deadline ] ||
            fail_start "node $host is '${state:-unknown}', not idle, after $timeout s"
        sleep 0.3
    done

    printf 'export SLURM_CONF=%q\n' "$conf" | tee "$dir/env.sh"
    say "node $host idle; stop with: $prog stop $dir"
}

case $cmd in
start) do_start ;;
stop) do_stop ;;
*) usage ;;
esac
