# One library per layer of DESIGN.md; the link graph enforces the one-way
# arrows: physics <- anim <- scene <- render, io uses physics/anim/scene, cli uses all.
foreach(layer physics anim scene io render cli tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
