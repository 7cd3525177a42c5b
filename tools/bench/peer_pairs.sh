#!/bin/bash
# peer_pairs.sh: texel against the peer (Sascha Willems' samples, ../shared/peer/build_and_time.sh)
# as alternating pairs, each pair quoted, so a ratio is of two runs seconds apart.
#
# Why: this machine's speed swings up to 2x within minutes (BENCHMARKS.md, "Pairs, not
# windows"): one peer run before and one texel run minutes later can give 1.25x where the next
# pair gives 0.75x. So each pair is the peer's run (one benchmark run, about 5 s of frames) and
# texel's (about 3 s of frames), the order alternating from pair to pair, and the summary is the
# median of the pairs' ratios with their range.
#
# usage: tools/bench/peer_pairs.sh PEER_GIT_DIR [--case NAME]... [--pairs N] [--work DIR]
#                                   [--build DIR] [--reps N]
#   PEER_GIT_DIR  a clone (or bare mirror) of SaschaWillems/Vulkan, as build_and_time.sh takes
#   --case        quad | normal | pom | cubemap | texture3d (default: quad); repeat for several
#   --pairs       pairs per case (default 6)
#   --work        the peer's scratch folder, build_and_time.sh's --work (default /tmp/peer)
#   --build       texel's build folder (default build)
#   --reps        texel-bench-peer repetitions per texel run (default 20: 140 frames a case)
# texel's figure is its GPU time a frame without present (texel-bench-peer's direct display
# column, or texel-bench-solid's texture3d quad); the peer's is its median frame with present,
# as in the issue's table.
set -euo pipefail

usage() { sed -n '2,21p' "$0"; }
[[ $# -ge 1 ]] || { usage >&2; exit 2; }
[[ $1 != -h && $1 != --help ]] || { usage; exit 0; }
PEER=$1; shift
CASES=() PAIRS=6 WORK=/tmp/peer BUILD=build REPS=20
while [[ $# -gt 0 ]]; do
    case $1 in
    --case) CASES+=("$2"); shift 2 ;;
    --pairs) PAIRS=$2; shift 2 ;;
    --work) WORK=$2; shift 2 ;;
    --build) BUILD=$2; shift 2 ;;
    --reps) REPS=$2; shift 2 ;;
    *) echo "peer_pairs.sh: unknown option '$1' (--help lists them)" >&2; exit 2 ;;
    esac
done
[[ ${#CASES[@]} -gt 0 ]] || CASES=(quad)
HERE=$(cd "$(dirname "$0")/../.." && pwd)
TIMER=$HERE/../shared/peer/build_and_time.sh
[[ -f $TIMER ]] || { echo "peer_pairs.sh: no $TIMER (the peer's timing script)" >&2; exit 2; }
for tool in texel-bench-peer texel-bench-solid; do
    [[ -x $BUILD/tools/$tool ]] || { echo "peer_pairs.sh: no $BUILD/tools/$tool (build it)" >&2; exit 2; }
done

# A case: the peer's config (build_and_time.sh's row), texel's label regex, texel's tool.
peerConfig() {
    case $1 in
    quad) echo texture ;; normal) echo parallaxmapping/1-normal-mapping ;;
    pom) echo 'parallaxmapping/4-POM(default)' ;; cubemap) echo 'texturecubemap/sphere(default)' ;;
    texture3d) echo texture3d ;;
    *) echo "peer_pairs.sh: unknown case '$1' (quad, normal, pom, cubemap, texture3d)" >&2; exit 2 ;;
    esac
}
texelLabel() {
    case $1 in
    quad) echo '^textured lit quad' ;; normal) echo '^normal mapping' ;;
    pom) echo '^POM 16\.\.8' ;; cubemap) echo '^skybox' ;;
    esac
}
for c in "${CASES[@]}"; do peerConfig "$c" > /dev/null; done

LOG=$(mktemp -d)
trap 'rm -rf "$LOG"' EXIT
load() { cut -d' ' -f1 /proc/loadavg; }

# The peer's median ms for config $1, one benchmark run.
peerRun() {
    local re
    re="^$(printf '%s' "$1" | sed 's/[]().*^$[]/\\&/g')\$"
    bash "$TIMER" "$PEER" --work "$WORK" --runs 1 --only "$re" > "$LOG/peer.log" 2>&1 ||
        { echo "peer_pairs.sh: the peer's run failed: $LOG/peer.log" >&2; tail -3 "$LOG/peer.log" >&2; exit 1; }
    awk -F'\t' -v c="$1" '$1 == c { print $2 }' "$WORK/results_standin.tsv"
}

# texel's GPU ms a frame for case $1.
texelRun() {
    if [[ $1 == texture3d ]]; then
        "$BUILD/tools/texel-bench-solid" --benchmark_filter=BM_QuadFrames > "$LOG/texel.log" 2>&1
        awk -F'|' '$2 ~ /^ quad fbm6 baked 128 $/ { gsub(/ /, "", $3); print $3 }' "$LOG/texel.log"
    else
        TEXEL_PEER_CASES=$(texelLabel "$1") "$BUILD/tools/texel-bench-peer" --benchmark_filter='BM_Peer/' \
            --benchmark_repetitions="$REPS" > "$LOG/texel.log" 2>&1
        awk -F'|' 'NR > 1 && $4 ~ /[0-9]/ && $2 !~ /same work/ { gsub(/ /, "", $4); print $4; exit }' "$LOG/texel.log"
    fi
}

for c in "${CASES[@]}"; do
    config=$(peerConfig "$c")
    echo
    echo "| $c: pair | UTC | load | order | peer ms (with present) | texel GPU ms | texel / peer |"
    echo "|---|---|---|---|---|---|---|"
    ratios=()
    for ((i = 1; i <= PAIRS; ++i)); do
        t=$(date -u +%H:%M:%S) l=$(load)
        if ((i % 2)); then
            order="peer, texel"; p=$(peerRun "$config"); x=$(texelRun "$c")
        else
            order="texel, peer"; x=$(texelRun "$c"); p=$(peerRun "$config")
        fi
        [[ -n $p && -n $x ]] || { echo "peer_pairs.sh: pair $i of $c gave no figure (logs in $LOG)" >&2; exit 1; }
        r=$(awk -v x="$x" -v p="$p" 'BEGIN { printf "%.2f", x / p }')
        ratios+=("$r")
        echo "| $i | $t | $l | $order | $p | $x | ${r}x |"
    done
    printf '%s\n' "${ratios[@]}" | sort -n | awk -v c="$c" '{ v[NR] = $1 }
        END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
              printf "\n%s: median of %d pairs %.2fx, range %.2f-%.2fx\n", c, NR, m, v[1], v[NR] }'
done
