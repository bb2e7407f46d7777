# One library per layer of DESIGN.md; the link graph enforces the one-way
# arrows: base <- physics <- anim <- scene <- render, io's parts use
# physics/anim/scene, clip assembles a clip from them all, cli parses options
# and calls clip.
foreach(layer base physics world plan anim scene io render clip cli tools)
  add_subdirectory(${layer})
endforeach()
