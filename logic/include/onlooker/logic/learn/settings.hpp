// The learner's settings: one table (name, domain, default, description) that `set/2`
// directives, `--set name=value` flags and `ilp settings` all read, in the manner of Aleph's
// set_def/4. Names and meanings follow CProgol 4.4 and Aleph where the two agree.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace onlooker::logic::learn {

/// How a clause is scored during search (Aleph's `evalfn`).
enum class EvalFn { Coverage, Compression, PosOnly, Laplace, MEstimate };

/// Text name of an evaluation function, as `set(evalfn, Name)` spells it.
std::string_view evalfn_name(EvalFn f);

/// Every setting the learner reads. Defaults are those of the table in settings.cpp.
struct Settings {
  uint32_t i = 2;                 // variable depth of the bottom clause
  uint32_t clauselength = 4;      // most literals in a clause, head included
  uint64_t nodes = 5000;          // most clauses evaluated per search
  uint64_t noise = 0;             // most negatives an accepted clause may cover
  double minacc = 0.0;            // least p/(p+n) of an accepted clause
  uint64_t minpos = 1;            // least positives an accepted clause must cover
  uint32_t depth = 30;            // proof depth limit (Progol's h)
  uint64_t resolutions = 400;     // inference limit of one proof (Progol's r)
  double searchtime = 0;          // seconds for one clause search; 0 = no limit
  double timelimit = 0;           // seconds for the whole learning run; 0 = no limit
  uint64_t total_nodes = 0;       // most clauses evaluated over the whole run; 0 = no limit
  std::optional<EvalFn> evalfn;   // unset: posonly without negatives, else compression
  uint64_t gsamplesize = 100;     // posonly, gsample_epsilon 0: tuples drawn when not counting
  uint64_t exact_generality = 1000000;  // largest head universe whose tuples posonly counts exactly (0: always sample)
  double gsample_epsilon = 0.01;  // > 0: Hoeffding-sized sample, error eps ... (0: gsamplesize tuples)
  double gsample_delta = 0.05;    // ... with probability at least 1 - delta
  uint64_t seed = 0;              // seed of the random example generator
  uint64_t recall_star = 1000;    // what recall `*` means when saturating
  uint32_t threads = 2;           // coverage-testing threads
  bool closed_world = false;      // generate negatives: type tuples that are not positives
  uint64_t max_negatives = 20000; // cap on closed-world negatives
  double mestimate_m = 2.0;       // the m of the m-estimate
  bool table_coverage = true;     // test clauses from recorded literal answers (memo.hpp)
};

/// One row of the settings table.
struct SettingDef {
  std::string_view name;
  std::string_view alias;         // Progol's one-letter name, or ""
  std::string_view domain;        // human-readable domain, e.g. "integer >= 1"
  std::string_view description;
};

/// The table, in the order `ilp settings` prints it.
const std::vector<SettingDef>& setting_defs();

/// The current value of setting `name` (or alias) as text; nullopt for an unknown name.
std::optional<std::string> setting_value(const Settings& s, std::string_view name);

/// Sets `name` (or its alias) from the text of a value (an atom, integer or float as Prolog
/// writes it). Returns "" on success, else an error message naming the setting and its domain.
std::string apply_setting(Settings& s, std::string_view name, std::string_view value);

/// For a name ilp learn does not read: why it is ignored when it is one of Aleph's or
/// CProgol's settings (out of scope, or not used), nullopt when no system knows it.
std::optional<std::string> foreign_setting(std::string_view name);

/// For a value of one of our settings that Aleph accepts and ilp learn does not (evalfn
/// entropy, pbayes, ...): why it is ignored; nullopt otherwise.
std::optional<std::string> foreign_value(std::string_view name, std::string_view value);

/// The table as aligned text (name, value, domain, description), with current values.
std::string format_settings_table(const Settings& s);

}  // namespace onlooker::logic::learn
