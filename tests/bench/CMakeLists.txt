# Benchmarks are not tests: they print figures and are never run by ctest.
if(NOT PAPILIO_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(papilio_physics_bench physics_bench.cpp)
target_link_libraries(papilio_physics_bench PRIVATE papilio_physics papilio_plan benchmark::benchmark papilio_options)

# End-to-end render throughput and peak memory (plain program, not Google
# Benchmark): build/tests/bench/papilio_render_bench [--reps N] [--no-long]
add_executable(papilio_render_bench render_bench.cpp)
target_link_libraries(papilio_render_bench PRIVATE papilio_clip papilio_io_export papilio_options)
target_compile_definitions(papilio_render_bench PRIVATE PAPILIO_SOURCE_DIR="${PAPILIO_SOURCE_DIR}")

# The EXR encoder alone, the ceiling of an all-passes EXR render:
# build/tests/bench/papilio_exr_encode_bench [--reps N]
add_executable(papilio_exr_encode_bench exr_encode_bench.cpp)
target_include_directories(papilio_exr_encode_bench PRIVATE ${PAPILIO_SOURCE_DIR}/tests)
target_link_libraries(papilio_exr_encode_bench PRIVATE papilio_clip papilio_io_exr
                      PkgConfig::OPENEXR papilio_options)

# Planning round a generated set, end to end (file, BVH, route, plan, every
# step checked): build/tests/bench/papilio_set_plan_bench [--reps N]
add_executable(papilio_set_plan_bench set_plan_bench.cpp)
target_link_libraries(papilio_set_plan_bench PRIVATE papilio_clip papilio_io_export papilio_options)
