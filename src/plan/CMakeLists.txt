# The flight planner (MODEL.md §8): chooses a control schedule that flies a path.
# It sits above physics and knows nothing of frames, meshes or GL.
find_package(glm REQUIRED)
add_library(papilio_plan STATIC flight_limits.cpp smooth_curve.cpp reference_path.cpp guide_reference.cpp planner.cpp plan_report.cpp wind_check.cpp separation.cpp group_planner.cpp clearance.cpp route.cpp)
target_link_libraries(papilio_plan PUBLIC papilio_physics papilio_world papilio_base papilio_options glm::glm)
