#!/bin/bash
# A person at the real window, through the X server (run inside xvfb-run; needs xdotool):
# real key presses (XTEST) to step, F12 screenshots, a resize, the window hidden and shown
# again (what a window manager does to minimise it on X11), and Ctrl+Q to quit.
# Usage: window_session.sh SHADESTEP_VIEW SCENE OUT_DIR   (OUT_DIR/log.txt gets the app's output)
set -u
source "$(dirname "${BASH_SOURCE[0]}")/x_session_lib.sh"
x_session_start window_session "$1" "$2" "$3"
sleep 0.5
xdotool key --delay 100 Up Up Up Right Right F12
sleep 0.5
xdotool windowsize --sync "$w" 900 560 || fail "cannot resize the window"
sleep 0.5
xdotool key F12
sleep 0.5
xdotool windowunmap --sync "$w" || fail "cannot hide the window"
sleep 0.5
xdotool windowmap --sync "$w" || fail "cannot show the window again"
xdotool windowfocus --sync "$w" || fail "cannot focus the window again"
sleep 0.5
xdotool key --delay 100 Right F12 ctrl+q
x_session_wait_exit
