# One library per layer of DESIGN.md; the link graph enforces the one-way
# arrows: base <- physics <- anim <- scene <- render, io's parts use
# physics/anim/scene, cli uses all.
foreach(layer base physics plan anim scene io render cli tools)
  add_subdirectory(${layer})
endforeach()
