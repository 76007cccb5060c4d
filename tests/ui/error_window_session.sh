#!/bin/bash
# A start-up error in a window (run inside xvfb-run; needs xdotool): the
# desktop entry's launch (`--error-window`), with stdin and stdout not a terminal, of a lesson
# that does not exist. A window titled "shadestep: error" must appear; Return (its OK) closes it
# and the app exits 2. OUT/log.txt gets the window's title, stderr and the exit code.
# Usage: error_window_session.sh SHADESTEP_VIEW OUT_DIR
set -u
view=$1 out=$2
"$view" --error-window "$out/no-such-lesson.json" </dev/null >/dev/null 2>"$out/stderr.txt" &
pid=$!
w=$(timeout 30 xdotool search --sync --onlyvisible --name '^shadestep: err' | head -1)
if [ -z "$w" ]; then
  echo "error_window_session: no error window appeared" >> "$out/log.txt"
  kill "$pid" 2>/dev/null
  exit 1
fi
echo "title: $(xdotool getwindowname "$w")" >> "$out/log.txt"
kill -0 "$pid" 2>/dev/null && echo "alive with the window open" >> "$out/log.txt"
xdotool windowfocus --sync "$w"
sleep 0.5
xdotool key Return
timeout 20 tail --pid="$pid" -f /dev/null || { echo "error_window_session: OK did not end it" >> "$out/log.txt"; kill "$pid"; exit 1; }
wait "$pid"
echo "exit $?" >> "$out/log.txt"
