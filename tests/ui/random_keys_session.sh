#!/bin/bash
# 2,000 random real key presses through the X server (run inside xvfb-run; needs
# xdotool): keys of the window's key table (app/common/glfw_keys.hpp, as X key names) with Ctrl,
# Shift and Alt chords, F11, Tab, X and typed text among them, L / K through the lessons and
# 1 2 3 through the tabs, every frame slowed by --frame-delay 40 ms as on a loaded machine. Then
# Esc (out of any field or widget mode), S (the state file) and Ctrl+Q: the window must still be
# there, save and exit 0. The sequence is $RANDOM's from the seed (printed in the log; a fixed
# default, so a failure replays). Ctrl+Q itself is never among the random keys.
# Usage: random_keys_session.sh SHADESTEP_VIEW LESSON OUT_DIR [SEED] [PRESSES]
set -u
source "$(dirname "${BASH_SOURCE[0]}")/x_session_lib.sh"
seed=${4:-25}
presses=${5:-2000}
x_session_start random_keys_session "$1" "$2" "$3" --frame-delay 40 --size 1024x768 --state "$3/state.json"
# On the session's stdout (the app's own output goes to log.txt, which appending to would race).
echo "random_keys_session: seed $seed, $presses presses"
RANDOM=$seed
# The key table (stepping, view, lesson, exercise and help keys), weighted by repetition.
table=(space Left Right Up Down Prior Next Home End n b g f p o c i t 1 2 3 equal KP_Add minus KP_Subtract
       bracketright bracketleft period comma s F11 F12 j u Return KP_Enter BackSpace l k e h Tab Escape a x r slash F1
       Right Right Right Left Up Down Return BackSpace l l k 1 2 3 x x Tab Tab Escape F11)
mods=(ctrl shift alt ctrl+shift)
texts=("0,5" "0.794" "12" "abc" "-1e9" "1,2,3" "x y")
sent=0
batch=()
flush() {
  [ ${#batch[@]} -gt 0 ] || return 0
  kill -0 "$pid" 2>/dev/null || fail "the window ended after $sent presses"
  xdotool key --delay 4 "${batch[@]}"
  batch=()
}
while [ "$sent" -lt "$presses" ]; do
  r=$((RANDOM % 100))
  key=${table[$((RANDOM % ${#table[@]}))]}
  if [ "$r" -lt 10 ]; then
    m=${mods[$((RANDOM % ${#mods[@]}))]}
    [ "$key" = q ] || [ "$key" = F4 ] || batch+=("$m+$key")
    sent=$((sent + 1))
  elif [ "$r" -lt 14 ]; then
    flush
    t=${texts[$((RANDOM % ${#texts[@]}))]}
    xdotool type --delay 4 -- "$t"
    sent=$((sent + ${#t}))
  else
    batch+=("$key")
    sent=$((sent + 1))
  fi
  [ ${#batch[@]} -ge 40 ] && flush
done
flush
sleep 2
kill -0 "$pid" 2>/dev/null || fail "the window ended during the random keys"
# Out of any field, widget mode or key table; S until the state file is written (a blank screen
# or a field can take the first S), then Ctrl+Q.
rm -f "$out/state.json"
for ((try = 0; try < 10; try++)); do
  xdotool key --delay 200 Escape Escape s
  for ((i = 0; i < 30; i++)); do [ -e "$out/state.json" ] && break 2; sleep 0.2; done
done
x_session_wait_for "$out/state.json" "S after the random keys saved no state file"
xdotool key ctrl+q
x_session_wait_exit
