// lieshape: command-line front end. Subcommands live in cmd_*.cpp and register themselves.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command_registry.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lieshape: elastic shape analysis of curves in Lie groups (SO(3)^n, SE(3)^n)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("lieshape ") + LIESHAPE_VERSION);
  for (const auto& setup : lieshape::cli::command_setups()) setup(app);
  // A mistyped command: name it and list the commands (CLI11 alone says "argument not expected").
  const auto known = [&app](const std::string& name) {
    try {
      return app.get_subcommand(name) != nullptr;
    } catch (const CLI::OptionNotFound&) {
      return false;
    }
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::string names;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
      names += (names.empty() ? "" : ", ") + sub->get_name();
    std::cerr << "lieshape: error: unknown command '" << lieshape::escape(argv[1], 80) << "' (commands: " << names
              << "; lieshape --help describes them)\n";
    return 2;  // a mistake in the command line, like an unknown flag
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end here too: CLI11 prints them.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    // A mistake in the options: in the CLI's own words and exit status (CLI11's codes are 100+).
    const std::vector<CLI::App*> given = app.get_subcommands();
    const std::string command = given.empty() ? "" : " " + given.front()->get_name();
    std::cerr << "lieshape: error: " << e.what() << " (lieshape" << command << " --help lists the options)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lieshape: error: " << e.what() << "\n";
    return 1;
  }
  // A report printed to a full disk or a closed pipe is lost: say so (stdio flushes it at exit,
  // unchecked).
  std::cout.flush();
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
    std::cerr << "lieshape: error: error while writing to the standard output (disk full, or a closed pipe?)\n";
    return 1;
  }
  return 0;
}
