#!/bin/bash
# Input → changed picture in the real window under Xvfb (issue 13 item 4), with
# bench/window_latency.cpp sending the input (XTest) and polling the screen:
#   drag   lesson 05's key light intensity slider 30 px (the GL view's lit sphere watched,
#          then the model view's), alternately right and left
#   jump   the same slider moved 30 px in one event while held: one value change, timed
#          from the move to the changed picture (a drag's 3-px steps may each change the
#          watched pixels too little to see, so its first_change counts several steps)
#   click  a new pick in the GL view (the inspector's "pixel (x, y)" line watched)
#   step   a click on the stepper's ▶ button (its "fragment N of" label watched; a key
#          would need the keyboard focus, which Xvfb without a window manager does not give)
# The screen positions are the layout of `pipelens gui 05-point-lights --window
# 1280x720` at UI scale 1 (Params tab for the drag, Fragment tab for the others).
#   xvfb-run -a -s "-screen 0 1280x720x24" bench/window_latency.sh [PIPELENS] [REPEATS]
# (PIPELENS: the program to measure, build/app/pipelens by default.)
set -u
here="$(cd "$(dirname "$0")/.." && pwd)"
program="${1:-$here/build/app/pipelens}"
repeats="${2:-5}"
tool=/tmp/pipelens-window-latency
g++ -O2 -std=c++17 "$here/bench/window_latency.cpp" -o "$tool" -lX11 /usr/lib/x86_64-linux-gnu/libXtst.so.6 || exit 1

start_gui() {  # TAB: the window up with both views drawn
    log="/tmp/pipelens-window-latency-$1.log"
    "$program" gui 05-point-lights --window 1280x720 --tab "$1" >"$log" 2>&1 &
    gui=$!
    sleep 40  # opening lesson 05 records its frame trace (seconds on a loaded machine)
}
stop_gui() {  # says so if the window went away before it was closed
    if kill -0 "$gui" 2>/dev/null; then kill "$gui"; wait "$gui" 2>/dev/null
    else wait "$gui"; echo "the window exited early (status $?); its log: $log"; tail -5 "$log"; fi
}

results=$(mktemp)
measure() {  # LABEL ARGS…: one measurement, printed and kept for the medians
    local label=$1; shift
    local line
    line=$("$tool" "$@")
    echo "$label $line"
    echo "$label $line" >>"$results"
}
median() {  # LABEL FIELD: the median of FIELD over LABEL's lines ("-" if none)
    grep "^$1 " "$results" | sed -n "s/.*$2=\([-0-9.]*\).*/\1/p" | sort -g |
        awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
start_gui parameters
for ((i = 0; i < repeats; ++i)); do
    dx=$(( i % 2 ? -30 : 30 ))
    x=$(( i % 2 ? 766 : 736 ))
    measure "gl view:   " drag "$x" 113 "$dx" 200 235
    measure "model view:" drag "$(( x + dx ))" 113 "$(( -dx ))" 520 235
done
for ((i = 0; i < repeats; ++i)); do
    dx=$(( i % 2 ? -30 : 30 ))
    x=$(( i % 2 ? 766 : 736 ))
    measure "jump gl:   " jump "$x" 113 "$dx" 200 235
    measure "jump model:" jump "$(( x + dx ))" 113 "$(( -dx ))" 520 235
done
stop_gui

start_gui fragment
for ((i = 0; i < repeats; ++i)); do
    measure "pick:      " click $(( 180 + 10 * i )) $(( 250 - 5 * i )) 686 58
done
for ((i = 0; i < repeats; ++i)); do
    measure "step:      " click 131 532 280 552
done
stop_gui
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
# Medians over the repeats (the targets are medians): first_change from the first
# input event, last_change from the last (the release).
for label in "gl view:   " "model view:" "jump gl:   " "jump model:" "pick:      " "step:      "; do
    echo "median $label first_change_ms=$(median "$label" first_change_ms) last_change_ms=$(median "$label" last_change_ms)"
done
rm -f "$results"
