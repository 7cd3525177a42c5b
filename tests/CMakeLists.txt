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
