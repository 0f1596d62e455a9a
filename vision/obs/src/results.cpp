// Readers of what ilp learn, games check and games play print (see results.hpp).
#include "onlooker/obs/results.hpp"

#include <cctype>
#include <cstdio>
#include <sstream>

#include "json_read.hpp"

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

std::string clause_head_signature(const std::string& clause) {
  size_t i = 0;
  std::string name;
  if (!clause.empty() && clause[0] == '\'') {
    for (i = 1; i < clause.size() && clause[i] != '\''; ++i) name += clause[i];
    ++i;
  } else {
    while (i < clause.size() &&
           (std::isalnum(static_cast<unsigned char>(clause[i])) || clause[i] == '_'))
      name += clause[i++];
  }
  if (i >= clause.size() || clause[i] != '(') return name + "/0";
  int depth = 0, arity = 1;
  char quote = 0;
  for (; i < clause.size(); ++i) {
    const char c = clause[i];
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '\'' || c == '"')
      quote = c;
    else if (c == '(' || c == '[' || c == '{')
      ++depth;
    else if (c == ')' || c == ']' || c == '}') {
      if (--depth == 0) break;
    } else if (c == ',' && depth == 1)
      ++arity;
  }
  return name + "/" + std::to_string(arity);
}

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

LearnedTheory theory_from_prolog(const std::string& text, const std::string& file) {
  LearnedTheory t;
  std::istringstream in(text);
  std::string raw;
  int line = 0, clause_line = 0;
  bool in_uncovered = false, pending_stats = false;
  LearnedTheory::Rule next;
  std::string clause;
  while (std::getline(in, raw)) {
    ++line;
    const std::string s = trim(raw);
    if (!clause.empty() || (!s.empty() && s[0] != '%')) {
      if (s.empty() || s[0] == '%') fail_at(file, clause_line, "the clause is not ended by '.'");
      if (clause.empty()) clause_line = line;
      clause += (clause.empty() ? "" : " ") + s;
      in_uncovered = false;
      if (clause.back() != '.') continue;
      next.clause = clause;
      next.target = clause_head_signature(clause);
      next.line = clause_line;
      next.has_stats = pending_stats;
      t.rules.push_back(next);
      next = {};
      clause.clear();
      pending_stats = false;
      continue;
    }
    if (s.empty()) continue;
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
        fail_at(file, line, "cannot read the statistics comment '" + s + "'");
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
  if (!clause.empty()) fail_at(file, clause_line, "the clause is not ended by '.'");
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
