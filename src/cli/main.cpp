// motiongen command line: parses arguments and calls the library. Results go
// to stdout; errors are one line on stderr, "motiongen: error: ...", exit 2.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "motiongen/mocap/error.h"
#include "motiongen/scene/scene.h"
#include "motiongen_version.h"

int main(int argc, char** argv) {
  motiongen::scene::register_scene_readers();  // FBX, glTF and Collada through assimp
  CLI::App app{"motiongen: recognise, generate and convert human motion capture (ASF/AMC, BVH)", "motiongen"};
  app.set_version_flag("--version", std::string("motiongen ") + MOTIONGEN_VERSION);
  app.require_subcommand(1);
  motiongen::cli::Registry registry;
  motiongen::cli::add_info(app, registry);
  motiongen::cli::add_convert(app, registry);
  motiongen::cli::add_export(app, registry);
  motiongen::cli::add_render(app, registry);
  motiongen::cli::add_retarget(app, registry);
  motiongen::cli::add_discriminator(app, registry);
  motiongen::cli::add_eval(app, registry);
  motiongen::cli::add_generator(app, registry);
  motiongen::cli::add_data(app, registry);
  motiongen::cli::add_view(app, registry);
  motiongen::cli::add_reproduce(app, registry);
  motiongen::cli::add_launch(app, registry);
  for (CLI::App* sub : app.get_subcommands({}))
    sub->set_version_flag("--version", std::string("motiongen ") + MOTIONGEN_VERSION);
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "motiongen: error: unknown command '" << argv[1] << "' (commands: " << names << ")\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    motiongen::cli::print_error(e.what(), " (see motiongen --help)");
    return 2;
  }
  try {
    for (const auto& [sub, run] : registry.commands)
      if (sub->parsed()) return run();
  } catch (const motiongen::Error& e) {
    motiongen::cli::print_error(e.what());
    return 2;
  } catch (const std::exception& e) {
    motiongen::cli::print_error(e.what());
    return 2;
  }
  return 2;
}
