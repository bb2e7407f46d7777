# The exports checked by real readers: assimp re-import (round trip),
# the Khronos glTF validator (node + gltf-validator, installed by
# `bash cmake/setup.sh test` into <build>/npm), and Blender (skipped with a
# notice when `blender` is not on PATH). The tests run the real binary.
#   ctest -L "export|blender"   everything here;   ctest -L blender   the Blender runs only
# Every *_test.cpp builds: blender_*_test.cpp in the blender target, the rest in the export one.
file(GLOB export_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(blender_tests ${export_tests})
list(FILTER blender_tests INCLUDE REGEX "/blender_[^/]*_test\\.cpp$")
list(FILTER export_tests EXCLUDE REGEX "/blender_[^/]*_test\\.cpp$")
papilio_add_test(papilio_export_tests SOURCES ${export_tests} LIBS papilio_clip LABELS export)
papilio_add_test(papilio_blender_tests SOURCES ${blender_tests} LIBS papilio_clip PkgConfig::OPENEXR LABELS blender)
foreach(t papilio_export_tests papilio_blender_tests)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  add_dependencies(${t} papilio)
endforeach()
