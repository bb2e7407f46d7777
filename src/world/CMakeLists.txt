# The world the butterfly flies in (DESIGN.md "world"): the artist's set and
# the ground, for geometry queries. Embree 3 (Debian's libembree-dev) answers
# them: its closest-point query and ray casts over a BVH it builds and keeps,
# the library Blender's Cycles uses, so papilio writes no BVH of its own.
find_package(glm REQUIRED)
find_package(embree 3 REQUIRED)
add_library(papilio_world STATIC solid_world.cpp triangle_distance.cpp)
target_link_libraries(papilio_world PUBLIC papilio_base papilio_options glm::glm PRIVATE embree)
