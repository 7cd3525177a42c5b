# libFuzzer targets (TEXEL_FUZZ=ON; clang only; build/fuzz/<name>): each drives one input
# loader without a Vulkan device and asserts its contract (fuzz/fuzz_contract.h). Seeds are
# in fuzz/corpus/<name>/, dictionaries in fuzz/dict/; tools/texel.sh fuzz runs them.
add_library(texel_fuzz_contract STATIC fuzz_contract.cpp)
target_include_directories(texel_fuzz_contract PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(texel_fuzz_contract PUBLIC texel_core_cpu)

function(texel_fuzzer name)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE texel_fuzz_contract ${ARGN})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
    # The seeds and every input the fuzzer once crashed on (fuzz/regressions/<name>/), run once
    # each as a unit test: a fixed crash stays fixed in the sanitizer run.
    set(inputs "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
        list(APPEND inputs "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
    endif()
    add_test(NAME fuzz_inputs.${name} COMMAND ${name} -runs=0 ${inputs})
    set_tests_properties(fuzz_inputs.${name} PROPERTIES LABELS unit
        ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endfunction()

texel_fuzzer(scene_fuzzer texel_scene texel_passes)
texel_fuzzer(obj_fuzzer texel_mesh)
texel_fuzzer(image_fuzzer texel_io)
texel_fuzzer(mip_layout_fuzzer texel_mip_layout_plan)
texel_fuzzer(gltf_fuzzer texel_mesh)

add_custom_target(fuzzers DEPENDS scene_fuzzer obj_fuzzer image_fuzzer mip_layout_fuzzer
                                  gltf_fuzzer)
