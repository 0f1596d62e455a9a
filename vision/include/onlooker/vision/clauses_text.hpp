// The clause set of an extraction as Prolog text (Progol's conventions: `:- modeh/modeb`
// directives, background facts and rules, then the positive examples).
#pragma once

#include <string>

#include "onlooker/logic/clause_set.hpp"

namespace onlooker::vision {

/// Prolog text of a clause set made by make_clauses; `ilp` reads it like the JSON form.
std::string clauses_prolog_text(const logic::ClauseSet& cs);

}  // namespace onlooker::vision
