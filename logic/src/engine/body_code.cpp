// Compiling a clause's body goals into records (BodyGoal, machine.hpp) that call_goal runs
// without decoding the stored goal or looking its predicate up. A top-level goal that is an
// atom or a compound is compiled: a user predicate's call with its argument shape, a
// builtin's (control constructs included) with its predicate; a variable goal keeps the
// interpreter's path.
#include "engine/machine.hpp"

namespace onlooker::logic::engine {

void compile_body_code(const ProgramImpl& prog, Clause* c, bool enabled) {
  c->bgoals.reset();
  size_t n = c->goals.size();
  if (n == 0) return;
  c->bgoals = std::make_unique<BodyGoal[]>(n);
  if (!enabled) return;
  for (size_t i = 0; i < n; ++i) {
    Cell g = c->goals[i];
    BodyGoal& b = c->bgoals[i];
    Functor f;
    uint32_t arity = 0;
    const Cell* sub = nullptr;
    if (tag_of(g) == kAtm) {
      f = intern_functor(atom_of(g), 0);
    } else if (tag_of(g) == kStr) {
      const Cell* sp = c->cells.data() + payload(g);
      f = functor_of(sp[0]);
      arity = arity_of(sp[0]);
      sub = sp + 1;
    } else {
      continue;  // a variable goal (call/1) or a type error raised at the call
    }
    // Past 256 arguments call_goal builds the goal as a whole term: interpreted.
    if (arity > 256) continue;
    Predicate* p = prog.lookup(f);
    b.f = f;
    b.arity = arity;
    b.sub = sub;
    b.pred.store(p, std::memory_order_relaxed);
    if (p && p->builtin) {
      b.shape = BodyGoal::kBuiltin;
      continue;
    }
    bool all_vars = arity >= 1 && arity <= 4;
    for (uint32_t j = 0; j < arity && all_vars; ++j) {
      if (tag_of(sub[j]) != kVar)
        all_vars = false;
      else
        b.var[j] = static_cast<uint32_t>(payload(sub[j]));
    }
    b.shape = all_vars ? static_cast<uint8_t>(arity) : BodyGoal::kLoad;
  }
}

}  // namespace onlooker::logic::engine
