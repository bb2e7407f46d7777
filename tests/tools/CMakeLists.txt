papilio_add_test_folder(papilio_tools LIBS papilio_butterfly_asset papilio_io_model papilio_io_export)
# The tests run the real generator executable.
add_dependencies(papilio_tools_tests make_butterfly)
target_compile_definitions(papilio_tools_tests PRIVATE MAKE_BUTTERFLY_EXE="$<TARGET_FILE:make_butterfly>")
