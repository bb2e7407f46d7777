// papilio keys: the scene-key reference comes from the key table, and
// docs/scene-keys.md is exactly its --markdown.
#include <string>

#include <gtest/gtest.h>

#include "support/command_line.h"

namespace papilio::testing {
namespace {

TEST(KeysCommand, DocsSceneKeysIsTheMarkdownTheTableMakes) {
  const CommandResult r = run_papilio("keys --markdown");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(file_text(std::string(PAPILIO_SOURCE_DIR) + "/docs/scene-keys.md"), r.out)
      << "docs/scene-keys.md is stale: remake it with `build/papilio keys --markdown > "
         "docs/scene-keys.md`";
}

TEST(KeysCommand, ListsEveryKeyWithWhatItAccepts) {
  const CommandResult r = run_papilio("keys");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line :
       {"stroke.phi_up_deg", "render.video_crf", "flock.count", "an integer in [0, 63]"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line;
  const CommandResult md = run_papilio("keys --markdown");
  EXPECT_NE(md.out.find("## [render]"), std::string::npos);
  EXPECT_NE(md.out.find("| `render.video_crf` | an integer in [0, 63] |"), std::string::npos);
}

}  // namespace
}  // namespace papilio::testing
