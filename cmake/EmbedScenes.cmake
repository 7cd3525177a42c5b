# cmake -DOUT=file.inc -DSCENES="a.toml;b.toml" -P EmbedScenes.cmake
# Writes one `{"NAME", R"texel_scene(TEXT)texel_scene"},` line per scene file, NAME being the
# file's stem, for engine/scene/builtin_scenes.cpp to include inside an array initializer.
set(delimiter "texel_scene")
set(content "// Generated from scenes/*.toml by cmake/EmbedScenes.cmake; edit those files.\n")
foreach(scene IN LISTS SCENES)
    get_filename_component(name "${scene}" NAME_WE)
    file(READ "${scene}" text)
    string(FIND "${text}" ")${delimiter}\"" clash)
    if(NOT clash EQUAL -1)
        message(FATAL_ERROR "${scene} contains ')${delimiter}\"', which ends the embedded string")
    endif()
    string(APPEND content "{\"${name}\", R\"${delimiter}(${text})${delimiter}\"},\n")
endforeach()
file(WRITE "${OUT}.new" "${content}")
file(COPY_FILE "${OUT}.new" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.new")
