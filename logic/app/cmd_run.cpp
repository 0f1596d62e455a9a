// `ilp run`: consult Prolog files and run a goal (or an interactive top level).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "onlooker/logic/engine.hpp"

using namespace onlooker::logic;

namespace {

struct RunOptions {
  std::vector<std::string> files;
  std::vector<std::string> goals;
  bool all = false;
  uint64_t inferences = 0;
  uint32_t depth = 0;
  double seconds = 0;
  uint64_t memory_mb = 0;
  bool quiet = false;
};

Limits limits_of(const RunOptions& o) {
  Limits l;
  l.inferences = o.inferences;
  l.depth = o.depth;
  l.seconds = o.seconds;
  l.heap_cells = o.memory_mb * (1024 * 1024 / 8);
  return l;
}

// Prints one solution's bindings as SWI does: "X = a,\nY = b." or "true."
void print_solution(const Query& q, std::ostream& out) {
  auto b = q.bindings();
  if (b.empty()) {
    out << "true.\n";
    return;
  }
  for (size_t i = 0; i < b.size(); ++i)
    out << b[i].first << " = " << b[i].second << (i + 1 < b.size() ? ",\n" : ".\n");
}

// Runs one goal; returns true when it succeeded at least once.
bool run_goal(Engine& engine, const std::string& goal, const RunOptions& o, bool& errored) {
  Query q = engine.query(goal, limits_of(o));
  bool any = false;
  while (q.next()) {
    any = true;
    if (!o.quiet) print_solution(q, std::cout);
    if (!o.all) break;
  }
  if (q.outcome() == Outcome::Error) {
    errored = true;
    std::cout.flush();
    std::cerr << "error: goal " << goal << ": " << q.error_text() << "\n";
    return false;
  }
  if (!any && !engine.halt_requested()) {
    std::cout.flush();
    if (!o.quiet) std::cout << "false.\n";
  }
  return any;
}

int top_level(Engine& engine, const RunOptions& o) {
  std::string line, pending;
  bool tty = isatty(0);
  if (tty) std::cout << "?- " << std::flush;
  while (std::getline(std::cin, line)) {
    pending += line + "\n";
    // A query ends with a full stop at the end of a line.
    size_t end = pending.find_last_not_of(" \t\r\n");
    if (end == std::string::npos || pending[end] != '.') {
      if (tty) std::cout << "|    " << std::flush;
      continue;
    }
    std::string goal = pending.substr(0, end);
    pending.clear();
    bool errored = false;
    RunOptions all = o;
    all.all = true;
    run_goal(engine, goal, all, errored);
    if (auto h = engine.halt_requested()) return *h;
    if (tty) std::cout << "?- " << std::flush;
  }
  return 0;
}

}  // namespace

void register_run_command(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Consult Prolog files, then run goals (or read queries from standard input).");
  cmd->footer(
      "Examples:\n"
      "  ilp run kb/games.pl -g \"greatersize(a, B)\"        first solution's bindings\n"
      "  ilp run prog.pl -g main                           run main/0 once\n"
      "  ilp run prog.pl --all -g \"member(X, [1,2,3])\"     every solution\n"
      "  echo \"X is 2**10.\" | ilp run                      queries from standard input\n"
      "Exit code: 0 if every goal succeeded, 1 if one failed or raised, 2 if a file had\n"
      "errors; halt(N) exits with N.");
  cmd->add_option("files", opts->files, "Prolog source files (.pl) to consult, in order");
  // One goal per -g (repeat -g for more), so `ilp run -g main prog.pl` consults prog.pl.
  cmd->add_option("-g,--goal", opts->goals, "goal to run after loading (repeatable)")
      ->allow_extra_args(false);
  cmd->add_flag("-a,--all", opts->all, "print every solution, not just the first");
  cmd->add_flag("-q,--quiet", opts->quiet, "do not print bindings or false.");
  cmd->add_option("--inferences", opts->inferences, "stop a goal after this many calls (0: no limit)");
  cmd->add_option("--depth", opts->depth, "stop a goal past this call depth (0: no limit)");
  cmd->add_option("--time", opts->seconds, "stop a goal after this many seconds (0: no limit)");
  cmd->add_option("-m,--memory,--heap-mb", opts->memory_mb,
                  "memory limit per goal in MiB: terms, frames, choicepoints, trail and "
                  "findall solutions (0: the default, 1024); past it the goal raises "
                  "resource_error(memory)");
  cmd->callback([opts]() {
    Engine engine;
    int status = 0;
    for (const std::string& f : opts->files) {
      if (std::filesystem::is_directory(f)) {
        std::cerr << f << ": error: is a folder, not a Prolog file\n";
        status = 2;
        continue;
      }
      Diagnostics diags;
      bool ok = engine.consult_file(f, diags);
      diags.print(std::cerr);
      if (!ok) status = 2;
      if (auto h = engine.halt_requested()) throw CLI::RuntimeError(*h);
    }
    if (opts->goals.empty()) {
      int code = top_level(engine, *opts);
      if (code || status) throw CLI::RuntimeError(code ? code : status);
      return;
    }
    for (const std::string& g : opts->goals) {
      bool errored = false;
      bool ok = run_goal(engine, g, *opts, errored);
      if (auto h = engine.halt_requested()) {
        std::cout.flush();
        throw CLI::RuntimeError(*h);
      }
      if (!ok && !status) status = 1;
    }
    std::cout.flush();
    if (status) throw CLI::RuntimeError(status);
  });
}
