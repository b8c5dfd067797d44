#!/bin/sh
# start_then_stop.sh OUT COMMAND...: runs COMMAND in the background with its stdout in OUT and
# stderr in OUT.err, waits (at most 10 s) until OUT has a line "endpoint ...", then stops it with
# SIGTERM like a container runtime does. Exit status: COMMAND's, or 124 if it never got that far
# (then it is killed, and its stderr is copied to ours).
set -u
out=$1
shift
"$@" > "$out" 2> "$out.err" &
pid=$!
tries=0
until grep -q '^endpoint ' "$out" 2>/dev/null; do
  if ! kill -0 "$pid" 2>/dev/null || [ "$tries" -ge 200 ]; then
    kill -KILL "$pid" 2>/dev/null
    wait "$pid"
    cat "$out.err" >&2
    exit 124
  fi
  sleep 0.05
  tries=$((tries + 1))
done
kill -TERM "$pid"
wait "$pid"
