// Parse-time terms: a flat arena of nodes with source positions.
//
// The reader produces these, the writer prints them, the JSON codec and the learner build
// and inspect them. The engine converts them to and from its runtime cells. Nodes live in
// one vector and arguments in another, so a term of any size is freed without recursion.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "onlooker/logic/atoms.hpp"

namespace onlooker::logic {

/// 1-based line and column in a source text; 0 means "made by a program, not read".
struct SourcePos {
  uint32_t line = 0;
  uint32_t col = 0;
};

namespace ast {

using NodeId = uint32_t;

enum class Kind : uint8_t { Var, Atom, Int, Float, Compound };

struct Node {
  Kind kind = Kind::Atom;
  uint32_t arity = 0;      // Compound: number of arguments
  uint32_t first_arg = 0;  // Compound: index of the first argument in Arena::arg_ids
  union {
    Atom atom;         // Atom, and the name of a Compound
    int64_t integer;   // Int
    double real;       // Float
    uint32_t var;      // Var: index into Arena::var_names
  };
  SourcePos pos;
  Node() : integer(0) {}
};

/// Owns nodes of any number of terms. Variables are numbered arena-wide; the reader gives
/// each clause fresh numbers, so two clauses never share a variable.
class Arena {
 public:
  NodeId atom(Atom a, SourcePos pos = {});
  NodeId atom(std::string_view name, SourcePos pos = {}) { return atom(intern(name), pos); }
  NodeId integer(int64_t v, SourcePos pos = {});
  NodeId real(double v, SourcePos pos = {});
  /// A new variable named `name` ("_" or "" for anonymous ones).
  NodeId new_var(std::string name = "_", SourcePos pos = {});
  /// Another occurrence of an existing variable.
  NodeId var(uint32_t index, SourcePos pos = {});
  NodeId compound(Atom name, std::span<const NodeId> args, SourcePos pos = {});
  NodeId compound(std::string_view name, std::initializer_list<NodeId> args, SourcePos pos = {}) {
    return compound(intern(name), std::span<const NodeId>(args.begin(), args.size()), pos);
  }
  /// '[|]'-free ISO list: '.'(H, T) cells ending in `tail` ([] when tail is not given).
  NodeId list(std::span<const NodeId> items, NodeId tail);
  NodeId list(std::span<const NodeId> items);

  const Node& node(NodeId id) const { return nodes_[id]; }
  Kind kind(NodeId id) const { return nodes_[id].kind; }
  std::span<const NodeId> args(NodeId id) const {
    const Node& n = nodes_[id];
    return {arg_ids_.data() + n.first_arg, n.arity};
  }
  NodeId arg(NodeId id, uint32_t i) const { return arg_ids_[nodes_[id].first_arg + i]; }
  /// The name of an Atom or Compound node.
  Atom name(NodeId id) const { return nodes_[id].atom; }
  bool is_atom(NodeId id, Atom a) const {
    return nodes_[id].kind == Kind::Atom && nodes_[id].atom == a;
  }
  bool is_compound(NodeId id, std::string_view name, uint32_t arity) const;
  const std::string& var_name(uint32_t var) const { return var_names_[var]; }
  uint32_t var_count() const { return static_cast<uint32_t>(var_names_.size()); }
  size_t size() const { return nodes_.size(); }

  /// Copies the term `id` of `from` into this arena; variables are renamed consistently
  /// through `var_map` (from's var index -> this arena's var index; grown as needed).
  NodeId import(const Arena& from, NodeId id, std::vector<int64_t>& var_map);
  NodeId import(const Arena& from, NodeId id);

  /// Renames constants in place: every Atom node whose name `to` maps gets the mapped name
  /// (the names of compounds are left alone), so each term of the arena changes at once.
  void rename_atoms(const std::unordered_map<Atom, Atom>& to);

  /// Structural equality up to the identity of variables (same var index).
  bool equal(NodeId a, NodeId b) const;

 private:
  std::vector<Node> nodes_;
  std::vector<NodeId> arg_ids_;
  std::vector<std::string> var_names_;
};

/// A term together with the arena that owns it: a convenient value to pass around.
struct OwnedTerm {
  Arena arena;
  NodeId root = 0;
};

}  // namespace ast
}  // namespace onlooker::logic
