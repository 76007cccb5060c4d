#!/bin/bash
# The answer field, the fullscreen switch and Ctrl+A on a loaded machine, through the X server
# (run inside xvfb-run; needs xdotool). Every frame sleeps --frame-delay ms, as frames run late at
# load 8 on 2 cores, so each key chord lands within one frame: X (the answer field takes the
# keyboard), F11, Ctrl+A, "0,5", Ctrl+A again, Backspace, "0,7", Return, then F11 back and
# Ctrl+Q. The window aborted on ImGui's `io.KeyMods == GetMergedKeyModFlags()` here when a
# held-back Ctrl release reached ImGui after its frame had begun; now it must end with exit 0.
# Usage: modifier_session.sh SHADESTEP_VIEW LESSON OUT_DIR   (OUT_DIR/log.txt gets the app's output)
set -u
source "$(dirname "${BASH_SOURCE[0]}")/x_session_lib.sh"
x_session_start modifier_session "$1" "$2" "$3" --frame-delay 200 --size 1024x768
sleep 3
xdotool key x
sleep 0.5
xdotool key F11
sleep 1
xdotool key ctrl+a
xdotool type --delay 20 '0,5'
xdotool key ctrl+a BackSpace
xdotool type --delay 20 '0,7'
xdotool key Return
sleep 1
kill -0 "$pid" 2>/dev/null || fail "the window ended before Ctrl+Q"
xdotool key Escape F11
sleep 1
xdotool key ctrl+q
x_session_wait_exit
