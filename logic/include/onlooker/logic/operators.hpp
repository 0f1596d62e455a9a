// The operator table: ISO's defaults plus whatever op/3 adds. Shared by reader and writer.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "onlooker/logic/atoms.hpp"

namespace onlooker::logic {

enum class OpType : uint8_t { xfx, xfy, yfx, fy, fx, xf, yf };

struct OpDef {
  uint16_t priority = 0;  // 1..1200; 0 = not an operator
  OpType type = OpType::xfx;
};

class OperatorTable {
 public:
  /// The ISO table (plus the usual extras: `dynamic`, `discontiguous`, `?-`, `-->`, `|`...).
  OperatorTable();
  /// op/3 semantics: priority 0 removes. Validation (ISO permission errors) is the caller's.
  void add(Atom name, uint16_t priority, OpType type);
  std::optional<OpDef> prefix(Atom name) const;
  std::optional<OpDef> infix(Atom name) const;
  std::optional<OpDef> postfix(Atom name) const;
  bool is_op(Atom name) const;
  /// Every definition, for current_op/3: (name, def) in a deterministic order.
  std::vector<std::pair<Atom, OpDef>> all() const;

 private:
  struct Entry {
    OpDef prefix, infix, postfix;
  };
  std::unordered_map<Atom, Entry> ops_;
};

const char* op_type_name(OpType t);
std::optional<OpType> op_type_from_name(std::string_view name);

}  // namespace onlooker::logic
