// ilp: the command line over the logic library (engine, clause sets, learner).
#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"ilp — a Prolog engine and Progol-style inductive logic programming learner"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
