#!/usr/bin/env bash
# texel's one entry point for set-up:
#   tools/texel.sh render [texel-render options]   install, build, render (default: texel.png)
#   tools/texel.sh test [ctest options]            install, build, run the whole test suite
#   tools/texel.sh test --sanitize [ctest options] the same with ASan + UBSan, in build-sanitize,
#                                                  unit and conformance suites (not in CI: slow)
#   tools/texel.sh build                           install and build only
# Missing Debian packages are installed when run as root; otherwise the one apt-get line
# needed is printed and the script exits non-zero.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TEXEL_BUILD_DIR:-$root/build}"

packages=(
    cmake ninja-build g++ pkg-config
    libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
    libglm-dev libglfw3-dev libopenimageio-dev libtomlplusplus-dev libcli11-dev
    libtinyobjloader-dev libgtest-dev libgmock-dev libbenchmark-dev
    xvfb xauth  # texel-view's window test runs under a virtual X display
)

install_missing() {
    local missing=()
    for p in "${packages[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    if [ "$(id -u)" -ne 0 ]; then
        echo "texel: missing Debian packages; run: sudo apt-get install -y ${missing[*]}" >&2
        exit 1
    fi
    echo "texel: installing ${missing[*]}" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

configure_and_build() {
    if [ ! -f "$build/build.ninja" ]; then
        cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
    fi
    cmake --build "$build" -j2
}

command="${1:-}"
[ $# -gt 0 ] && shift
case "$command" in
render)
    install_missing
    configure_and_build
    exec "$build/tools/texel-render" "$@"
    ;;
test)
    install_missing
    if [ "${1:-}" = "--sanitize" ]; then
        shift
        build="${TEXEL_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
        # Leaks that Mesa/LLVM/the Vulkan loader keep until exit are suppressed (the file says
        # which and why); texel's own leaks, and every ASan/UBSan error, fail the test. Set
        # before the build too: test discovery runs the instrumented test binaries.
        export LSAN_OPTIONS="suppressions=$root/tools/sanitize/lsan.supp:print_suppressions=0"
        # Full unwinding: the fast one stops in libstdc++ and the suppressions never match.
        export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0"
        export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
        configure_and_build -DTEXEL_SANITIZE=ON
        cd "$build"
        exec ctest --output-on-failure --timeout 1800 -j2 -L 'unit|conformance' "$@"
    fi
    configure_and_build
    cd "$build"
    exec ctest --output-on-failure --timeout 600 -j2 "$@"
    ;;
build)
    install_missing
    configure_and_build
    ;;
*)
    echo "usage: tools/texel.sh render [texel-render options] | test [ctest options] | build" >&2
    exit 2
    ;;
esac
