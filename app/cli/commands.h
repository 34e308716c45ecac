// Subcommand registry. Each cmd_*.cpp adds its subcommand to the CLI11 app with
//   EYESIM_COMMAND(order, registerFn);   where  void registerFn(CLI::App& app);
// Callbacks run during parsing and throw eyesim::InputError (exit 2), BackendError (exit 3).
#pragma once

#include <CLI/CLI.hpp>

namespace eyesim::cli {

using CommandRegistrar = void (*)(CLI::App& app);

// Records a registrar; main() calls them in ascending `order` (the order of `eyesim --help`).
bool registerCommand(int order, CommandRegistrar registrar);

} // namespace eyesim::cli

#define EYESIM_COMMAND(order, fn) \
    [[maybe_unused]] static const bool kEyesimCommand_##fn = ::eyesim::cli::registerCommand(order, fn)
