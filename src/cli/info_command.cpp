// papilio info: version, GL backend, GL_RENDERER, GL_VERSION, assimp version.
#include <iostream>

#include "cli/commands.h"
#include "io/model/assimp_version.h"
#include "render/gl/gl_context.h"

namespace papilio::cli {

void register_info(CLI::App& app, CommandAction& action) {
  auto backend = std::make_shared<std::string>("osmesa");
  CLI::App* c = app.add_subcommand("info", "Version, GL backend and renderer, assimp version");
  c->add_option("--gl", *backend, "GL backend: osmesa (default) or egl");
  c->callback([backend, &action] {
    action = [backend](const CommonOptions&) {
      const auto context = render::create_gl_context(render::parse_gl_backend(*backend));
      std::cout << "papilio " << PAPILIO_VERSION << "\n"
                << "gl backend: " << context->backend_name() << "\n"
                << "GL_RENDERER: " << context->renderer() << "\n"
                << "GL_VERSION: " << context->version() << "\n"
                << "assimp: " << io::assimp_version() << "\n";
      return 0;
    };
  });
}

}  // namespace papilio::cli
