// lieshape: command-line front end. Subcommands live in cmd_*.cpp and register themselves.
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/command_registry.hpp"
#include "core/error.hpp"

namespace lieshape::cli {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open '" + path + "' for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error("error while reading '" + path + "'");
  return ss.str();
}

void write_file(const std::string& path, const std::string& contents) {
  if (path == "-") {
    std::cout << contents;
    return;
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("cannot open '" + path + "' for writing");
  out << contents;
  if (!out) throw Error("error while writing '" + path + "'");
}

}  // namespace lieshape::cli

int main(int argc, char** argv) {
  CLI::App app{"lieshape: elastic shape analysis of curves in Lie groups (SO(3)^n, SE(3)^n)"};
  app.require_subcommand(1);
  for (const auto& setup : lieshape::cli::command_setups()) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "lieshape: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
