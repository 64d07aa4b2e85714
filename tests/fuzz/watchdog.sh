#!/bin/bash
# Kill fork-mode fuzzing children that have stopped using CPU (make fuzz-h5 runs this beside the fuzzer).
#
#     bash tests/fuzz/watchdog.sh PARENT_PID [IDLE_SECONDS]
#
# libFuzzer's timeout handler runs in a signal handler and allocates; when the alarm interrupts an
# allocation inside AddressSanitizer's allocator, the child can deadlock on the allocator's lock
# (seen: a child asleep in __sanitizer::FutexWait under SizeClassAllocator64::GetFromAllocator for
# 30 minutes, one of two fork slots lost). Such a child never exits by itself. Every 5 s this script
# looks at each fuzz_h5 process below PARENT_PID and kills (SIGKILL) one whose CPU time has not moved
# for IDLE_SECONDS (default 20); the fork-mode parent counts it as a crash and starts a new job.
# It ends when PARENT_PID does.
parent=${1:?usage: watchdog.sh PARENT_PID [IDLE_SECONDS]}
idle=${2:-20}
declare -A last_cpu last_change
while kill -0 "$parent" 2> /dev/null; do
    now=$(date +%s)
    for p in $(pgrep -x fuzz_h5 | grep -vx "$parent"); do
        [ -r "/proc/$p/stat" ] || continue
        # fields 14 and 15 of /proc/PID/stat: user and system time in clock ticks (after the
        # parenthesised command name, which may hold spaces)
        cpu=$(sed 's/^.*) //' "/proc/$p/stat" 2> /dev/null | awk '{print $12 + $13}')
        [ -n "$cpu" ] || continue
        if [ "${last_cpu[$p]}" != "$cpu" ]; then
            last_cpu[$p]=$cpu
            last_change[$p]=$now
        elif [ $((now - ${last_change[$p]})) -ge "$idle" ]; then
            echo "watchdog: fuzz_h5 child $p used no CPU for ${idle} s (deadlocked): killed" >&2
            kill -9 "$p" 2> /dev/null
            unset "last_cpu[$p]" "last_change[$p]"
        fi
    done
    sleep 5
done
