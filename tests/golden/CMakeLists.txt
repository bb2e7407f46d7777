# Golden-image, analytic image and determinism tests (DESIGN.md "Golden-image
# tests"). They need a live GL context: named *GLTest, labelled gl.
# Regenerate the goldens on purpose with PAPILIO_UPDATE_GOLDENS=1 (see
# golden_gltest.cpp and GOLDEN_INFO.txt).
papilio_add_test_folder(papilio_golden
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/golden_image.cpp
  LIBS papilio_clip papilio_butterfly_asset papilio_io_image papilio_io_model papilio_render
       papilio_scene papilio_anim)
# The split-render test runs the real binary.
add_dependencies(papilio_golden_gltests papilio)
# The README's gallery script remakes every still (into the build tree).
add_test(NAME GalleryGLTest.MakeGalleryRemakesEveryStill
         COMMAND bash ${PAPILIO_SOURCE_DIR}/docs/gallery/make_gallery.sh $<TARGET_FILE:papilio>
                 ${PROJECT_BINARY_DIR}/test_scratch/gallery)
set_tests_properties(GalleryGLTest.MakeGalleryRemakesEveryStill PROPERTIES
  LABELS gl PASS_REGULAR_EXPRESSION "wrote 8 stills")
