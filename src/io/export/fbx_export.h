#pragma once
// FBX through Blender's own exporter. assimp 5.2.5's FBX writers
// lose the animation (binary: unreadable; ASCII: 2 keys of 61), so
// write_fbx writes the animated .glb to a temporary folder and runs
//   blender -b --factory-startup --python-exit-code 1 --python <script> -- in.glb out.fbx ...
// with the conversion script that ships in src/tools/blender/. The script
// sets the scene to the export fps, imports the .glb, exports FBX with
// bake_anim_use_nla_strips=False (Blender 3.4 keeps the glTF animation as
// an NLA strip and would otherwise drop it), re-imports the FBX into an empty
// scene and reports the key counts it finds; write_fbx checks them against
// the frame count before renaming the file into place.

#include <filesystem>
#include <optional>
#include <string>

#include "io/export/animation_export.h"
#include "io/file/child_process.h"  // find_program_on_path

namespace papilio::io {

struct FbxReport {
  std::size_t frames_expected = 0;
  std::size_t body_keys = 0;  // keys per body transform curve found on re-import
  double seconds = 0;
};

// InputError (exit 2) when the folder is missing or unwritable, or when
// blender is not installed (naming the Debian package); std::runtime_error
// when Blender fails or the re-import lost keys (no file is left behind).
FbxReport write_fbx(const AnimationExportInput& in, const std::filesystem::path& path,
                    const std::filesystem::path& conversion_script);

}  // namespace papilio::io
