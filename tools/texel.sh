#!/usr/bin/env bash
# texel's one entry point for set-up:
#   tools/texel.sh render [texel-render options]   install, build texel-render only, render
#                                                  (default: texel.png)
#   tools/texel.sh test [ctest options]            install, build, run the whole test suite
#   tools/texel.sh test --sanitize [ctest options] the same with clang, ASan + UBSan, in
#                                                  build-sanitize: unit and conformance suites
#   tools/texel.sh test --sanitize-ci              the sanitizer suites CI runs (README, "CI")
#   tools/texel.sh fuzz TARGET [libFuzzer options] run one fuzz target (fuzz/) from its seeds,
#                                                  in the same build-sanitize build
#   tools/texel.sh fuzz smoke [SECONDS]            every target for SECONDS (default 30) each
#   tools/texel.sh build                           install and build only
# Missing Debian packages are installed when run as root; otherwise the one apt-get line
# needed is printed and the script exits non-zero.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TEXEL_BUILD_DIR:-$root/build}"

packages=(
    cmake ninja-build g++ pkg-config
    lld  # the linker (CMakeLists.txt): ~4x less link time than GNU ld
    libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
    libglm-dev libglfw3-dev libopenimageio-dev libtomlplusplus-dev libcli11-dev
    libtinyobjloader-dev libtinygltf-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
    assimp-testmodels  # broken and real glTF files the glTF tests read (they skip without it)
    xvfb xauth  # texel-view's window test runs under a virtual X display
    libimgui-dev  # texel-view's panel (its GLFW backend source: checked below)
    glslang-dev   # texel-view's shader hot reload (GLSL compiled at run time)
    x11-apps xdotool  # the viewer tests read the X screen (xwd) and send real X input
    twm  # a window manager in the minimize test's Xvfb (Xvfb alone cannot iconify)
    x11-utils  # xwininfo: the minimize test waits until twm manages the screen
)
# The sanitizer and fuzzing build (build-sanitize): clang with libFuzzer's runtime, and llvm-14
# for llvm-symbolizer (without it ASan prints "invalid path to external symbolizer" and stack
# traces without file:line).
sanitize_packages=(clang-14 libclang-rt-14-dev llvm-14)

install_missing() {
    local missing=()
    for p in "${packages[@]}" "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && { check_imgui_backend; return 0; }
    if [ "$(id -u)" -ne 0 ]; then
        echo "texel: missing Debian packages; run: sudo apt-get install -y ${missing[*]}" >&2
        exit 1
    fi
    echo "texel: installing ${missing[*]}" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
    check_imgui_backend
}

# texel-view compiles Dear ImGui's GLFW backend from the source libimgui-dev installs under
# /usr/share/doc, which minimal images exclude from every package (dpkg path-exclude).
check_imgui_backend() {
    local backend=/usr/share/doc/libimgui-dev/examples/backends/imgui_impl_glfw.cpp
    [ -f "$backend" ] && return 0
    echo "texel: $backend is missing (libimgui-dev is installed, but this image drops" \
         "/usr/share/doc: remove its path-exclude in /etc/dpkg/dpkg.cfg.d/, then" \
         "apt-get install --reinstall libimgui-dev)" >&2
    exit 1
}

# TEXEL_CI=1 (.ci/run sets it): CI's build is made once, from scratch, with no compiler cache,
# and nobody debugs it; it gets line tables only (-g1: file:line in backtraces, no variables),
# which cuts the compile CPU by 16-32 % against -g (BENCHMARKS.md, "CI build time").
# Both its builds precompile the test executables' common headers (TEXEL_PCH, cmake/Modules.cmake).
ci_cmake_args=() ci_sanitize_args=()
if [ "${TEXEL_CI:-0}" = 1 ]; then
    ci_cmake_args=(-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DTEXEL_PCH=ON)
    ci_sanitize_args=(-DTEXEL_PCH=ON)
fi

configure_and_build() {
    if [ ! -f "$build/build.ninja" ]; then
        cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
            "${ci_cmake_args[@]}" "$@"
    fi
    cmake --build "$build" -j2
}

# Configures when needed and builds only the targets named: a newcomer's first picture needs
# texel-render and its shaders, not every test suite (minutes less on a fresh 2-core machine).
configure_and_build_only() {
    if [ ! -f "$build/build.ninja" ]; then
        cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
    fi
    cmake --build "$build" -j2 --target "$@"
}

fuzz_targets=(scene_fuzzer obj_fuzzer image_fuzzer mip_layout_fuzzer gltf_fuzzer)
# What --sanitize-ci builds and runs (README, "CI"): every device-free unit suite (the fuzz
# targets' seeds and regressions among them), then a GPU subset on lavapipe: the whole GPU
# suite under ASan is several times CI's budget. The subset, one ctest regular expression a
# line, is tools/sanitize/ci_gpu_tests.txt; its conformance tests are in gpu_conformance_ci,
# built from only the conformance files holding them (tests/CMakeLists.txt), named "ci.<test>".
sanitize_ci_targets=(fuzzers unit_graph unit_io unit_mesh unit_reference unit_scene unit_mapping
                     unit_render unit_techniques unit_memory gpu_graph gpu_conformance_ci cli_errors)
mapfile -t sanitize_ci_gpu_tests < <(grep -v -e '^#' -e '^$' "$root/tools/sanitize/ci_gpu_tests.txt")
# The clang ASan + UBSan build in build-sanitize, which holds the test suites and the fuzz
# targets alike; the arguments name the ninja targets (default: everything). A fresh one is
# built at -O1 with line tables only, quicker to compile than -O2 -g; stack traces keep
# their file:line.
use_sanitize_build() {
    install_missing "${sanitize_packages[@]}"
    build="${TEXEL_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
    # Leaks that Mesa/LLVM/the Vulkan loader keep until exit are suppressed (the file says
    # which and why); texel's own leaks, and every ASan/UBSan error, fail the test. Set
    # before the build too: test discovery runs the instrumented test binaries.
    export LSAN_OPTIONS="suppressions=$root/tools/sanitize/lsan.supp:print_suppressions=0"
    # Fast (frame-pointer) unwinding on malloc: the slow one, through libgcc, deadlocks once
    # llvmpipe's JIT has registered its EH frames (tools/sanitize/README.md). The driver's
    # frames it needs for the suppressions are there: keepDriverMapped (engine/vk) keeps the
    # driver's libraries mapped until LSan runs.
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=1"
    # llvm-14 installs llvm-symbolizer-14, not the plain name the runtimes look for on PATH.
    local symbolizer=/usr/lib/llvm-14/bin/llvm-symbolizer
    if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && [ -x "$symbolizer" ]; then
        export ASAN_SYMBOLIZER_PATH="$symbolizer" UBSAN_SYMBOLIZER_PATH="$symbolizer"
    fi
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    if [ ! -f "$build/build.ninja" ]; then
        CXX=clang++-14 cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
            -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
            -DTEXEL_SANITIZE=ON -DTEXEL_FUZZ=ON "${ci_sanitize_args[@]}"
    fi
    if [ $# -gt 0 ]; then
        cmake --build "$build" -j2 --target "$@"
    else
        cmake --build "$build" -j2
    fi
}

# One fuzz target from a working corpus in the build folder, seeded from fuzz/corpus (the
# seeds in the repository are never written to); a crash is saved to build-sanitize/crashes/.
run_fuzzer() {
    local name="$1"
    shift
    local corpus="$build/fuzz-corpus/$name" crashes="$build/crashes/$name/"
    local dict="$root/fuzz/dict/${name%_fuzzer}.dict"
    mkdir -p "$corpus" "$crashes"
    # Leaks are the sanitizer run's to find; here a leak report would stop the fuzzer on
    # Mesa-free code that never leaks, so only errors and contract violations count.
    ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" \
        "$build/fuzz/$name" -artifact_prefix="$crashes" -rss_limit_mb=2560 \
        ${dict:+$( [ -f "$dict" ] && echo "-dict=$dict")} "$@" "$corpus" "$root/fuzz/corpus/$name"
}

# Every fuzz target for SECONDS each, one per core at a time: a libFuzzer process uses one core,
# so on CI's 2 cores the 5 targets take 3 rounds (90 s) instead of 5 (150 s), each target still
# fuzzing for its full SECONDS. Each one's output goes to build-sanitize/fuzz-logs/<name>.log and
# is printed, in target order, once all have ended; the targets that failed are named at the end.
fuzz_smoke() {
    local seconds="$1" lanes="${TEXEL_FUZZ_LANES:-$(nproc)}" logs="$build/fuzz-logs"
    mkdir -p "$logs"
    rm -f "$logs"/*.log "$logs"/*.failed
    local pids=() lane
    for ((lane = 0; lane < lanes && lane < ${#fuzz_targets[@]}; lane++)); do
        (
            for ((i = lane; i < ${#fuzz_targets[@]}; i += lanes)); do
                t="${fuzz_targets[i]}"
                run_fuzzer "$t" -max_total_time="$seconds" -print_final_stats=1 \
                    >"$logs/$t.log" 2>&1 || { echo "$t" >"$logs/$t.failed"; exit 1; }
            done
        ) &
        pids+=($!)
    done
    local failed=0 pid
    for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
    for t in "${fuzz_targets[@]}"; do
        [ -f "$logs/$t.log" ] && cat "$logs/$t.log"
    done
    if [ "$failed" -ne 0 ]; then
        echo "texel: fuzz smoke failed: $(cat "$logs"/*.failed | tr '\n' ' ')(logs above and in $logs;" \
             "crashes in $build/crashes/)" >&2
        exit 1
    fi
    echo "texel: fuzz smoke: ${#fuzz_targets[@]} targets, ${seconds} s each ($lanes at a time), no crash"
}

command="${1:-}"
[ $# -gt 0 ] && shift
case "$command" in
render)
    install_missing
    configure_and_build_only texel-render
    exec "$build/tools/texel-render" "$@"
    ;;
test)
    case "${1:-}" in
    --sanitize)
        shift
        use_sanitize_build
        cd "$build"
        exec ctest --output-on-failure --timeout 1800 -j2 -L 'unit|conformance' "$@"
        ;;
    --sanitize-ci)
        shift
        use_sanitize_build "${sanitize_ci_targets[@]}"
        cd "$build"
        ctest --output-on-failure --timeout 600 -j2 -L unit -E '^(CliErrors|MipLayout|CliOutputs)\.' \
            "$@"
        gpu_tests="$(IFS='|'; echo "${sanitize_ci_gpu_tests[*]}")"
        exec ctest --output-on-failure --timeout 600 -j2 -R "^(ci\.)?($gpu_tests)" "$@"
        ;;
    esac
    install_missing
    configure_and_build
    cd "$build"
    exec ctest --output-on-failure --timeout 600 -j2 "$@"
    ;;
fuzz)
    use_sanitize_build fuzzers
    target="${1:-}"
    [ $# -gt 0 ] && shift
    if [ "$target" = smoke ]; then
        fuzz_smoke "${1:-30}"
    elif [ -x "$build/fuzz/$target" ]; then
        run_fuzzer "$target" "$@"
    else
        echo "usage: tools/texel.sh fuzz smoke [SECONDS] | fuzz TARGET [libFuzzer options]" \
             "(targets: ${fuzz_targets[*]})" >&2
        exit 2
    fi
    ;;
build)
    install_missing
    configure_and_build
    ;;
*)
    echo "usage: tools/texel.sh render [texel-render options] | test [--sanitize] [ctest options]" \
         "| fuzz smoke [SECONDS] | fuzz TARGET [libFuzzer options] | build" >&2
    exit 2
    ;;
esac
