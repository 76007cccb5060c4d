#!/bin/bash
# What the X sessions share (window_session.sh, keyboard_session.sh; run inside xvfb-run, need
# xdotool): start shadestep-view on a scene with its output in OUT/log.txt, wait for its window
# and focus it; fail with one line in the log; after Ctrl+Q, wait for the app to end and log
# "exit CODE". Sourced, not run. Sets: out (the output folder), pid (the app's), w (its window).
#   x_session_start NAME VIEW SCENE OUT [ARGS...]   ARGS go to the app after --screenshot-dir OUT
#   fail MESSAGE...                                   "NAME: MESSAGE" in the log, the app killed, exit 1
#   x_session_wait_exit                               after Ctrl+Q: the app ended within 60 s
#   x_session_wait_for FILE MESSAGE...                FILE appears within 60 s, else fail MESSAGE
#   x_session_wait_pngs N MESSAGE...                  at least N screenshots in OUT within 60 s, else fail
# (Waiting for what a key writes, not a fixed time: on a loaded machine a fixed sleep can end
# before the app has handled the keys, and the session then checks a file that is not there yet.)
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

x_session_wait_for() {
  local file=$1 i
  shift
  for ((i = 0; i < 600; i++)); do
    [ -e "$file" ] && return 0
    sleep 0.1
  done
  fail "$* (no $file after 60 s)"
}

x_session_wait_pngs() {
  local want=$1 i n=0
  shift
  for ((i = 0; i < 600; i++)); do
    n=$(find "$out" -maxdepth 1 -name '*.png' | wc -l)
    [ "$n" -ge "$want" ] && return 0
    sleep 0.1
  done
  fail "$* ($n of $want screenshots after 60 s)"
}
