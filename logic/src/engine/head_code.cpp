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
}  // namespace

void compile_head_code(Clause* c) {
  c->hcode.clear();
  if (tag_of(c->head) != kStr) return;  // an atom: nothing to unify
  const Cell* base = c->hcells.empty() ? c->cells.data() : c->hcells.data();
  const Cell* hp = base + payload(c->head);
  uint32_t arity = arity_of(hp[0]);
  if (arity > kHeadCodeMaxArity) return;
  std::vector<Cell> code;
  code.reserve(2 * arity);
  for (uint32_t i = 0; i < arity; ++i) {
    Cell t = hp[1 + i];
    switch (tag_of(t)) {
      case kFirst:
        code.push_back(head_ins(HeadOp::First, i, payload(t)));
        break;
      case kVar:
        code.push_back(head_ins(HeadOp::Var, i, payload(t)));
        break;
      case kAtm:
      case kInt:
        code.push_back(head_ins(HeadOp::Const, i, 0));
        code.push_back(t);
        break;
      case kStr: {
        const Cell* tp = base + payload(t);
        if (tp[0] == kDotFun && is_list_var(tp[1]) && is_list_var(tp[2])) {
          bool f1 = tag_of(tp[1]) == kFirst, f2 = tag_of(tp[2]) == kFirst;
          HeadOp op =
              f1 ? (f2 ? HeadOp::ListFF : HeadOp::ListFV) : (f2 ? HeadOp::ListVF : HeadOp::ListVV);
          code.push_back(head_ins(op, i, payload(tp[1]) | (payload(tp[2]) << 24)));
          break;
        }
        code.push_back(head_ins(HeadOp::Struct, i, 0));
        code.push_back(tp[0]);
        uint32_t n = arity_of(tp[0]);
        for (uint32_t j = 1; j <= n; ++j) {
          Cell s = tp[j];
          switch (tag_of(s)) {
            case kFirst:
              code.push_back(head_ins(HeadOp::UFirst, 0, payload(s)));
              break;
            case kVar:
              code.push_back(head_ins(HeadOp::UVar, 0, payload(s)));
              break;
            case kAtm:
            case kInt:
              code.push_back(head_ins(HeadOp::UConst, 0, 0));
              code.push_back(s);
              break;
            default:
              code.push_back(head_ins(HeadOp::UTerm, 0, 0));
              code.push_back(s);
          }
        }
        break;
      }
      default:
        code.push_back(head_ins(HeadOp::Term, i, 0));
        code.push_back(t);
    }
    if (code.size() > kHeadCodeMaxWords) return;  // over the bound: interpreted
  }
  c->hcode = std::move(code);
}

}  // namespace onlooker::logic::engine
