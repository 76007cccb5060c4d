#!/bin/bash
# What the X sessions share (window_session.sh, keyboard_session.sh; run inside xvfb-run, need
# xdotool): start shadestep-view on a scene with its output in OUT/log.txt, wait for its window
# and focus it; fail with one line in the log; after Ctrl+Q, wait for the app to end and log
# "exit CODE". Sourced, not run. Sets: out (the output folder), pid (the app's), w (its window).
#   x_session_start NAME VIEW SCENE OUT [ARGS...]   ARGS go to the app after --screenshot-dir OUT
#   fail MESSAGE...                                   "NAME: MESSAGE" in the log, the app killed, exit 1
#   x_session_wait_exit                               after Ctrl+Q: the app ended within 60 s
x_session_start() {
  x_session_name=$1 out=$4
  local view=$2 scene=$3
  shift 4
  "$view" "$scene" --screenshot-dir "$out" "$@" > "$out/log.txt" 2>&1 &
  pid=$!
  w=$(timeout 60 xdotool search --sync --onlyvisible --name '^shadestep - ' | head -1)
  [ -n "$w" ] || fail "no shadestep window appeared"
  xdotool windowfocus --sync "$w" || fail "cannot focus the window"
}

fail() { echo "$x_session_name: $*" >> "$out/log.txt"; kill "$pid" 2>/dev/null; exit 1; }

x_session_wait_exit() {
  timeout 60 tail --pid="$pid" -f /dev/null || fail "Ctrl+Q did not end the app"
  wait "$pid"
  echo "exit $?" >> "$out/log.txt"
}
