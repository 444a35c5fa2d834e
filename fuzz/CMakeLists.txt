# libFuzzer targets (ROTVIZ_FUZZ=ON, clang): the rotation spec parser, the scene-file loader,
# the PNG reader of `rotviz diff`, mesh loading through the project's assimp wrapper, and the
# decoder of the mesh importer's reply from its child process. The libraries are built
# with -fsanitize=fuzzer-no-link,address,undefined (see the top-level CMakeLists.txt); seed
# corpora are in tests/fuzz/corpus/<target>/. scripts/fuzz.sh builds and runs them.
foreach(target rotation_spec png mesh mesh_reply scene)
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target}_fuzz PRIVATE rotviz_warnings)
endforeach()
target_link_libraries(rotation_spec_fuzz PRIVATE rotviz::scene rotviz::core)
target_link_libraries(png_fuzz PRIVATE rotviz::image)
target_link_libraries(mesh_fuzz PRIVATE rotviz::scene)
target_link_libraries(mesh_reply_fuzz PRIVATE rotviz::scene)
target_link_libraries(scene_fuzz PRIVATE rotviz::scene)
