# The render-farm recipes of docs/farm.md on real engines (GNU parallel and the
# placeholder tests are in tests/cli/farm_gltest.cpp). The Slurm test starts
# its own single-node cluster and stops it; it skips (77) where Slurm is missing.
add_test(NAME SlurmFarm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_farm_test.sh $<TARGET_FILE:papilio>
          ${PROJECT_BINARY_DIR}/test_scratch/slurm)
add_test(NAME OpenJobDescriptionScript
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openjd_script_test.sh $<TARGET_FILE:papilio>
          ${PROJECT_BINARY_DIR}/test_scratch/openjd)
add_test(NAME OpenJobDescriptionCachedScript
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openjd_cached_script_test.sh $<TARGET_FILE:papilio>
          ${PROJECT_BINARY_DIR}/test_scratch/openjd_cached)
set_tests_properties(SlurmFarm OpenJobDescriptionScript OpenJobDescriptionCachedScript PROPERTIES
  LABELS "farm;gl" SKIP_RETURN_CODE 77 TIMEOUT 300)
