#!/bin/bash
# A person at the real window, through the X server (run inside xvfb-run; needs xdotool):
# real key presses (XTEST) to step, F12 screenshots, a resize, the window hidden and shown
# again (what a window manager does to minimise it on X11), and Ctrl+Q to quit.
# Usage: window_session.sh SHADESTEP_VIEW SCENE OUT_DIR   (OUT_DIR/log.txt gets the app's output)
set -u
view=$1 scene=$2 out=$3
"$view" "$scene" --screenshot-dir "$out" > "$out/log.txt" 2>&1 &
pid=$!
fail() { echo "window_session: $*" >> "$out/log.txt"; kill "$pid" 2>/dev/null; exit 1; }
w=$(timeout 60 xdotool search --sync --onlyvisible --name '^shadestep - ' | head -1)
[ -n "$w" ] || fail "no shadestep window appeared"
xdotool windowfocus --sync "$w" || fail "cannot focus the window"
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
timeout 60 tail --pid="$pid" -f /dev/null || fail "Ctrl+Q did not end the app"
wait "$pid"
echo "exit $?" >> "$out/log.txt"
