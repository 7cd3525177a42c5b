# Every shaders/<technique>/<name>.<stage>.glsl becomes a C header
# build/shaders/<technique>/<name>.<stage>.h holding `spv_<technique>_<name>_<stage>`,
# so SPIR-V is compiled at build time, embedded in the binaries, and never committed.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

function(texel_compile_shaders target root)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${root}/*.glsl")
    set(outputs)
    foreach(src ${sources})
        file(RELATIVE_PATH rel "${root}" "${src}")
        get_filename_component(dir "${rel}" DIRECTORY)
        if(dir STREQUAL "common" OR dir STREQUAL "")
            continue()  # includes, not shaders
        endif()
        get_filename_component(fname "${rel}" NAME)
        string(REGEX MATCH "^(.+)\\.([a-z]+)\\.glsl$" ok "${fname}")
        if(NOT ok)
            message(FATAL_ERROR "shader ${rel}: name must be <name>.<stage>.glsl")
        endif()
        set(stem "${CMAKE_MATCH_1}")
        set(stage "${CMAKE_MATCH_2}")
        string(MAKE_C_IDENTIFIER "spv_${dir}_${stem}_${stage}" var)
        set(out "${CMAKE_BINARY_DIR}/shaders/${dir}/${stem}.${stage}.h")
        add_custom_command(
            OUTPUT "${out}"
            COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_BINARY_DIR}/shaders/${dir}"
            COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.3 -S ${stage}
                    -I${root}/common -g --vn ${var} --depfile "${out}.d" -o "${out}" "${src}"
            DEPFILE "${out}.d"
            DEPENDS "${src}"
            COMMENT "glslang ${rel}"
            VERBATIM)
        list(APPEND outputs "${out}")
    endforeach()
    add_custom_target(${target}_spirv DEPENDS ${outputs})
    add_library(${target} INTERFACE)
    add_dependencies(${target} ${target}_spirv)
    target_include_directories(${target} INTERFACE "${CMAKE_BINARY_DIR}")
endfunction()
