// `ilp learn` and `ilp settings`: argument parsing and printing over learn/session.hpp.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "onlooker/logic/files.hpp"
#include "onlooker/logic/learn/session.hpp"
#include "onlooker/logic/learn/settings.hpp"

namespace {

using namespace onlooker::logic;
using namespace onlooker::logic::learn;

struct LearnArgs {
  std::vector<std::string> inputs;
  std::vector<std::string> sets;
  std::string output;
  std::string time_limit, node_limit;  // --time-limit, --node-limit: timelimit, total_nodes
  bool json = false;
  bool trace = false;
  bool quiet = false;
  bool posonly = false;
  bool closed_world = false;
};

// Inputs are files or Aleph stems; a folder is neither. Names the folder and, when it holds
// an onlooker clause set, suggests it.
bool check_inputs(const std::vector<std::string>& inputs) {
  bool ok = true;
  for (const std::string& in : inputs) {
    if (!std::filesystem::is_directory(in)) continue;
    ok = false;
    std::string msg = in + ": error: is a folder, not an input file";
    std::filesystem::path json = std::filesystem::path(in) / "clauses.json";
    if (std::filesystem::exists(json)) msg += " (did you mean " + json.lexically_normal().string() + "?)";
    std::cerr << msg << "\n";
  }
  return ok;
}

// Exit status when a run-wide limit (timelimit, total_nodes) stopped learning: the theory
// so far was still written. 1 is input errors, 0 a finished run.
constexpr int kExitLimit = 3;

int run_learn(const LearnArgs& a) {
  if (!check_inputs(a.inputs)) {
    std::cerr << "ilp learn: nothing learned\n";
    return 1;
  }
  LearnRequest req;
  req.inputs = a.inputs;
  req.overrides = a.sets;
  if (a.posonly) req.overrides.push_back("evalfn=posonly");
  if (a.closed_world) req.overrides.push_back("closed_world=true");
  if (!a.time_limit.empty()) req.overrides.push_back("timelimit=" + a.time_limit);
  if (!a.node_limit.empty()) req.overrides.push_back("total_nodes=" + a.node_limit);
  // On a terminal, learning that takes more than two seconds shows which target it is on
  // and how many of its positives are still open (one line, redrawn at most 5 times a
  // second, erased at the end).
  const auto start = std::chrono::steady_clock::now();
  auto last_shown = start;
  bool shown = false;
  if (!a.quiet && !a.trace && isatty(fileno(stderr)))
    req.progress = [&](PredKey target, size_t open, size_t positives) {
      const auto now = std::chrono::steady_clock::now();
      if (now - start < std::chrono::seconds(2) || now - last_shown < std::chrono::milliseconds(200))
        return;
      last_shown = now;
      shown = true;
      std::fprintf(stderr, "\rilp learn: %s, %zu of %zu positives open\033[K",
                   pred_text(target).c_str(), open, positives);
    };
  auto s = learn_from_files(req, a.trace ? &std::cerr : nullptr);
  if (shown) std::fprintf(stderr, "\r\033[K");
  s->diags.sort();
  s->diags.print(std::cerr);
  if (!s->ok) {
    std::cerr << "ilp learn: " << s->diags.error_count() << " error"
              << (s->diags.error_count() == 1 ? "" : "s") << "; nothing learned\n";
    return 1;
  }
  std::string text = a.json ? theory_to_json(s->theory, s->problem)
                            : theory_to_prolog(s->theory, s->problem);
  if (a.output.empty()) {
    std::cout << text << std::flush;
  } else if (std::string why; !write_file_atomically(a.output, text, &why)) {
    std::cerr << a.output << ": error: cannot write the theory: " << why << "\n";
    return 1;
  }
  if (!a.quiet) std::cerr << theory_summary(s->theory) << "\n";
  if (!s->theory.stopped.empty()) {
    // Said even with --quiet: the theory is not what learning to the end would give.
    const Settings& st = s->problem.settings;
    const size_t covered =
        s->theory.positives - std::min(s->theory.positives, s->theory.uncovered.size());
    std::cerr << "ilp learn: stopped by the "
              << (s->theory.stopped == "timelimit"
                      ? "time limit (timelimit=" + *setting_value(st, "timelimit") + " s)"
                      : "node budget (total_nodes=" + *setting_value(st, "total_nodes") + ")")
              << " before learning finished; the theory so far (" << s->theory.clauses.size()
              << " clause" << (s->theory.clauses.size() == 1 ? "" : "s") << ", " << covered
              << " of " << s->theory.positives << " positives covered) was "
              << (a.output.empty() ? "printed" : "written to " + a.output) << "\n";
    return kExitLimit;
  }
  return 0;
}

}  // namespace

void register_learn_commands(CLI::App& app) {
  auto args = std::make_shared<LearnArgs>();
  CLI::App* learn = app.add_subcommand(
      "learn",
      "Induce rules (a Progol-style ILP learner). Positives are the facts of the modeh "
      "predicates; negatives are Progol's `:- atom.` lines or an Aleph .n file. Without "
      "negatives it learns from positives alone (Muggleton's posonly score, the generality counted "
      "over every tuple of the head types when there are at most exact_generality, else over a "
      "seeded sample).");
  learn->footer(
      "Inputs, mixed freely:\n"
      "  FILE.pl    Prolog text: background, :- modeh/modeb(Recall, Template), determination/2,\n"
      "             set(Name, Value), examples (CProgol 4.4 files with `?` directives too)\n"
      "  FILE.json  an onlooker clause set (format onlooker-clauses, version 1)\n"
      "  STEM       Aleph's STEM.b (background, modes, settings), STEM.f (positives), STEM.n\n"
      "Examples:\n"
      "  ilp learn kb/hanoi.pl\n"
      "  ilp learn kb/games.pl observations/clauses.json --json -o theory.json\n"
      "  ilp learn kb/games.pl obs/a/clauses.json obs/b/clauses.json   (several recordings: each one's\n"
      "             pieces and states renamed by a hash of its file, read in hash order)\n"
      "  ilp learn kb/peg.pl --set i=2 --set nodes=2000 --trace\n"
      "  ilp learn kb/games.pl obs/clauses.json --time-limit 300 -o theory.pl\n"
      "Exit status: 0 learned, 1 input errors (nothing learned), 3 a run-wide limit\n"
      "(--time-limit, --node-limit; set(timelimit, S), set(total_nodes, N)) stopped learning:\n"
      "the theory so far was written.\n"
      "See `ilp settings` for every setting, its domain and its default.");
  learn->add_option("inputs", args->inputs, "input files or Aleph stems")->required();
  learn->add_option("-s,--set", args->sets, "override a setting, NAME=VALUE (repeatable)")
      ->allow_extra_args(false);
  learn->add_option("-o,--output", args->output, "write the theory here (atomically) instead of stdout");
  learn->add_flag("--json", args->json, "print the theory as JSON");
  learn->add_flag("--trace", args->trace, "show bottom clauses and the search on stderr");
  learn->add_flag("--posonly", args->posonly, "learn from positives alone (set evalfn=posonly)");
  learn->add_flag("--closed-world", args->closed_world,
                  "treat every type tuple that is not a positive as a negative");
  learn
      ->add_option("--time-limit", args->time_limit,
                   "stop learning after SECONDS (timelimit): the theory so far is written, exit 3")
      ->type_name("SECONDS");
  learn
      ->add_option(
          "--node-limit", args->node_limit,
          "stop learning after N clauses evaluated in all (total_nodes), the same point on "
          "every machine: the theory so far is written, exit 3")
      ->type_name("N");
  learn->add_flag("-q,--quiet", args->quiet, "no summary line on stderr");
  learn->callback([args] {
    int rc = run_learn(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });

  auto sets = std::make_shared<std::vector<std::string>>();
  CLI::App* settings = app.add_subcommand(
      "settings", "Print the learner's settings: name, current value, domain, description.");
  settings->add_option("-s,--set", *sets, "show the table after NAME=VALUE overrides");
  settings->callback([sets] {
    Settings s;
    for (const std::string& o : *sets) {
      size_t eq = o.find('=');
      std::string err = eq == std::string::npos ? "expected NAME=VALUE, not '" + o + "'"
                                                : apply_setting(s, o.substr(0, eq), o.substr(eq + 1));
      if (!err.empty()) {
        std::cerr << "--set: error: " << err << "\n";
        throw CLI::RuntimeError(1);
      }
    }
    std::cout << format_settings_table(s);
  });
}
