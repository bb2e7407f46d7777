papilio_add_test_folder(papilio_tools
  LIBS papilio_butterfly_asset papilio_garden_asset papilio_io_model papilio_io_export)
# The tests run the real generator executables.
add_dependencies(papilio_tools_tests make_butterfly make_garden)
target_compile_definitions(papilio_tools_tests PRIVATE
  MAKE_BUTTERFLY_EXE="$<TARGET_FILE:make_butterfly>" MAKE_GARDEN_EXE="$<TARGET_FILE:make_garden>")
