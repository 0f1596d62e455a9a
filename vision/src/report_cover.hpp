// The examples each learned rule covers, proved with the logic engine (for `vision report`
// given the shared background with --kb). Internal to vision.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "onlooker/logic/clause_set.hpp"
#include "onlooker/logic/diagnostics.hpp"

namespace onlooker::vision::report {

/// The first error of `diags` as "file:line:col: error: message".
std::string first_error(const logic::Diagnostics& diags);

/// Per clause of `theory` (its background, in order; `targets[k]` the name/arity of clause
/// k), the indices of `observed`'s positives it proves together with the shared background
/// `kb_path`, `observed`'s facts and the theory's rules for other targets, within
/// `inference_limit` inferences each. `example_targets[e]` is positive e's name/arity.
/// Throws std::runtime_error naming the file when the background cannot be consulted.
std::vector<std::vector<size_t>> rule_cover(const std::string& kb_path,
                                            const logic::ClauseSet& observed,
                                            const std::vector<std::string>& example_targets,
                                            const logic::ClauseSet& theory,
                                            const std::vector<std::string>& targets,
                                            uint64_t inference_limit = 100000);

}  // namespace onlooker::vision::report
