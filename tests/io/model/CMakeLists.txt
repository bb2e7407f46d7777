find_package(assimp REQUIRED)
find_package(nlohmann_json REQUIRED)
# The hand-written glTF files need a JSON writer; the animation tests build assimp nodes.
papilio_add_test_folder(papilio_io_model LIBS papilio_io_model nlohmann_json::nlohmann_json
                        assimp::assimp)
