// ilp: the command line over the logic library — a Prolog engine and a Progol-style
// inductive logic programming learner. Each subcommand lives in its own cmd_*.cpp.
#include <CLI/CLI.hpp>

#include <iostream>

#include "commands.hpp"
#include "output.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "ilp — Onlooker's Prolog engine and Progol-style ILP learner.\n"
      "Run Prolog (`ilp run`), check and convert clause files (`ilp check`, `ilp convert`),\n"
      "and induce rules from examples (`ilp learn`). `ilp <command> --help` for each."};
  app.require_subcommand(1);
  register_run_command(app);
  register_check_convert_commands(app);
  register_learn_commands(app);
  register_builtins_command(app);
  install_output_buffer();
  int rc = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::cout.flush();
    rc = app.exit(e);
  }
  finish_output_buffer();
  return rc;
}
