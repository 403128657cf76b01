// Subcommands register a CLI11 subcommand and the function that runs it.
#pragma once

#include <CLI/CLI.hpp>

#include "cli/defaults.h"
#include "cli/output.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace motiongen::cli {

struct Registry {
  std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
};

void add_info(CLI::App& app, Registry& registry);
void add_convert(CLI::App& app, Registry& registry);
void add_export(CLI::App& app, Registry& registry);
void add_render(CLI::App& app, Registry& registry);
void add_retarget(CLI::App& app, Registry& registry);
void add_discriminator(CLI::App& app, Registry& registry);
void add_eval(CLI::App& app, Registry& registry);
void add_generator(CLI::App& app, Registry& registry);
void add_data(CLI::App& app, Registry& registry);
void add_view(CLI::App& app, Registry& registry);
void add_reproduce(CLI::App& app, Registry& registry);
void add_launch(CLI::App& app, Registry& registry);

}  // namespace motiongen::cli
