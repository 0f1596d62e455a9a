// Subcommands of `ilp`, each registered on the CLI11 app by its own file in logic/app/.
#pragma once

#include <CLI/CLI.hpp>

/// `ilp learn` (induce a theory) and `ilp settings` (the learner's settings table).
void register_learn_commands(CLI::App& app);
/// `ilp run` (consult files, run goals or a top level).
void register_run_command(CLI::App& app);
/// `ilp check` (diagnostics for Prolog and clause-set files) and `ilp convert` (.pl <-> .json).
void register_check_convert_commands(CLI::App& app);
/// `ilp builtins` (the builtin table with modes and docs).
void register_builtins_command(CLI::App& app);
