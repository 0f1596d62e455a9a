// Which observed examples each learned rule proves (see report_cover.hpp): the shared
// background, vision's facts and the theory in one engine; each rule is tried with the
// other rules of its target taken out, so what it covers is its own.
#include "report_cover.hpp"

#include <stdexcept>

#include "onlooker/logic/engine.hpp"

namespace onlooker::vision::report {

std::string first_error(const logic::Diagnostics& diags) {
  for (const auto& d : diags.all())
    if (d.severity == logic::Severity::Error)
      return d.loc.file + ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) +
             ": error: " + d.message;
  return "error";
}

std::vector<std::vector<size_t>> rule_cover(const std::string& kb_path,
                                            const logic::ClauseSet& observed,
                                            const std::vector<std::string>& example_targets,
                                            const logic::ClauseSet& theory,
                                            const std::vector<std::string>& targets,
                                            uint64_t inference_limit) {
  logic::Engine engine;
  logic::Diagnostics diags;
  if (!engine.consult_file(kb_path, diags) || diags.has_errors())
    throw std::runtime_error(diags.has_errors() ? first_error(diags)
                                                : kb_path + ": error: cannot consult the file");
  for (logic::ast::NodeId c : observed.background) engine.add_clause(observed.arena, c);
  std::vector<logic::ClauseId> ids;
  for (logic::ast::NodeId c : theory.background) {
    ids.push_back(engine.add_clause(theory.arena, c));
    if (!ids.back())
      throw std::runtime_error("the theory has a clause the engine rejects: " +
                               engine.last_error_text());
  }
  logic::Limits limits;
  limits.inferences = inference_limit;
  std::vector<std::vector<size_t>> cover(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    for (size_t k = 0; k < ids.size(); ++k)
      if (k != i && targets[k] == targets[i]) engine.remove_clause(ids[k]);
    for (size_t e = 0; e < observed.positives.size(); ++e)
      if (example_targets[e] == targets[i] &&
          engine.prove(observed.arena, observed.positives[e], limits) == logic::Outcome::Success)
        cover[i].push_back(e);
    for (size_t k = 0; k < ids.size(); ++k)
      if (k != i && targets[k] == targets[i])
        ids[k] = engine.add_clause(theory.arena, theory.background[k]);
  }
  return cover;
}

}  // namespace onlooker::vision::report
