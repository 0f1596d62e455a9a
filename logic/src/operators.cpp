// The operator table: ISO 13211-1 defaults plus the usual extras (SWI-Prolog's directive
// prefix operators, `-->`, `?-`, `|` as infix 1100), and op/3 updates.
#include "onlooker/logic/operators.hpp"

#include <algorithm>
#include <string_view>

namespace onlooker::logic {
namespace {

struct DefaultOp {
  uint16_t priority;
  OpType type;
  const char* name;
};

// Deliberately left out: SWI's dict/module extras `.` (100 yfx), `$` (1 fx), `:=`, `as`,
// `>:<`, `:<`, and `rdiv` (no rationals here). `xor` sits at 400 yfx as in SWI-Prolog.
constexpr DefaultOp kDefaults[] = {
    {1200, OpType::xfx, ":-"},  {1200, OpType::xfx, "-->"}, {1200, OpType::xfx, "=>"},
    {1200, OpType::fx, ":-"},   {1200, OpType::fx, "?-"},
    {1150, OpType::fx, "dynamic"}, {1150, OpType::fx, "discontiguous"},
    {1150, OpType::fx, "initialization"}, {1150, OpType::fx, "meta_predicate"},
    {1150, OpType::fx, "module_transparent"}, {1150, OpType::fx, "multifile"},
    {1150, OpType::fx, "public"}, {1150, OpType::fx, "thread_local"},
    {1150, OpType::fx, "table"},
    {1100, OpType::xfy, ";"},   {1100, OpType::xfy, "|"},
    {1050, OpType::xfy, "->"},  {1050, OpType::xfy, "*->"},
    {1000, OpType::xfy, ","},
    {900, OpType::fy, "\\+"},
    {700, OpType::xfx, "="},    {700, OpType::xfx, "\\="},  {700, OpType::xfx, "=="},
    {700, OpType::xfx, "\\=="}, {700, OpType::xfx, "@<"},   {700, OpType::xfx, "@>"},
    {700, OpType::xfx, "@=<"},  {700, OpType::xfx, "@>="},  {700, OpType::xfx, "=.."},
    {700, OpType::xfx, "is"},   {700, OpType::xfx, "=:="},  {700, OpType::xfx, "=\\="},
    {700, OpType::xfx, "<"},    {700, OpType::xfx, ">"},    {700, OpType::xfx, "=<"},
    {700, OpType::xfx, ">="},   {700, OpType::xfx, "=@="},  {700, OpType::xfx, "\\=@="},
    {600, OpType::xfy, ":"},
    {500, OpType::yfx, "+"},    {500, OpType::yfx, "-"},    {500, OpType::yfx, "/\\"},
    {500, OpType::yfx, "\\/"},
    {400, OpType::yfx, "*"},    {400, OpType::yfx, "/"},    {400, OpType::yfx, "//"},
    {400, OpType::yfx, "rem"},  {400, OpType::yfx, "mod"},  {400, OpType::yfx, "div"},
    {400, OpType::yfx, "<<"},   {400, OpType::yfx, ">>"},   {400, OpType::yfx, "xor"},
    {200, OpType::xfx, "**"},   {200, OpType::xfy, "^"},
    {200, OpType::fy, "-"},     {200, OpType::fy, "+"},     {200, OpType::fy, "\\"},
};

bool is_prefix_type(OpType t) { return t == OpType::fy || t == OpType::fx; }
bool is_postfix_type(OpType t) { return t == OpType::xf || t == OpType::yf; }

}  // namespace

OperatorTable::OperatorTable() {
  for (const DefaultOp& d : kDefaults) add(intern(d.name), d.priority, d.type);
}

void OperatorTable::add(Atom name, uint16_t priority, OpType type) {
  Entry& e = ops_[name];
  OpDef def{priority, type};
  if (priority == 0) def = OpDef{};
  if (is_prefix_type(type)) {
    e.prefix = priority ? def : OpDef{};
  } else if (is_postfix_type(type)) {
    e.postfix = priority ? def : OpDef{};
  } else {
    e.infix = priority ? def : OpDef{};
  }
  if (!e.prefix.priority && !e.infix.priority && !e.postfix.priority) ops_.erase(name);
}

std::optional<OpDef> OperatorTable::prefix(Atom name) const {
  auto it = ops_.find(name);
  if (it == ops_.end() || !it->second.prefix.priority) return std::nullopt;
  return it->second.prefix;
}

std::optional<OpDef> OperatorTable::infix(Atom name) const {
  auto it = ops_.find(name);
  if (it == ops_.end() || !it->second.infix.priority) return std::nullopt;
  return it->second.infix;
}

std::optional<OpDef> OperatorTable::postfix(Atom name) const {
  auto it = ops_.find(name);
  if (it == ops_.end() || !it->second.postfix.priority) return std::nullopt;
  return it->second.postfix;
}

bool OperatorTable::is_op(Atom name) const { return ops_.count(name) != 0; }

std::vector<std::pair<Atom, OpDef>> OperatorTable::all() const {
  std::vector<std::pair<Atom, OpDef>> out;
  for (const auto& [name, e] : ops_) {
    if (e.prefix.priority) out.emplace_back(name, e.prefix);
    if (e.infix.priority) out.emplace_back(name, e.infix);
    if (e.postfix.priority) out.emplace_back(name, e.postfix);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    std::string_view na = atom_name(a.first), nb = atom_name(b.first);
    if (na != nb) return na < nb;
    return static_cast<int>(a.second.type) < static_cast<int>(b.second.type);
  });
  return out;
}

const char* op_type_name(OpType t) {
  switch (t) {
    case OpType::xfx: return "xfx";
    case OpType::xfy: return "xfy";
    case OpType::yfx: return "yfx";
    case OpType::fy: return "fy";
    case OpType::fx: return "fx";
    case OpType::xf: return "xf";
    case OpType::yf: return "yf";
  }
  return "xfx";
}

std::optional<OpType> op_type_from_name(std::string_view name) {
  static constexpr OpType kAll[] = {OpType::xfx, OpType::xfy, OpType::yfx, OpType::fy,
                                    OpType::fx,  OpType::xf,  OpType::yf};
  for (OpType t : kAll)
    if (name == op_type_name(t)) return t;
  return std::nullopt;
}

}  // namespace onlooker::logic
