// The settings table and its parser: one place that says what each setting means, what
// values it takes and what it defaults to.
#include "onlooker/logic/learn/settings.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>

namespace onlooker::logic::learn {

std::string_view evalfn_name(EvalFn f) {
  switch (f) {
    case EvalFn::Coverage: return "coverage";
    case EvalFn::Compression: return "compression";
    case EvalFn::PosOnly: return "posonly";
    case EvalFn::Laplace: return "laplace";
    case EvalFn::MEstimate: return "mestimate";
  }
  return "?";
}

const std::vector<SettingDef>& setting_defs() {
  static const std::vector<SettingDef> defs = {
      {"i", "", "integer 0..10", "variable depth: layers of modeb calls in the bottom clause"},
      {"clauselength", "c", "integer 1..20",
       "most literals in a clause, head included (CProgol's c counts body atoms: c = clauselength - 1)"},
      {"nodes", "", "integer >= 1", "most candidate clauses evaluated in one search"},
      {"noise", "", "integer >= 0", "most negative examples an accepted clause may cover"},
      {"minacc", "", "float 0..1", "least accuracy p/(p+n) of an accepted clause"},
      {"minpos", "", "integer >= 1", "least positive examples an accepted clause must cover"},
      {"depth", "h", "integer 1..1000000000", "proof depth limit for background calls and coverage"},
      {"resolutions", "r", "integer >= 1", "inference limit of one proof (a loop counts as a failed proof)"},
      {"searchtime", "", "float >= 0", "seconds allowed for one clause search; 0 = unlimited"},
      {"timelimit", "", "float >= 0",
       "seconds allowed for the whole run (from the start of learning); on expiry the theory so far is the result (ilp learn exits 3); 0 = unlimited"},
      {"total_nodes", "", "integer >= 0",
       "most candidate clauses evaluated over the whole run (searches and revision), a budget that stops at the same point on every machine (exit 3, the theory so far); 0 = unlimited"},
      {"evalfn", "", "coverage|compression|posonly|laplace|mestimate|auto",
       "clause score; auto = coverage for Aleph's inputs (Aleph's default), else posonly when there are no negatives, else compression"},
      {"gsamplesize", "", "integer 1..1000000",
       "posonly with gsample_epsilon=0: random tuples drawn when a universe is not counted"},
      {"exact_generality", "", "integer 0..100000000",
       "posonly counts generality exactly over every head tuple when there are at most this many"},
      {"gsample_epsilon", "", "0 or float 0.0001..0.5", "posonly sample (a universe not counted): generality within this of the truth ... (0: gsamplesize tuples, as Progol and Aleph draw)"},
      {"gsample_delta", "", "float 0.000001..0.5", "... with probability at least 1 - this (Hoeffding)"},
      {"seed", "", "integer >= 0", "seed of the random example generator (runs are reproducible)"},
      {"recall_star", "", "integer >= 1", "answers taken from a call whose mode recall is *"},
      {"threads", "", "integer 1..64", "threads testing coverage, one engine each"},
      {"closed_world", "", "true|false", "take every type tuple that is not a positive as a negative"},
      {"max_negatives", "", "integer >= 1", "cap on closed-world negatives"},
      {"m", "", "float >= 0", "the m of the m-estimate"},
      {"table_coverage", "", "true|false",
       "test clauses from recorded answers of their literals' calls (the engine only where those cannot decide)"},
  };
  return defs;
}

namespace {

std::string canonical_name(std::string_view name) {
  for (const auto& d : setting_defs())
    if (d.name == name || (!d.alias.empty() && d.alias == name)) return std::string(d.name);
  return {};
}

std::optional<int64_t> parse_int(std::string_view v) {
  int64_t x = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || p != v.data() + v.size()) return std::nullopt;
  return x;
}

std::optional<double> parse_float(std::string_view v) {
  if (auto i = parse_int(v)) return static_cast<double>(*i);
  double x = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || p != v.data() + v.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

std::string format_double(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

const SettingDef& def_of(std::string_view canonical) {
  for (const auto& d : setting_defs())
    if (d.name == canonical) return d;
  return setting_defs().front();
}

std::string domain_error(std::string_view name, std::string_view value) {
  return "setting '" + std::string(name) + "' takes " + std::string(def_of(name).domain) +
         ", not '" + std::string(value) + "'";
}

}  // namespace

std::optional<std::string> setting_value(const Settings& s, std::string_view name) {
  std::string n = canonical_name(name);
  if (n.empty()) return std::nullopt;
  if (name == "c") return std::to_string(s.clauselength - 1);
  if (n == "i") return std::to_string(s.i);
  if (n == "clauselength") return std::to_string(s.clauselength);
  if (n == "nodes") return std::to_string(s.nodes);
  if (n == "noise") return std::to_string(s.noise);
  if (n == "minacc") return format_double(s.minacc);
  if (n == "minpos") return std::to_string(s.minpos);
  if (n == "depth") return std::to_string(s.depth);
  if (n == "resolutions") return std::to_string(s.resolutions);
  if (n == "searchtime") return format_double(s.searchtime);
  if (n == "timelimit") return format_double(s.timelimit);
  if (n == "total_nodes") return std::to_string(s.total_nodes);
  if (n == "evalfn") return s.evalfn ? std::string(evalfn_name(*s.evalfn)) : std::string("auto");
  if (n == "gsamplesize") return std::to_string(s.gsamplesize);
  if (n == "exact_generality") return std::to_string(s.exact_generality);
  if (n == "gsample_epsilon") return format_double(s.gsample_epsilon);
  if (n == "gsample_delta") return format_double(s.gsample_delta);
  if (n == "seed") return std::to_string(s.seed);
  if (n == "recall_star") return std::to_string(s.recall_star);
  if (n == "threads") return std::to_string(s.threads);
  if (n == "closed_world") return s.closed_world ? "true" : "false";
  if (n == "max_negatives") return std::to_string(s.max_negatives);
  if (n == "m") return format_double(s.mestimate_m);
  if (n == "table_coverage") return s.table_coverage ? "true" : "false";
  return std::nullopt;
}

std::string apply_setting(Settings& s, std::string_view name, std::string_view value) {
  std::string n = canonical_name(name);
  if (n.empty()) return "unknown setting '" + std::string(name) + "' (see `ilp settings`)";
  auto int_in = [&](int64_t lo, int64_t hi, auto& field) -> std::string {
    auto v = parse_int(value);
    if (!v || *v < lo || *v > hi) return domain_error(n, value);
    field = static_cast<std::remove_reference_t<decltype(field)>>(*v);
    return {};
  };
  auto float_in = [&](double lo, double hi, double& field) -> std::string {
    auto v = parse_float(value);
    if (!v || *v < lo || *v > hi) return domain_error(n, value);
    field = *v;
    return {};
  };
  constexpr int64_t big = INT64_MAX;
  if (name == "c") {  // CProgol's c bounds the body's atoms; clauselength counts the head too
    auto v = parse_int(value);
    if (!v || *v < 0 || *v > 19) return "setting 'c' (CProgol's body atoms) must be an integer 0..19, not '" + std::string(value) + "'";
    s.clauselength = static_cast<uint32_t>(*v + 1);
    return {};
  }
  if (n == "i") return int_in(0, 10, s.i);
  if (n == "clauselength") return int_in(1, 20, s.clauselength);
  if (n == "nodes") return int_in(1, big, s.nodes);
  if (n == "noise") return int_in(0, big, s.noise);
  if (n == "minacc") return float_in(0, 1, s.minacc);
  if (n == "minpos") return int_in(1, big, s.minpos);
  if (n == "depth") return int_in(1, 1000000000, s.depth);
  if (n == "resolutions") return int_in(1, big, s.resolutions);
  if (n == "searchtime") return float_in(0, 1e9, s.searchtime);
  if (n == "timelimit") return float_in(0, 1e9, s.timelimit);
  if (n == "total_nodes") return int_in(0, big, s.total_nodes);
  if (n == "gsamplesize") return int_in(1, 1000000, s.gsamplesize);
  if (n == "exact_generality") return int_in(0, 100000000, s.exact_generality);
  if (n == "gsample_epsilon") {
    if (auto v = parse_float(value); v && *v == 0) {
      s.gsample_epsilon = 0;
      return {};
    }
    return float_in(0.0001, 0.5, s.gsample_epsilon);
  }
  if (n == "gsample_delta") return float_in(0.000001, 0.5, s.gsample_delta);
  if (n == "seed") return int_in(0, big, s.seed);
  if (n == "recall_star") return int_in(1, big, s.recall_star);
  if (n == "threads") return int_in(1, 64, s.threads);
  if (n == "max_negatives") return int_in(1, big, s.max_negatives);
  if (n == "m") return float_in(0, 1e9, s.mestimate_m);
  if (n == "closed_world" || n == "table_coverage") {
    bool& field = n == "closed_world" ? s.closed_world : s.table_coverage;
    if (value == "true") field = true;
    else if (value == "false") field = false;
    else return domain_error(n, value);
    return {};
  }
  if (n == "evalfn") {
    if (value == "auto") { s.evalfn.reset(); return {}; }
    for (EvalFn f : {EvalFn::Coverage, EvalFn::Compression, EvalFn::PosOnly, EvalFn::Laplace,
                     EvalFn::MEstimate})
      if (evalfn_name(f) == value) { s.evalfn = f; return {}; }
    if (value == "m_estimate" || value == "m-estimate") { s.evalfn = EvalFn::MEstimate; return {}; }
    return domain_error(n, value);
  }
  return domain_error(n, value);
}

std::optional<std::string> foreign_setting(std::string_view name) {
  // Aleph 5's set_def/4 names and CProgol 4.4's set/2 parameters that ilp learn does not
  // read, grouped by why. Names ilp learn does read are in setting_defs().
  struct Group {
    std::initializer_list<std::string_view> names;
    std::string_view why;
  };
  static const Group groups[] = {
      {{"abduce", "max_abducibles"}, "abduction is out of scope for ilp learn"},
      {{"tree_type", "classes", "prune_tree", "confidence", "mingain", "dependent"},
       "tree learning (Aleph's induce_tree) is out of scope for ilp learn"},
      {{"max_features"}, "feature construction (Aleph's induce_features) is out of scope for ilp learn"},
      {{"search", "searchstrat", "openlist", "explore", "rls_type", "tries", "moves",
        "temperature", "walk", "scs_percentile", "scs_prob", "scs_sample", "refineop",
        "refine", "lookahead"},
       "ilp learn's search is its own best-first branch and bound"},
      {{"best", "cache_clauselength", "caching", "check_redundant", "check_good",
        "check_useless", "clauselength_distribution", "clauses", "condition",
        "construct_bottom", "good", "goodfile", "interactive", "language", "lazy_negs",
        "lazy_on_contradiction", "lazy_on_cost", "minposfrac", "minscore", "newvars",
        "nreduce_bottom", "optimise_clauses", "permute_bottom", "portray_examples",
        "portray_hypothesis", "portray_literals", "portray_search", "print", "prior",
        "proof_strategy", "prooftime", "recordfile", "record", "resample", "rulefile",
        "samplesize", "skolemvars", "splitvars", "stage", "store_bottom", "subsample",
        "subsamplesize", "test_neg", "test_pos", "train_neg", "train_pos", "typeoverlap",
        "uniform_sample", "updateback", "verbosity", "version", "mode_overlap_threshold"},
       "an Aleph setting that ilp learn does not use"},
      {{"inflate", "verbose", "memoing", "cover", "searching", "splitting", "reductive",
        "stats", "sample"},
       "a CProgol setting that ilp learn does not use"},
  };
  for (const Group& g : groups)
    for (std::string_view n : g.names)
      if (n == name) return std::string(g.why);
  return std::nullopt;
}

std::optional<std::string> foreign_value(std::string_view name, std::string_view value) {
  if (canonical_name(name) != "evalfn") return std::nullopt;
  for (std::string_view v : {"entropy", "gini", "sd", "mse"})
    if (v == value)
      return "evalfn " + std::string(value) +
             " scores trees (Aleph's induce_tree), which are out of scope; evalfn stays as it was";
  for (std::string_view v : {"pbayes", "accuracy", "auto_m", "wracc", "user"})
    if (v == value)
      return "Aleph's evalfn " + std::string(value) +
             " is not implemented by ilp learn (it has coverage, compression, posonly, laplace, "
             "mestimate); evalfn stays as it was";
  return std::nullopt;
}

std::string format_settings_table(const Settings& s) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-16s %-12s %-44s %s\n", "name", "value", "domain",
                "description");
  out += line;
  for (const auto& d : setting_defs()) {
    std::string name(d.name);
    if (!d.alias.empty()) name += " (" + std::string(d.alias) + ")";
    std::string v = setting_value(s, d.name).value_or("?");
    std::snprintf(line, sizeof line, "%-16s %-12s %-44s %s\n", name.c_str(), v.c_str(),
                  std::string(d.domain).c_str(), std::string(d.description).c_str());
    out += line;
  }
  return out;
}

}  // namespace onlooker::logic::learn
