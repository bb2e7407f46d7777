# Benchmarks are not tests: they print figures and are never run by ctest.
if(NOT PAPILIO_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(papilio_physics_bench physics_bench.cpp)
target_link_libraries(papilio_physics_bench PRIVATE papilio_physics benchmark::benchmark papilio_options)
