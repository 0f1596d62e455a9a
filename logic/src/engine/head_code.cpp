// Compiling a clause head into instructions (HeadOp, machine.hpp). The code is a
// translation of the head's stored cells as unify_head_arg reads them: one instruction per
// argument and, for a compound argument, one per argument of the compound; whatever lies
// deeper stays a stored cell that the interpreter's paths handle.
#include "engine/machine.hpp"

namespace onlooker::logic::engine {

namespace {

// A variable cell of a head list [X|Y] that a fused list instruction can hold.
bool is_list_var(Cell s) {
  return (tag_of(s) == kFirst || tag_of(s) == kVar) && payload(s) <= kHeadListMaxVar;
}

// The code of one head argument `t` (cells at `base`), written at `out` when it is not
// null; returns the number of words.
size_t emit_arg(const Cell* base, Cell t, uint32_t i, Cell* out) {
  auto put = [out](size_t at, Cell w) {
    if (out) out[at] = w;
  };
  switch (tag_of(t)) {
    case kFirst:
      put(0, head_ins(HeadOp::First, i, payload(t)));
      return 1;
    case kVar:
      put(0, head_ins(HeadOp::Var, i, payload(t)));
      return 1;
    case kAtm:
    case kInt:
      put(0, head_ins(HeadOp::Const, i, 0));
      put(1, t);
      return 2;
    case kStr: {
      const Cell* tp = base + payload(t);
      if (tp[0] == kDotFun && is_list_var(tp[1]) && is_list_var(tp[2])) {
        bool f1 = tag_of(tp[1]) == kFirst, f2 = tag_of(tp[2]) == kFirst;
        HeadOp op =
            f1 ? (f2 ? HeadOp::ListFF : HeadOp::ListFV) : (f2 ? HeadOp::ListVF : HeadOp::ListVV);
        put(0, head_ins(op, i, payload(tp[1]) | (payload(tp[2]) << 24)));
        return 1;
      }
      size_t n = 0;
      put(n++, head_ins(HeadOp::Struct, i, 0));
      put(n++, tp[0]);
      uint32_t arity = arity_of(tp[0]);
      for (uint32_t j = 1; j <= arity; ++j) {
        Cell s = tp[j];
        switch (tag_of(s)) {
          case kFirst:
            put(n++, head_ins(HeadOp::UFirst, 0, payload(s)));
            break;
          case kVar:
            put(n++, head_ins(HeadOp::UVar, 0, payload(s)));
            break;
          case kAtm:
          case kInt:
            put(n++, head_ins(HeadOp::UConst, 0, 0));
            put(n++, s);
            break;
          default:
            put(n++, head_ins(HeadOp::UTerm, 0, 0));
            put(n++, s);
        }
      }
      return n;
    }
    default:
      put(0, head_ins(HeadOp::Term, i, 0));
      put(1, t);
      return 2;
  }
}

}  // namespace

void compile_head_code(Clause* c) {
  c->hcode_len = 0;
  c->hcode_ptr = nullptr;
  c->hcode_big.clear();
  if (tag_of(c->head) != kStr) return;  // an atom: nothing to unify
  const Cell* base = c->hcells.empty() ? c->cells.data() : c->hcells.data();
  const Cell* hp = base + payload(c->head);
  uint32_t arity = arity_of(hp[0]);
  if (arity == 0 || arity > kHeadCodeMaxArity) return;
  // First the size, then the code, into the clause's own words when it fits there.
  size_t len = 0;
  for (uint32_t i = 0; i < arity && len <= kHeadCodeMaxWords; ++i)
    len += emit_arg(base, hp[1 + i], i, nullptr);
  if (len > kHeadCodeMaxWords) return;  // over the bound: interpreted
  Cell* out = c->hcode_small;
  if (len > Clause::kSmallCode) {
    c->hcode_big.resize(len);
    out = c->hcode_big.data();
  }
  size_t at = 0;
  for (uint32_t i = 0; i < arity; ++i) at += emit_arg(base, hp[1 + i], i, out + at);
  c->hcode_ptr = out;
  c->hcode_len = static_cast<uint32_t>(len);
}

}  // namespace onlooker::logic::engine
