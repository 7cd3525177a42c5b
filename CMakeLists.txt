cmake_minimum_required(VERSION 3.25)
project(texel LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
# LLVM's lld (Debian lld, which tools/texel.sh installs) where it is there: it links texel-render
# in 0.8 CPU s against GNU ld's 3.2 s, and a build links ~30 executables, never cached by ccache.
find_program(TEXEL_LD_LLD ld.lld)
option(TEXEL_USE_LLD "link with lld (-fuse-ld=lld) when ld.lld is installed" ON)
if(TEXEL_USE_LLD AND TEXEL_LD_LLD)
    add_link_options(-fuse-ld=lld)
endif()
# AddressSanitizer + UndefinedBehaviorSanitizer (tools/texel.sh test --sanitize; its own build
# folder). Leaks from the Vulkan driver are suppressed by tools/sanitize/lsan.supp.
option(TEXEL_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(TEXEL_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets in fuzz/ (tools/texel.sh fuzz). Clang only; implies TEXEL_SANITIZE, and
# every library gets libFuzzer's coverage instrumentation, so this one build serves both the
# fuzz targets and the sanitizer test run.
option(TEXEL_FUZZ "build the libFuzzer targets in fuzz/ (clang, with ASan + UBSan)" OFF)
if(TEXEL_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "TEXEL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
    endif()
    if(NOT TEXEL_SANITIZE)
        add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                            -fno-sanitize-recover=undefined)
        add_link_options(-fsanitize=address,undefined)
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
# Debian 12's OpenImageIO CMake config names files the package does not ship (opencv4,
# PyImath), so it is found through pkg-config instead.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO Imath)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(glfw3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

include(cmake/Shaders.cmake)
include(cmake/Modules.cmake)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(passes)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
if(TEXEL_FUZZ)
    add_subdirectory(fuzz)
endif()
