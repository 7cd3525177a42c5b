texel_compile_shaders(texel_shaders "${CMAKE_CURRENT_SOURCE_DIR}")
