# Every shaders/<technique>/<name>.<stage>.glsl becomes a C header
# build/shaders/<technique>/<name>.<stage>.h holding `spv_<technique>_<name>_<stage>`,
# so SPIR-V is compiled at build time, embedded in the binaries, and never committed.
# A source declared with texel_shader_variants() is compiled once per variant instead
# (see shaders/CMakeLists.txt for the convention).
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# texel_shader_header(ROOT REL NAME STAGE DEFINES): one glslang run of ROOT/REL with -D<define>
# for each entry of the list DEFINES, to build/shaders/<dir of REL>/NAME.STAGE.h holding
# `spv_<dir>_NAME_STAGE`. The header is appended to the global property TEXEL_SHADER_HEADERS.
function(texel_shader_header root rel name stage defines)
    get_filename_component(dir "${rel}" DIRECTORY)
    string(MAKE_C_IDENTIFIER "spv_${dir}_${name}_${stage}" var)
    set(out "${CMAKE_BINARY_DIR}/shaders/${dir}/${name}.${stage}.h")
    set(flags)
    foreach(define IN LISTS defines)
        list(APPEND flags "-D${define}")
    endforeach()
    # The depfile lists the included files: editing an include rebuilds every header using it.
    add_custom_command(
        OUTPUT "${out}"
        COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_BINARY_DIR}/shaders/${dir}"
        COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.3 -S ${stage} ${flags}
                -I${root}/common -g --vn ${var} --depfile "${out}.d" -o "${out}" "${root}/${rel}"
        DEPFILE "${out}.d"
        DEPENDS "${root}/${rel}"
        COMMENT "glslang ${rel} -> ${name}.${stage}.h"
        VERBATIM)
    set_property(GLOBAL APPEND PROPERTY TEXEL_SHADER_HEADERS "${out}")
endfunction()

# texel_shader_variants(<technique>/<name>.<stage>.glsl  VARIANT DEFINES  [VARIANT DEFINES ...]):
# one header per variant, build/shaders/<technique>/<name>_VARIANT.<stage>.h holding
# `spv_<technique>_<name>_VARIANT_<stage>`, compiled with DEFINES, a quoted list such as
# "FMT=rgba8;SRGB=1" ("" for none). The path is relative to the calling CMakeLists.txt (shaders/).
# The source itself is then not compiled as a plain shader. Call before texel_compile_shaders().
function(texel_shader_variants rel)
    get_property(done GLOBAL PROPERTY TEXEL_SHADERS_COMPILED)
    if(done)
        message(FATAL_ERROR "texel_shader_variants(${rel}): call it before texel_compile_shaders()")
    endif()
    set(root "${CMAKE_CURRENT_SOURCE_DIR}")
    get_filename_component(fname "${rel}" NAME)
    string(REGEX MATCH "^(.+)\\.([a-z]+)\\.glsl$" ok "${fname}")
    if(NOT ok OR NOT EXISTS "${root}/${rel}")
        message(FATAL_ERROR "texel_shader_variants(${rel}): no shader <technique>/<name>.<stage>.glsl there")
    endif()
    set(stem "${CMAKE_MATCH_1}")
    set(stage "${CMAKE_MATCH_2}")
    math(EXPR pairs "(${ARGC} - 1) / 2")
    math(EXPR odd "(${ARGC} - 1) % 2")
    if(pairs EQUAL 0 OR odd)
        message(FATAL_ERROR "texel_shader_variants(${rel}): expected pairs of VARIANT \"DEFINES\"")
    endif()
    # ARGV<i>, not ARGN: a quoted "A=1;B=2" stays one argument there.
    foreach(i RANGE 1 ${pairs})
        math(EXPR n "2 * ${i} - 1")
        math(EXPR d "2 * ${i}")
        texel_shader_header("${root}" "${rel}" "${stem}_${ARGV${n}}" "${stage}" "${ARGV${d}}")
    endforeach()
    set_property(GLOBAL APPEND PROPERTY TEXEL_SHADER_VARIANT_SOURCES "${root}/${rel}")
endfunction()

# texel_compile_shaders(TARGET ROOT): every ROOT/<technique>/<name>.<stage>.glsl not declared
# with texel_shader_variants() as one header, plus the declared variants; TARGET is an
# interface library that builds them all and puts build/ on the include path.
function(texel_compile_shaders target root)
    set_property(GLOBAL PROPERTY TEXEL_SHADERS_COMPILED TRUE)
    get_property(variant_sources GLOBAL PROPERTY TEXEL_SHADER_VARIANT_SOURCES)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${root}/*.glsl")
    foreach(src ${sources})
        file(RELATIVE_PATH rel "${root}" "${src}")
        get_filename_component(dir "${rel}" DIRECTORY)
        if(dir STREQUAL "common" OR dir STREQUAL "")
            continue()  # includes, not shaders
        endif()
        if(src IN_LIST variant_sources)
            continue()  # compiled per variant already
        endif()
        get_filename_component(fname "${rel}" NAME)
        string(REGEX MATCH "^(.+)\\.([a-z]+)\\.glsl$" ok "${fname}")
        if(NOT ok)
            message(FATAL_ERROR "shader ${rel}: name must be <name>.<stage>.glsl")
        endif()
        texel_shader_header("${root}" "${rel}" "${CMAKE_MATCH_1}" "${CMAKE_MATCH_2}" "")
    endforeach()
    get_property(outputs GLOBAL PROPERTY TEXEL_SHADER_HEADERS)
    add_custom_target(${target}_spirv DEPENDS ${outputs})
    add_library(${target} INTERFACE)
    add_dependencies(${target} ${target}_spirv)
    target_include_directories(${target} INTERFACE "${CMAKE_BINARY_DIR}")
endfunction()
