//! fdyn: the command line. `fdyn --help` lists the sub-commands.
#include <csignal>
#include <iostream>

#include "cmd_montecarlo.hpp"
#include "commands.hpp"
#include "fdyn/io/errors.hpp"

int main(int argc, char** argv) {
  using namespace fdyn::cli;
  CLI::App app{"fdyn - flight dynamics toolkit (tiltrotor, high-angle-of-attack, generic rigid body)\n"
               "Axes: GOST 20058 (body X forward, Y up, Z right); SI inside, degrees in files and outputs.",
               "fdyn"};
  app.set_version_flag("--version", std::string("fdyn ") + FDYN_VERSION);
  app.require_subcommand(1);
  Action action;
  for (Registrar r : {&register_run, &register_batch, &register_montecarlo, &register_rotor, &register_trim, &register_results}) r(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!action) return kUsage;
  try {
    return action();
  } catch (const fdyn::InputError& e) {
    std::cerr << "fdyn: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const fdyn::NumericalError& e) {
    std::cerr << "fdyn: numerical failure: " << e.what() << "\n";
    return kNumerical;
  } catch (const std::exception& e) {
    std::cerr << "fdyn: error: " << e.what() << "\n";
    return kIoError;
  }
}
