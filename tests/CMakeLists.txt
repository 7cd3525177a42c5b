include(GoogleTest)
# One test executable per area; each is every .cpp in its folder.
texel_test(unit_graph unit unit/graph texel_graph)
texel_test(unit_io unit unit/io texel_io)
texel_test(unit_mesh unit unit/mesh texel_mesh)
texel_test(unit_reference unit unit/reference texel_reference texel_io)
texel_test(unit_scene unit unit/scene texel_scene)
texel_test(unit_memory conformance unit/memory texel_resources)
add_subdirectory(conformance)
