#!/bin/bash
# Every key counts, through the X server (run inside xvfb-run; needs xdotool):
# every frame sleeps --frame-delay 200 ms, as on a loaded machine, so a burst of keys lands within
# one frame. S saves the state (the step as the lesson opened it), then 40 Right presses in one
# burst (`xdotool key --delay 0`: they reach the X server within a millisecond or two, and so
# share their timestamps), then S again: the second state's "step" must be the first's plus 40.
# Usage: burst_session.sh SHADESTEP_VIEW LESSON OUT_DIR [PRESSES]  (OUT_DIR/log.txt gets the app's output)
set -u
source "$(dirname "${BASH_SOURCE[0]}")/x_session_lib.sh"
presses=${4:-40}
x_session_start burst_session "$1" "$2" "$3" --frame-delay 200 --state "$3/state.json"
sleep 3
xdotool key s
x_session_wait_for "$out/state.json" "S saved no state file"
sleep 1
mv "$out/state.json" "$out/state-before.json" || fail "cannot move the state file"
rights=()
for ((i = 0; i < presses; i++)); do rights+=(Right); done
xdotool key --delay 0 "${rights[@]}"
xdotool key s
x_session_wait_for "$out/state.json" "S after $presses Rights saved no state file"
xdotool key ctrl+q
x_session_wait_exit
