# io/ holds one library per job (DESIGN.md layout); each lists its sources by
# name and links only what its job needs, so the linker keeps the arrows:
# only model/, export/ and guide/ see assimp, only scene/ sees toml++.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
foreach(part file image scene frames model export controls guide wind video exr plot cache)
  add_subdirectory(${part})
endforeach()
