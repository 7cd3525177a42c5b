#!/usr/bin/env bash
# texel-view's panel cost in one run (BENCHMARKS.md, "Viewer"): the panel on and off in turn
# (F2), in PAIRS pairs of windows of FRAMES frames after a 60-frame warm-up with the panel. The
# pairs alternate on-off, off-on, on-off, ... (ABBA), so a steady drift of the machine's speed
# over the run cancels out. Each window's mean wall time per frame (of its last FRAMES - 5
# frames: the frames right after a switch are left out) and the process's CPU time per frame
# (all threads, the whole window) come from the script's frametime step. Printed: the median of
# the on windows and of the off windows and their ratio, and the median of the pairs' own
# ratios, for wall and CPU time; one run gives a figure that a single pair's swing does not move.
#   tools/bench/viewer_panel_cost.sh [SCENE] [W] [H] [PAIRS] [FRAMES]   (from the source tree;
#                                     default: default 1280 720 12 30; KEEP=1 keeps the files)
set -euo pipefail
scene=${1:-default} w=${2:-1280} h=${3:-720} pairs=${4:-12} frames=${5:-30}
view=${TEXEL_VIEW:-build/tools/texel-view}
warmup=60 settle=5
if [ "$frames" -le "$settle" ] || [ "$((frames - settle))" -gt 120 ] || [ "$pairs" -lt 1 ]; then
    echo "viewer_panel_cost.sh: FRAMES must be 6 to 125 and PAIRS at least 1" >&2
    exit 2
fi
dir=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] && echo "files kept in $dir" >&2 || rm -rf "$dir"' EXIT

# Window i (from 0) is frames warmup + i * frames ... + frames - 1; pair k is windows 2k, 2k + 1.
on() { # window $1 has the panel?
    local k=$(($1 / 2)) j=$(($1 % 2))
    [ $(((k + j) % 2)) -eq 0 ]
}
{
    echo "# viewer_panel_cost.sh: $pairs pairs of $frames frames, ABBA"
    shown=1
    for ((i = 0; i < 2 * pairs; ++i)); do
        at=$((warmup + i * frames))
        # Window i-1's mean (the warm-up's at i = 0, which also starts the CPU count), then the
        # switch, if window i's state differs: steps of one frame keep this order.
        echo "$at frametime $((frames - settle))"
        if on "$i"; then want=1; else want=0; fi
        [ "$want" != "$shown" ] && echo "$at key f2"
        shown=$want
    done
    echo "$((warmup + 2 * pairs * frames)) frametime $((frames - settle))"
} > "$dir/script.txt"
total=$((warmup + 2 * pairs * frames + 1))

load=$(uptime | sed 's/.*load average: //')
if ! xvfb-run -a -s "-screen 0 $((w + 64))x$((h + 64))x24" "$view" "$scene" --width "$w" \
    --height "$h" --no-shader-reload --frames "$total" --script "$dir/script.txt" \
    > "$dir/out.txt" 2> "$dir/err.txt"; then
    echo "viewer_panel_cost.sh: texel-view failed:" >&2
    cat "$dir/err.txt" >&2
    exit 1
fi
echo "panel cost: $scene at ${w}x${h}, $pairs pairs of $frames frames (ABBA, mean of each window's last $((frames - settle))), load average before the run: $load"
awk -v warmup="$warmup" -v frames="$frames" -v pairs="$pairs" '
    function median(v, n,    i, j, t, s) {
        for (i = 1; i <= n; ++i) s[i] = v[i]
        for (i = 2; i <= n; ++i)
            for (j = i; j > 1 && s[j - 1] > s[j]; --j) { t = s[j]; s[j] = s[j - 1]; s[j - 1] = t }
        return n % 2 ? s[(n + 1) / 2] : (s[n / 2] + s[n / 2 + 1]) / 2
    }
    function report(name, on, off,    k, r, mon, moff, lo, hi) {
        mon = median(on, pairs); moff = median(off, pairs)
        for (k = 1; k <= pairs; ++k) {
            r[k] = on[k] / off[k]
            if (k == 1 || r[k] < lo) lo = r[k]
            if (k == 1 || r[k] > hi) hi = r[k]
        }
        printf "%-4s panel on %8.3f ms, off %8.3f ms (medians of %d windows): on/off %.4f (%+.1f %%); median of the pairs'"'"' ratios %+.1f %% (pairs %+.1f .. %+.1f %%)\n",
            name, mon, moff, pairs, mon / moff, 100 * (mon / moff - 1), 100 * (median(r, pairs) - 1),
            100 * (lo - 1), 100 * (hi - 1)
    }
    /mean frame time of the last/ {
        x = $3; sub(":", "", x); x += 0
        i = (x - warmup) / frames - 1 # the window this line reports
        if (i < 0) next
        k = int(i / 2) + 1; j = i % 2
        if ((int(i / 2) + j) % 2 == 0) { won[k] = $11; con[k] = $14 } else { woff[k] = $11; coff[k] = $14 }
        ++seen
    }
    END {
        if (seen != 2 * pairs) { printf "viewer_panel_cost.sh: %d windows reported, %d expected\n", seen, 2 * pairs > "/dev/stderr"; exit 1 }
        report("wall", won, woff)
        report("CPU", con, coff)
    }' "$dir/out.txt"
