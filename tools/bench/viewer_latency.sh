#!/usr/bin/env bash
# texel-view's interaction latency: real X input (xdotool, through XTEST) sent to the viewer in
# a server of its own (Xvfb), each stamped on the system clock just before and just after
# xdotool sent it; the viewer (--latency) prints when the frame that took that input was done
# (its fence, after its present). Latency = done - sent, between those two bounds; the viewer's
# own part (callback -> done) is printed too. BENCHMARKS.md, "Viewer".
#   tools/bench/viewer_latency.sh [key|drag] [SCENE] [W] [H] [COUNT]   (from the source tree)
set -euo pipefail
mode=${1:-key} scene=${2:-default} w=${3:-1280} h=${4:-720} count=${5:-20}
view=${TEXEL_VIEW:-build/tools/texel-view}
dir=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 "$((w + 64))x$((h + 64))x24" -nolisten tcp 3>"$dir/display" \
    2>/dev/null &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; [ -n "${KEEP:-}" ] || rm -rf "$dir"' EXIT
for _ in $(seq 100); do [ -s "$dir/display" ] && break; sleep 0.1; done
export DISPLAY=":$(cat "$dir/display")"
echo "1 memory" > "$dir/ready.txt" # prints a line once frame 1 is being made
"$view" "$scene" --width "$w" --height "$h" --no-panel --latency --script "$dir/ready.txt" \
    > "$dir/out.txt" 2>&1 &
viewer=$!
# The window opens before the pipelines are made: wait for the frames, then a little more.
until grep -qs "frame 1: resident" "$dir/out.txt"; do sleep 0.2; done
sleep 3
xdotool mousemove 100 100
for i in $(seq "$count"); do
    before=$(date +%s.%N)
    if [ "$mode" = key ]; then
        xdotool key a # every material's ambient + 0.1: a live change
    else
        xdotool mousedown 1 mousemove_relative 20 0 mouseup 1 # an orbit of 20/W of 360 degrees
    fi
    after=$(date +%s.%N)
    echo "$before $after" >> "$dir/sent.txt"
    sleep 1
done
sleep 1
kill "$viewer"
wait "$viewer" 2>/dev/null || true
# Each input with the first frame that took input after it was sent.
awk -v mode="$mode" '
    FNR == NR { b[NR] = $1; a[NR] = $2; n = NR; next }
    /latency: input at/ { lin[++m] = $5 + 0; done[m] = $10 + 0 }
    END {
        j = 1
        for (i = 1; i <= n; ++i) {
            while (j <= m && lin[j] < b[i]) ++j
            if (j > m) break
            printf "input %2d: sent -> frame done %6.1f .. %6.1f ms (viewer callback -> done %6.1f)\n", i, (done[j] - a[i]) * 1000, (done[j] - b[i]) * 1000, (done[j] - lin[j]) * 1000
            ++j
        }
    }' "$dir/sent.txt" "$dir/out.txt" > "$dir/report.txt"
grep "^input" "$dir/report.txt"
for col in 7 9 15; do
    grep "^input" "$dir/report.txt" | awk -v c=$col '{ gsub(/\)/, "", $c); print $c }' | sort -n |
        awk -v c=$col '{ v[NR] = $1 } END { m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2;
            name = c == 7 ? "sent (after xdotool) -> done" : c == 9 ? "sent (before xdotool) -> done" : "callback -> done";
            printf "median %-30s %6.1f ms of %d inputs\n", name, m, NR }'
done
