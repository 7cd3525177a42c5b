# Every technique's pass, plus the registry and the frame renderer, in one library.
file(GLOB_RECURSE pass_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(texel_passes STATIC ${pass_sources})
target_include_directories(texel_passes PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(texel_passes PUBLIC texel_render texel_shaders)
# TEXEL_PCH (cmake/Modules.cmake; CI's fresh builds): what most pass files include, compiled once
# (~1-2 s less per file of ~43).
if(TEXEL_PCH)
    target_precompile_headers(texel_passes PRIVATE "${PROJECT_SOURCE_DIR}/passes/technique.h"
        "${PROJECT_SOURCE_DIR}/engine/render/pipeline.h" <glm/glm.hpp> <algorithm> <cmath> <map>
        <memory> <optional> <string> <vector>)
endif()
