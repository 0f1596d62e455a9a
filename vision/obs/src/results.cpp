// Readers of what ilp learn, games check and games play print (see results.hpp).
#include "onlooker/obs/results.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>

#include "json_read.hpp"
#include "onlooker/logic/operators.hpp"
#include "onlooker/logic/reader.hpp"

namespace onlooker::obs {

namespace {

using detail::Node;

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

[[noreturn]] void fail_at(const std::string& file, int line, const std::string& message) {
  throw ObsError(file + ":" + std::to_string(line) + ": error: " + message);
}

}  // namespace

namespace {

// "pos 3, random 12, length 3, score 1.5, nodes 40, seed fromto(...)" -> the rule's stats.
bool read_stats(const std::string& body, LearnedTheory::Rule& r) {
  // The seed is the rest of the line: it may hold commas and spaces.
  const size_t seed_at = body.find(", seed ");
  const std::string head = seed_at == std::string::npos ? body : body.substr(0, seed_at);
  if (seed_at != std::string::npos) r.seed = trim(body.substr(seed_at + 7));
  std::istringstream fields(head);
  std::string field;
  int seen = 0;
  while (std::getline(fields, field, ',')) {
    std::istringstream kv(trim(field));
    std::string k;
    double v = 0;
    if (!(kv >> k >> v)) return false;
    if (k == "pos")
      r.positives = static_cast<int64_t>(v), ++seen;
    else if (k == "neg" || k == "random" || k == "tuples")
      r.negatives = static_cast<int64_t>(v), r.negatives_kind = k;
    else if (k == "length")
      r.length = static_cast<int64_t>(v);
    else if (k == "score")
      r.score = v;
    else if (k == "nodes")
      r.nodes = static_cast<int64_t>(v);
  }
  return seen == 1;
}

std::vector<std::pair<std::string, int64_t>> params_of(const Node& top) {
  std::vector<std::pair<std::string, int64_t>> out;
  if (auto p = top.find("params"))
    for (const auto& [k, v] : p->members()) out.emplace_back(k, v.integer());
  return out;
}

LearnedTheory::Rule rule_of(const Node& c) {
  LearnedTheory::Rule r;
  r.clause = c.at("clause").string();
  r.target = c.at("target").string();
  r.has_stats = true;
  r.positives = c.at("positives").integer();
  if (auto n = c.find("negatives"))
    r.negatives = n->integer(), r.negatives_kind = "neg";
  else
    r.negatives = c.at("random").integer(), r.negatives_kind = "random";
  r.length = c.at("length").integer();
  r.score = c.at("score").number();
  r.nodes = c.at("nodes").integer();
  r.seed = c.at("seed").string();
  return r;
}

}  // namespace

namespace {

// A clause of the theory as logic's reader found it: its lines and head.
struct ReadClause {
  uint32_t first_line = 0, last_line = 0;
  std::string text;    // its lines, each trimmed, joined by one space
  std::string target;  // name/arity of its head
};

// The clauses of a theory's text, read as Prolog (directives left out). Throws ObsError
// "FILE:LINE:COL: error: ..." at the first syntax error.
std::vector<ReadClause> read_clauses(const std::string& text, const std::string& file) {
  std::vector<size_t> line_start{0};
  for (size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_start.push_back(i + 1);
  auto line_of = [&](size_t offset) {
    return static_cast<uint32_t>(std::upper_bound(line_start.begin(), line_start.end(), offset) -
                                 line_start.begin());
  };
  logic::ast::Arena arena;
  logic::OperatorTable ops;
  logic::Diagnostics diags;
  logic::Reader reader(text, file, ops);
  std::vector<ReadClause> out;
  for (;;) {
    logic::ReadTerm t;
    const logic::ReadStatus status = reader.next(arena, t, diags);
    if (status == logic::ReadStatus::End) break;
    if (status == logic::ReadStatus::Error) {
      for (const auto& d : diags.all())
        if (d.severity == logic::Severity::Error)
          throw ObsError(file + ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) +
                         ": error: " + d.message);
      throw ObsError(file + ": error: cannot read the theory");
    }
    if (arena.is_compound(t.term, ":-", 1)) continue;  // a directive, no rule
    const logic::ast::NodeId head =
        arena.is_compound(t.term, ":-", 2) ? arena.arg(t.term, 0) : t.term;
    const auto kind = arena.kind(head);
    if (kind != logic::ast::Kind::Atom && kind != logic::ast::Kind::Compound)
      fail_at(file, static_cast<int>(t.start.line),
              "a clause's head must be an atom or a compound term");
    ReadClause c;
    c.first_line = t.start.line;
    const size_t from = line_start[c.first_line - 1] + t.start.col - 1, to = reader.offset();
    c.last_line = line_of(to > 0 ? to - 1 : 0);
    std::istringstream lines(text.substr(from, to - from));
    for (std::string l; std::getline(lines, l);)
      if (const std::string piece = trim(l); !piece.empty())
        c.text += (c.text.empty() ? "" : " ") + piece;
    c.target = std::string(logic::atom_name(arena.name(head))) + "/" +
               std::to_string(arena.node(head).arity);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

LearnedTheory theory_from_prolog(const std::string& text, const std::string& file) {
  // The clauses by logic's reader; the statistics and the header from the comment lines
  // around them, line by line.
  const std::vector<ReadClause> clauses = read_clauses(text, file);
  LearnedTheory t;
  std::istringstream in(text);
  std::string raw;
  uint32_t line = 0;
  size_t next_clause = 0;
  bool in_uncovered = false, pending_stats = false;
  LearnedTheory::Rule next;
  while (std::getline(in, raw)) {
    ++line;
    if (next_clause < clauses.size() && line >= clauses[next_clause].first_line) {
      const ReadClause& c = clauses[next_clause];
      if (line == c.first_line) {
        next.clause = c.text;
        next.target = c.target;
        next.line = static_cast<int>(c.first_line);
        next.has_stats = pending_stats;
        t.rules.push_back(next);
        next = {};
        pending_stats = false;
        in_uncovered = false;
      }
      if (line >= c.last_line) ++next_clause;
      continue;
    }
    const std::string s = trim(raw);
    if (s.empty() || s[0] != '%') continue;
    const std::string c = trim(s.substr(1));
    if (c.rfind("learned by ilp learn:", 0) == 0) {
      const std::string rest = trim(c.substr(21));
      if (rest.rfind("evalfn ", 0) == 0) {
        const size_t end = rest.find_first_of(",;", 7);
        t.evalfn = trim(rest.substr(7, end == std::string::npos ? std::string::npos : end - 7));
      }
      const size_t semi = rest.rfind(';');
      t.setting = trim(rest.substr(0, semi));
      long long cov = 0, all = 0;
      if (semi != std::string::npos &&
          std::sscanf(rest.c_str() + semi + 1, " %lld of %lld positives covered", &cov, &all) == 2)
        t.covered = cov, t.positives = all;
    } else if (c.rfind("pos ", 0) == 0) {
      if (!read_stats(c, next))
        fail_at(file, static_cast<int>(line), "cannot read the statistics comment '" + s + "'");
      pending_stats = true;
    } else if (c.rfind("uncovered positives", 0) == 0) {
      in_uncovered = true;
    } else if (c.rfind("note:", 0) == 0) {
      t.notes.push_back(trim(c.substr(5)));
      in_uncovered = false;
    } else if (in_uncovered && raw.find("%   ") == 0) {
      t.uncovered.push_back(c);
    } else {
      in_uncovered = false;
    }
  }
  return t;
}

LearnedTheory theory_from_json(const std::string& text, const std::string& file) {
  const auto j = detail::parse_document(text, file, "onlooker-theory", 1);
  const Node top(j, file, "");
  LearnedTheory t;
  t.evalfn = top.at("evalfn").string();
  for (const Node& c : top.at("clauses").items()) t.rules.push_back(rule_of(c));
  t.uncovered = top.at("uncovered").strings();
  for (auto& u : t.uncovered)
    if (u.empty() || u.back() != '.') u += '.';
  const Node s = top.at("summary");
  t.positives = s.at("positives").integer();
  t.covered = s.at("covered").integer();
  t.setting = "evalfn " + t.evalfn;
  if (t.evalfn == "posonly") {
    if (auto g = s.find("generality")) t.setting += ", generality " + g->string();
    t.setting += ", " + std::to_string(s.at("random").integer()) + " random examples";
  } else {
    t.setting += ", " + std::to_string(s.at("negatives").integer()) + " negative examples";
  }
  if (auto n = top.find("notes")) t.notes = n->strings();
  return t;
}

LearnedTheory read_theory(const std::string& path) {
  const std::string text = read_text_file(path);
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') return theory_from_json(text, path);
  return theory_from_prolog(text, path);
}

CheckResult check_from_json(const std::string& text, const std::string& file) {
  const auto j = detail::parse_json(text, file);
  const Node top(j, file, "");
  CheckResult r;
  r.game = top.at("game").string();
  r.params = params_of(top);
  r.theory = top.at("theory").string();
  r.states = top.at("states").integer();
  r.sampled = top.at("sampled").boolean();
  r.candidates = top.at("candidates").integer();
  r.tp = top.at("tp").integer();
  r.fp = top.at("fp").integer();
  r.fn = top.at("fn").integer();
  r.tn = top.at("tn").integer();
  r.precision = top.at("precision").number();
  r.recall = top.at("recall").number();
  for (const Node& w : top.at("wrong").items()) {
    CheckResult::Wrong e;
    e.state = w.at("state").string();
    parse_state_text(e.state, file + ": " + w.at("state").path());
    e.move = w.at("move").string();
    const Node verdict = w.at("theory");
    const std::string v = verdict.string();
    if (v != "allows" && v != "forbids")
      verdict.fail("expected \"allows\" or \"forbids\", found \"" + v + "\"");
    e.theory_allows = v == "allows";
    r.wrong.push_back(std::move(e));
  }
  return r;
}

CheckResult read_check(const std::string& path) {
  return check_from_json(read_text_file(path), path);
}

PlayResult play_from_json(const std::string& text, const std::string& file) {
  const auto j = detail::parse_json(text, file);
  const Node top(j, file, "");
  PlayResult p;
  p.game = top.at("game").string();
  p.solved = top.at("solved").boolean();
  p.verified = top.at("verified").boolean();
  if (auto o = top.find("optimal"); o && !o->is_null() && o->integer() > 0)
    p.optimal = o->integer();  // 0: unknown
  p.moves = top.at("moves").strings();
  p.verdict = top.at("verdict").string();
  return p;
}

PlayResult read_play(const std::string& path) {
  return play_from_json(read_text_file(path), path);
}

std::vector<std::vector<std::string>> parse_state_text(const std::string& text,
                                                       const std::string& what) {
  auto bad = [&]() -> void {
    throw ObsError(what + ": expected a state {{a,b},{},...}, found \"" + text + "\"");
  };
  std::vector<std::vector<std::string>> places;
  const std::string s = trim(text);
  if (s.size() < 2 || s.front() != '{' || s.back() != '}') bad();
  size_t i = 1;
  while (i < s.size() - 1) {
    if (s[i] == ',' && !places.empty()) ++i;
    if (s[i] != '{') bad();
    const size_t close = s.find('}', i);
    if (close == std::string::npos || close >= s.size() - 1) bad();
    std::vector<std::string> stack;
    std::istringstream names(s.substr(i + 1, close - i - 1));
    std::string name;
    while (std::getline(names, name, ',')) {
      name = trim(name);
      if (name.empty() || name.find('{') != std::string::npos) bad();
      stack.push_back(name);
    }
    places.push_back(std::move(stack));
    i = close + 1;
  }
  return places;
}

}  // namespace onlooker::obs
