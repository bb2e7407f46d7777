# CPU tests of render's internals need glad's header (frame_constants.h names GL types).
papilio_add_test_folder(papilio_render LIBS papilio_render papilio_glad
                        SUBFOLDERS gl model frame passes)
