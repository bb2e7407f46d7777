// papilio keys: every scene key and what it accepts (docs/scene-keys.md is its --markdown).
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "io/scene/scene_key_reference.h"

namespace papilio::cli {

void register_keys(CLI::App& app, CommandAction& action) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand("keys", "List every scene key and the values it accepts");
  c->add_flag("--markdown", *markdown, "Print the reference as Markdown (docs/scene-keys.md)");
  c->callback([markdown, &action] {
    action = [markdown](const CommonOptions&) {
      std::cout << (*markdown ? io::scene_key_markdown() : io::scene_key_text());
      return 0;
    };
  });
}

}  // namespace papilio::cli
