#!/bin/bash
# The keyboard is never trapped, through the X server (run inside xvfb-run; needs
# xdotool): real key presses go through GLFW and the app's key routing, as a student's do.
#   F12, S           the first step's screenshot and the state (controls as opened)
#   Tab Tab Right F12  into widget mode and straight out again: Right steps (the second Tab
#                      must not start editing the light's x field)
#   Tab Escape Right F12  Esc leaves widget mode too
#   Tab 1 2 3 Escape   in widget mode no key is a stepping key (and 1 2 3 must not be typed
#                      into a field: the state's controls are compared afterwards)
#   S, Ctrl+Q
# Usage: keyboard_session.sh SHADESTEP_VIEW SCENE OUT_DIR   (OUT_DIR/log.txt gets the app's output)
set -u
source "$(dirname "${BASH_SOURCE[0]}")/x_session_lib.sh"
x_session_start keyboard_session "$1" "$2" "$3" --state "$3/state.json"
sleep 3
xdotool key --delay 150 F12 s
x_session_wait_pngs 1 "F12 saved no screenshot"
x_session_wait_for "$out/state.json" "S saved no state file"
cp "$out/state.json" "$out/state-before.json" || fail "cannot copy the state file"
xdotool key --delay 150 Tab Tab Right F12
x_session_wait_pngs 2 "F12 after Tab, Tab, Right saved no screenshot"
xdotool key --delay 150 Tab Escape Right F12
x_session_wait_pngs 3 "F12 after Tab, Esc, Right saved no screenshot"
rm -f "$out/state.json"
xdotool key --delay 150 Tab 1 2 3 Escape s
x_session_wait_for "$out/state.json" "S after Tab 1 2 3 Esc saved no state file"
xdotool key ctrl+q
x_session_wait_exit
