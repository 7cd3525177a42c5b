# texel_module(NAME DIR DEPS...): a static library from every .cpp below DIR.
# Globbing keeps modules independent: adding a file never edits a shared CMake list.
function(texel_module name dir)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${dir}/*.cpp")
    if(sources)
        add_library(${name} STATIC ${sources})
        target_include_directories(${name} PUBLIC "${PROJECT_SOURCE_DIR}")
        target_link_libraries(${name} PUBLIC ${ARGN})
    else()  # a module still being written: headers only
        add_library(${name} INTERFACE)
        target_include_directories(${name} INTERFACE "${PROJECT_SOURCE_DIR}")
        target_link_libraries(${name} INTERFACE ${ARGN})
    endif()
endfunction()

# TEXEL_PCH: a test executable of 20 or more files compiles GoogleTest and the common standard
# headers once, as a precompiled header, instead of in every file (~1.3 s of a test file's
# ~2.3 s parse); texel_passes does the same with its own (passes/CMakeLists.txt). Smaller
# targets gain nothing: the header costs 6-8 CPU s at -g1, a file saves ~0.7 s. CI's fresh
# builds turn it on (tools/texel.sh, TEXEL_CI); off otherwise:
# ccache does not cache a build that uses a precompiled header unless told to be sloppy, and
# every file must keep compiling without it.
option(TEXEL_PCH "precompile the common headers of texel_passes and the conformance tests" OFF)
function(texel_test_pch name)
    if(TEXEL_PCH)
        target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <algorithm> <cmath> <cstdio>
                                  <cstring> <filesystem> <fstream> <string> <vector> ${ARGN})
    endif()
endfunction()

# texel_test(NAME LABEL DIR DEPS...): one GoogleTest executable from every .cpp in DIR.
function(texel_test name label dir)
    file(GLOB sources CONFIGURE_DEPENDS "${dir}/*.cpp")
    if(NOT sources)
        return()
    endif()
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    list(LENGTH sources count)
    if(count GREATER_EQUAL 20)
        texel_test_pch(${name})
    endif()
    # Suites named *Assets* use ../shared/assets: they are labelled `assets` instead.
    gtest_discover_tests(${name} TEST_FILTER "-*Assets*" PROPERTIES LABELS ${label}
        ENVIRONMENT "TEXEL_SOURCE_DIR=${PROJECT_SOURCE_DIR}" DISCOVERY_TIMEOUT 60)
    gtest_discover_tests(${name} TEST_FILTER "*Assets*" TEST_SUFFIX ".assets"
        PROPERTIES LABELS assets
        ENVIRONMENT "TEXEL_SOURCE_DIR=${PROJECT_SOURCE_DIR}" DISCOVERY_TIMEOUT 60)
endfunction()
