// Parse-time term arena.
#include "onlooker/logic/ast.hpp"

#include <utility>

namespace onlooker::logic::ast {

NodeId Arena::atom(Atom a, SourcePos pos) {
  Node n;
  n.kind = Kind::Atom;
  n.atom = a;
  n.pos = pos;
  nodes_.push_back(n);
  return static_cast<NodeId>(nodes_.size() - 1);
}

NodeId Arena::integer(int64_t v, SourcePos pos) {
  Node n;
  n.kind = Kind::Int;
  n.integer = v;
  n.pos = pos;
  nodes_.push_back(n);
  return static_cast<NodeId>(nodes_.size() - 1);
}

NodeId Arena::real(double v, SourcePos pos) {
  Node n;
  n.kind = Kind::Float;
  n.real = v;
  n.pos = pos;
  nodes_.push_back(n);
  return static_cast<NodeId>(nodes_.size() - 1);
}

NodeId Arena::new_var(std::string name, SourcePos pos) {
  var_names_.push_back(std::move(name));
  return var(static_cast<uint32_t>(var_names_.size() - 1), pos);
}

NodeId Arena::var(uint32_t index, SourcePos pos) {
  Node n;
  n.kind = Kind::Var;
  n.var = index;
  n.pos = pos;
  nodes_.push_back(n);
  return static_cast<NodeId>(nodes_.size() - 1);
}

NodeId Arena::compound(Atom name, std::span<const NodeId> args, SourcePos pos) {
  if (args.empty()) return atom(name, pos);
  Node n;
  n.kind = Kind::Compound;
  n.atom = name;
  n.arity = static_cast<uint32_t>(args.size());
  n.first_arg = static_cast<uint32_t>(arg_ids_.size());
  n.pos = pos;
  arg_ids_.insert(arg_ids_.end(), args.begin(), args.end());
  nodes_.push_back(n);
  return static_cast<NodeId>(nodes_.size() - 1);
}

NodeId Arena::list(std::span<const NodeId> items, NodeId tail) {
  NodeId acc = tail;
  for (size_t i = items.size(); i-- > 0;) {
    NodeId pair[2] = {items[i], acc};
    acc = compound(atoms::dot, pair);
  }
  return acc;
}

NodeId Arena::list(std::span<const NodeId> items) { return list(items, atom(atoms::nil)); }

bool Arena::is_compound(NodeId id, std::string_view name, uint32_t arity) const {
  const Node& n = nodes_[id];
  return n.kind == Kind::Compound && n.arity == arity && atom_name(n.atom) == name;
}

NodeId Arena::import(const Arena& from, NodeId root, std::vector<int64_t>& var_map) {
  // Iterative post-order copy: terms may be deep (long lists).
  struct Item {
    NodeId src;
    bool expanded;
  };
  std::vector<Item> stack{{root, false}};
  std::vector<NodeId> results;
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    const Node& n = from.nodes_[it.src];
    if (n.kind != Kind::Compound) {
      switch (n.kind) {
        case Kind::Var: {
          if (var_map.size() <= n.var) var_map.resize(n.var + 1, -1);
          if (var_map[n.var] < 0) {
            var_names_.push_back(from.var_names_[n.var]);
            var_map[n.var] = static_cast<int64_t>(var_names_.size() - 1);
          }
          results.push_back(var(static_cast<uint32_t>(var_map[n.var]), n.pos));
          break;
        }
        case Kind::Atom: results.push_back(atom(n.atom, n.pos)); break;
        case Kind::Int: results.push_back(integer(n.integer, n.pos)); break;
        case Kind::Float: results.push_back(real(n.real, n.pos)); break;
        case Kind::Compound: break;
      }
      continue;
    }
    if (!it.expanded) {
      stack.push_back({it.src, true});
      for (uint32_t i = n.arity; i-- > 0;) stack.push_back({from.arg_ids_[n.first_arg + i], false});
      continue;
    }
    // Children were pushed in reverse, so they were processed first-to-last; their results
    // are the last `arity` entries.
    size_t base = results.size() - n.arity;
    std::vector<NodeId> args(results.begin() + static_cast<std::ptrdiff_t>(base), results.end());
    results.resize(base);
    results.push_back(compound(n.atom, args, n.pos));
  }
  return results.back();
}

NodeId Arena::import(const Arena& from, NodeId id) {
  std::vector<int64_t> var_map;
  return import(from, id, var_map);
}

void Arena::rename_atoms(const std::unordered_map<Atom, Atom>& to) {
  for (Node& n : nodes_)
    if (n.kind == Kind::Atom)
      if (auto it = to.find(n.atom); it != to.end()) n.atom = it->second;
}

bool Arena::equal(NodeId a, NodeId b) const {
  std::vector<std::pair<NodeId, NodeId>> todo{{a, b}};
  while (!todo.empty()) {
    auto [x, y] = todo.back();
    todo.pop_back();
    const Node& n = nodes_[x];
    const Node& m = nodes_[y];
    if (n.kind != m.kind) return false;
    switch (n.kind) {
      case Kind::Var: if (n.var != m.var) return false; break;
      case Kind::Atom: if (n.atom != m.atom) return false; break;
      case Kind::Int: if (n.integer != m.integer) return false; break;
      case Kind::Float: if (!(n.real == m.real)) return false; break;
      case Kind::Compound:
        if (n.atom != m.atom || n.arity != m.arity) return false;
        for (uint32_t i = 0; i < n.arity; ++i)
          todo.emplace_back(arg_ids_[n.first_arg + i], arg_ids_[m.first_arg + i]);
        break;
    }
  }
  return true;
}

}  // namespace onlooker::logic::ast
