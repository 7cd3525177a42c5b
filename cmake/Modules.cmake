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

# texel_test(NAME LABEL DIR DEPS...): one GoogleTest executable from every .cpp in DIR.
function(texel_test name label dir)
    file(GLOB sources CONFIGURE_DEPENDS "${dir}/*.cpp")
    if(NOT sources)
        return()
    endif()
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    # Suites named *Assets* use ../shared/assets: they are labelled `assets` instead.
    gtest_discover_tests(${name} TEST_FILTER "-*Assets*" PROPERTIES LABELS ${label}
        ENVIRONMENT "TEXEL_SOURCE_DIR=${PROJECT_SOURCE_DIR}" DISCOVERY_TIMEOUT 60)
    gtest_discover_tests(${name} TEST_FILTER "*Assets*" TEST_SUFFIX ".assets"
        PROPERTIES LABELS assets
        ENVIRONMENT "TEXEL_SOURCE_DIR=${PROJECT_SOURCE_DIR}" DISCOVERY_TIMEOUT 60)
endfunction()
