# One test folder per part of src/io/, each linking only its part.
foreach(part file image scene frames model export controls guide wind video exr plot cache)
  add_subdirectory(${part})
endforeach()
