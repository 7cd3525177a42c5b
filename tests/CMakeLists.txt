include(GoogleTest)
# What every GPU fixture checks of the validation layer (harness/validation_check.h).
add_library(texel_validation_check STATIC harness/validation_check.cpp)
target_link_libraries(texel_validation_check PUBLIC texel_memory GTest::gtest)
# The harness every GPU-path test uses: validation-checked context fixture and image comparison.
add_library(texel_test_harness STATIC harness/gpu_test.cpp harness/image_check.cpp)
target_link_libraries(texel_test_harness PUBLIC texel_engine texel_validation_check GTest::gtest)
# One test executable per area; each is every .cpp in its folder.
texel_test(unit_graph unit unit/graph texel_graph)
texel_test(gpu_graph conformance gpu_graph texel_graph texel_validation_check)
texel_test(unit_io unit unit/io texel_io)
texel_test(unit_mesh unit unit/mesh texel_mesh)
texel_test(unit_reference unit unit/reference texel_reference texel_io)
texel_test(unit_scene unit unit/scene texel_scene)
texel_test(unit_memory conformance unit/memory texel_resources texel_validation_check)
texel_test(gpu_conformance conformance conformance texel_passes texel_test_harness)
# What nearly every conformance file includes, precompiled too (TEXEL_PCH).
set(conformance_pch "${PROJECT_SOURCE_DIR}/tests/harness/gpu_test.h"
    "${PROJECT_SOURCE_DIR}/engine/scene/scene_loader.h"
    "${PROJECT_SOURCE_DIR}/passes/frame/frame_renderer.h")
if(TEXEL_PCH AND TARGET gpu_conformance)
    target_precompile_headers(gpu_conformance PRIVATE ${conformance_pch})
endif()
# The sanitizer CI's GPU subset (tools/sanitize/ci_gpu_tests.txt, run by tools/texel.sh test
# --sanitize-ci) needs a few of gpu_conformance's 72 files: gpu_conformance_ci is only those
# holding a suite the list names, so that CI's cold instrumented build compiles ~15 of them,
# not all. Its tests are named "ci.<suite>.<test>" and labelled sanitize_ci (not conformance,
# which --sanitize runs whole from gpu_conformance).
if(TEXEL_SANITIZE OR TEXEL_FUZZ)
    set(ci_list "${PROJECT_SOURCE_DIR}/tools/sanitize/ci_gpu_tests.txt")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${ci_list}")
    file(STRINGS "${ci_list}" ci_patterns REGEX "^[^#]")
    set(ci_tests) # "Suite, *TestPrefix" of each line, as found in a TEST(Suite, Test) line
    foreach(pattern IN LISTS ci_patterns)
        string(REGEX MATCH "^([A-Za-z0-9_]+/)?([A-Za-z0-9_]+)\\\\\\.([A-Za-z0-9_]*)" ok "${pattern}")
        if(ok)
            list(APPEND ci_tests "${CMAKE_MATCH_2}, *${CMAKE_MATCH_3}")
        endif()
    endforeach()
    file(GLOB conformance_sources CONFIGURE_DEPENDS conformance/*.cpp)
    set(ci_sources)
    foreach(src IN LISTS conformance_sources)
        file(STRINGS "${src}" test_lines REGEX "^ *TEST(_F|_P)?\\(")
        foreach(test IN LISTS ci_tests)
            if(test_lines MATCHES "TEST(_F|_P)?\\(${test}")
                list(APPEND ci_sources "${src}")
                break()
            endif()
        endforeach()
    endforeach()
    add_executable(gpu_conformance_ci EXCLUDE_FROM_ALL ${ci_sources})
    target_link_libraries(gpu_conformance_ci PRIVATE texel_passes texel_test_harness
                          GTest::gtest GTest::gtest_main)
    texel_test_pch(gpu_conformance_ci ${conformance_pch})
    gtest_discover_tests(gpu_conformance_ci TEST_PREFIX "ci." PROPERTIES LABELS sanitize_ci
        ENVIRONMENT "TEXEL_SOURCE_DIR=${PROJECT_SOURCE_DIR}" DISCOVERY_TIMEOUT 60)
endif()
texel_test(cli_errors unit cli texel_io texel_mip_layout_plan)
if(TARGET cli_errors)
    # Preloaded into texel-render to make one rename of its output commit fail. Not
    # instrumented: it is loaded before the sanitizer runtime of an instrumented binary.
    add_library(texel_fail_rename MODULE cli/preload/fail_rename.cpp)
    target_compile_options(texel_fail_rename PRIVATE -fno-sanitize=all)
    target_link_options(texel_fail_rename PRIVATE -fno-sanitize=all)
    target_link_libraries(texel_fail_rename PRIVATE ${CMAKE_DL_LIBS})
    target_compile_definitions(cli_errors PRIVATE TEXEL_RENDER_EXE="$<TARGET_FILE:texel-render>"
        TEXEL_FAIL_RENAME_LIB="$<TARGET_FILE:texel_fail_rename>")
    add_dependencies(cli_errors texel-render texel_fail_rename)
endif()
texel_test(viewer conformance viewer texel_io texel_reference)
if(TARGET viewer)
    target_compile_definitions(viewer PRIVATE TEXEL_VIEW_EXE="$<TARGET_FILE:texel-view>"
                                              TEXEL_RENDER_EXE="$<TARGET_FILE:texel-render>")
    add_dependencies(viewer texel-view texel-render)
endif()
texel_test(unit_mapping unit unit/mapping texel_reference texel_mesh texel_scene)
texel_test(unit_render unit unit/render texel_render)
texel_test(unit_techniques unit unit/techniques texel_passes)
# After every gtest_discover_tests above, so that ctest includes it after the tests it names:
# the longest tests start first (test_costs.cmake says why).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/test_costs.cmake")
