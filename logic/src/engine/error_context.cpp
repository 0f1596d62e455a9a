// Where errors arise, for messages a user can act on: the ISO context of errors raised by
// builtins (error(Formal, context(Name/Arity, _))), and the user clause that was running
// when an uncaught error was raised ("p/1 at file.pl:3").
#include "engine/builtins.hpp"

namespace onlooker::logic::engine {

void Machine::fill_error_context(const BuiltinDef* b, Cell ball) {
  Cell t = deref(ball);
  if (!is_functor(t, functors::error2)) return;
  Cell ctx = deref(arg_of(t, 2));
  if (!is_var(ctx)) return;
  // Library wrappers call '$name' builtins: report the name the user called.
  std::string_view name = b->name;
  if (name.size() > 1 && name[0] == '$') name.remove_prefix(1);
  Cell pi[2] = {make_atom(intern(name)), make_small(b->arity)};
  Cell c = make_compound("context", {make_compound(functors::slash2, pi), new_var()});
  bind(ptr_of(ctx), c);
}

namespace {
bool user_clause(const Clause* c) { return c && !(c->pred && c->pred->system); }
constexpr uint32_t kMaxWalk = 1 << 16;  // frames looked at to find a user clause
}  // namespace

void Machine::note_throw_site() {
  throw_clause_ = nullptr;
  if (user_clause(last_owner_)) {
    throw_clause_ = last_owner_;
    return;
  }
  // Raised in a library predicate or a called goal: the user clause that last called a
  // goal (the one that called into the library), else the nearest one on the continuation.
  if (last_user_) {
    throw_clause_ = last_user_;
    return;
  }
  uint32_t steps = 0;
  for (uint32_t i = last_next_; i && i < frames_.size() && steps < kMaxWalk; i = frames_[i].next, ++steps) {
    const Frame& f = frames_[i];
    if (f.kind == FrameKind::Goal && f.env && user_clause(f.clause)) {
      throw_clause_ = f.clause;
      return;
    }
  }
}

std::string Machine::throw_site_text() const {
  const Clause* c = throw_clause_;
  if (!c) return {};
  Functor f = ProgramImpl::functor_of_head(c);
  std::string s = std::string(atom_name(functor_name(f))) + "/" + std::to_string(functor_arity(f));
  if (c->line) s += " at " + std::string(atom_name(c->file)) + ":" + std::to_string(c->line);
  return s;
}

}  // namespace onlooker::logic::engine
