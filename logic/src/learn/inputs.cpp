// Reading and merging learning-problem inputs; loading the background into an engine.
#include "onlooker/logic/learn/inputs.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <unordered_map>

#include "onlooker/logic/clause_set.hpp"
#include "onlooker/logic/files.hpp"
#include "onlooker/logic/reader.hpp"

namespace onlooker::logic::learn {

namespace {

bool read_text(const std::string& path, std::string& text, Diagnostics& diags) {
  if (read_whole_file(path, text)) return true;
  diags.error({path, 0, 0}, "cannot open '" + path + "'");
  return false;
}

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Location loc_of(const ast::Arena& a, ast::NodeId id, const std::string& file) {
  return {file, a.node(id).pos.line, a.node(id).pos.col};
}

Location loc_at(SourcePos p, const std::string& file) { return {file, p.line, p.col}; }

std::optional<PredKey> head_pred(const ast::Arena& a, ast::NodeId t) {
  const ast::Node& n = a.node(t);
  if (n.kind == ast::Kind::Atom) return PredKey{n.atom, 0};
  if (n.kind == ast::Kind::Compound) return PredKey{n.atom, n.arity};
  return std::nullopt;
}

void merge(const ClauseSet& cs, const std::string& file, InputSet& into) {
  auto imp = [&](ast::NodeId id) {
    std::vector<int64_t> map;
    return into.arena.import(cs.arena, id, map);
  };
  std::set<PredKey> heads;  // this file's own modeh predicates
  for (const ModeDecl& m : cs.modes)
    if (m.head && !m.aleph_mode)
      if (auto k = head_pred(cs.arena, m.atom)) heads.insert(*k);
  for (size_t k = 0; k < cs.background.size(); ++k) {
    Location loc = k < cs.background_pos.size() ? loc_at(cs.background_pos[k], file)
                                                : loc_of(cs.arena, cs.background[k], file);
    auto key = head_pred(cs.arena, cs.background[k]);
    bool pinned = key && heads.count(*key) && !cs.arena.is_compound(cs.background[k], ":-", 2);
    into.background.push_back({imp(cs.background[k]), loc, pinned});
  }
  for (ast::NodeId p : cs.positives) into.positives.push_back({imp(p), loc_of(cs.arena, p, file)});
  for (ast::NodeId n : cs.negatives) into.negatives.push_back({imp(n), loc_of(cs.arena, n, file)});
  for (const ModeDecl& m : cs.modes)
    into.modes.push_back({m.head, m.recall, imp(m.atom), loc_at(m.pos, file), m.aleph_mode});
  for (ast::NodeId d : cs.determinations)
    into.determinations.push_back({imp(d), loc_of(cs.arena, d, file)});
  for (const auto& [name, v] : cs.settings)
    into.settings.push_back({name, {imp(v), loc_of(cs.arena, v, file)}});
  for (ast::NodeId d : cs.directives) into.directives.push_back({imp(d), loc_of(cs.arena, d, file)});
  if (cs.aleph_syntax) into.aleph = true;
}

// The files a consult directive names: CProgol's `:- [a, b]?`, `consult(F)`,
// `ensure_loaded(F)` and `reconsult(F)` with atoms (library(...) is the engine's business).
// Empty when `goal` is no such directive.
// A file name as a consult directive writes it: an atom, or a path of atoms joined by `/`
// (`dir/file`, read as an operator term). Empty when it is neither.
std::string file_name_of(const ast::Arena& a, ast::NodeId f) {
  std::vector<std::string> parts;
  while (a.is_compound(f, "/", 2)) {
    ast::NodeId r = a.arg(f, 1);
    if (a.kind(r) != ast::Kind::Atom) return {};
    parts.push_back(std::string(atom_name(a.name(r))));
    f = a.arg(f, 0);
  }
  if (a.kind(f) != ast::Kind::Atom || a.name(f) == atoms::nil) return {};
  std::string out(atom_name(a.name(f)));
  for (size_t k = parts.size(); k-- > 0;) out += "/" + parts[k];
  return out;
}

std::vector<std::string> consulted_files(const ast::Arena& a, ast::NodeId goal) {
  std::vector<std::string> out;
  ast::NodeId list = goal;
  if (a.is_compound(goal, "consult", 1) || a.is_compound(goal, "ensure_loaded", 1) ||
      a.is_compound(goal, "reconsult", 1)) {
    list = a.arg(goal, 0);
    std::string n = file_name_of(a, list);
    if (!n.empty()) return {n};
  }
  if (!a.is_compound(list, ".", 2)) return {};
  while (a.is_compound(list, ".", 2)) {
    std::string n = file_name_of(a, a.arg(list, 0));
    if (n.empty()) return {};
    out.push_back(n);
    list = a.arg(list, 1);
  }
  if (!a.is_atom(list, atoms::nil)) return {};
  return out;
}

bool read_examples(const std::string& path, bool positive, const OperatorTable& ops,
                   InputSet& into, Diagnostics& diags);

// kb/games.pl's vocabulary for what one recording saw: the constants that these background
// facts name (its pieces and its states) belong to the clause set that holds them.
constexpr std::array<std::string_view, 2> kLocalKinds{"piece", "state"};

std::vector<Atom> local_constants(const ClauseSet& cs) {
  std::vector<Atom> out;
  for (ast::NodeId c : cs.background)
    for (std::string_view kind : kLocalKinds)
      if (cs.arena.is_compound(c, kind, 1) && cs.arena.kind(cs.arena.arg(c, 0)) == ast::Kind::Atom)
        out.push_back(cs.arena.name(cs.arena.arg(c, 0)));
  return out;
}

// Renames the set's local constants TAG_NAME everywhere in the set (examples, stacks,
// states); returns the recording with its renamed constants.
Recording make_local(ClauseSet& cs, const std::string& tag) {
  std::unordered_map<Atom, Atom> to;
  Recording r{tag, {}};
  for (Atom a : local_constants(cs)) {
    auto [it, fresh] = to.emplace(a, intern(tag + "_" + std::string(atom_name(a))));
    if (fresh) r.constants.push_back(it->second);
  }
  cs.arena.rename_atoms(to);
  return r;
}

// An input's clause set, parsed before it is read (read_inputs parses each input once to
// tell recordings apart), with the diagnostics its parse gave.
struct ParsedInput {
  ClauseSet cs;
  Diagnostics diags;
};

// FNV-1a, 64 bits: a recording's tag is a hash of its clause set's text, so it depends on
// what was seen and neither on the file's name nor on the order of the inputs.
uint64_t text_hash(std::string_view text) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// Reads a Prolog file (or, with `json`, a JSON clause set) and, in turn, the files its
// consult directives name (a worklist, so nesting depth costs no stack). A consulted file is
// looked for beside the file that names it, then in the folders of the inputs read before
// (so a clause set that names `bias/board_1d` finds kb/bias/board_1d.pl after kb/games.pl).
// A file already read, in this call or by an earlier input, is not read again.
// With `parsed`, the input itself is that clause set (its parse's diagnostics are reported
// where its reading would have given them).
bool read_prolog(const std::string& path, const OperatorTable& ops, InputSet& into,
                 Diagnostics& diags, bool json = false, const std::string& local_tag = {},
                 ParsedInput* parsed = nullptr) {
  namespace fs = std::filesystem;
  size_t before = diags.error_count();
  std::vector<std::string> pending{path};
  std::set<std::string> seen;
  std::error_code ec;
  auto canonical = [&](const std::string& f) {
    std::string c = fs::weakly_canonical(f, ec).string();
    return ec ? f : c;
  };
  std::set<std::string> earlier;  // the files earlier inputs read
  std::vector<fs::path> folders;  // their folders, in order
  for (const std::string& f : into.files) {
    earlier.insert(canonical(f));
    fs::path d = fs::path(f).parent_path();
    if (std::find(folders.begin(), folders.end(), d) == folders.end()) folders.push_back(d);
  }
  bool first = true;
  while (!pending.empty()) {
    std::string file = pending.front();
    pending.erase(pending.begin());
    std::string canon = canonical(file);
    if (!seen.insert(canon).second || (!first && earlier.count(canon))) continue;
    if (!first && (ends_with(file, ".f") || ends_with(file, ".n"))) {
      read_examples(file, ends_with(file, ".f"), ops, into, diags);
      continue;
    }
    const bool is_json = first ? json : ends_with(file, ".json");
    const bool own = first;  // the input itself, not a file it consults
    first = false;
    ClauseSet cs;
    if (own && parsed) {
      for (const Diagnostic& d : parsed->diags.all()) diags.add(d);
      cs = std::move(parsed->cs);
    } else {
      std::string text;
      if (!read_text(file, text, diags)) continue;
      cs = is_json ? clause_set_from_json(text, file, diags)
                   : clause_set_from_prolog(text, file, ops, diags);
    }
    if (own && !local_tag.empty()) into.recordings.push_back(make_local(cs, local_tag));
    std::vector<ast::NodeId> kept;
    fs::path dir = fs::path(file).parent_path();
    for (ast::NodeId d : cs.directives) {
      std::vector<std::string> names = consulted_files(cs.arena, d);
      if (names.empty()) {
        kept.push_back(d);
        continue;
      }
      for (const std::string& n : names) {
        fs::path p(n);
        std::vector<fs::path> places{p.is_relative() ? dir / p : p};
        if (p.is_relative())
          for (const fs::path& f : folders) places.push_back(f / p);
        std::string found, looked;
        for (const fs::path& q : places) {
          for (const std::string& cand : {q.string(), q.string() + ".pl"})
            if (fs::is_regular_file(cand, ec)) { found = cand; break; }
          if (!found.empty()) break;
          looked += (looked.empty() ? "" : "; ") + q.string() + " and " + q.string() + ".pl";
        }
        if (found.empty())
          diags.error(loc_of(cs.arena, d, file), "consulted file '" + n + "' not found (looked for " +
                                                     looked + ")");
        else
          pending.push_back(found);
      }
    }
    cs.directives = std::move(kept);
    merge(cs, file, into);
    into.files.push_back(file);
  }
  return diags.error_count() == before;
}

// Aleph's .f / .n: one example fact a clause.
bool read_examples(const std::string& path, bool positive, const OperatorTable& ops,
                   InputSet& into, Diagnostics& diags) {
  std::string text;
  if (!read_text(path, text, diags)) return false;
  size_t before = diags.error_count();
  ast::Arena arena;
  auto terms = read_all(text, path, arena, ops, diags);
  for (const ReadTerm& t : terms) {
    Location loc{path, t.start.line, t.start.col};
    const ast::Node& n = arena.node(t.term);
    if (n.kind != ast::Kind::Atom && n.kind != ast::Kind::Compound) {
      diags.error(loc, "an example must be an atom or a compound term");
      continue;
    }
    if (arena.is_compound(t.term, ":-", 2) || arena.is_compound(t.term, ":-", 1)) {
      diags.error(loc, "an example file holds facts only, not rules or directives");
      continue;
    }
    std::vector<int64_t> map;
    ast::NodeId id = into.arena.import(arena, t.term, map);
    (positive ? into.positives : into.negatives).push_back({id, loc});
  }
  into.files.push_back(path);
  return diags.error_count() == before;
}

std::string value_text(const ast::Arena& a, ast::NodeId v) {
  const ast::Node& n = a.node(v);
  switch (n.kind) {
    case ast::Kind::Atom: return std::string(atom_name(n.atom));
    case ast::Kind::Int: return std::to_string(n.integer);
    case ast::Kind::Float: {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", n.real);
      return buf;
    }
    default: return {};
  }
}

// How the learner treats a directive that is not run in the engine.
enum class DirectiveUse {
  Run,      // an ordinary directive: run after the background is loaded
  Learner,  // read by build_problem (set/1, generalise/1)
  Silent,   // Aleph's and CProgol's commands whose work ilp learn does anyway
  Ignored,  // ignored with a warning that says why (note)
};

DirectiveUse directive_use(const ast::Arena& a, ast::NodeId g, std::string* note = nullptr) {
  auto is = [&](const char* name, uint32_t arity) {
    return arity == 0 ? a.is_atom(g, intern(name)) : a.is_compound(g, name, arity);
  };
  auto say = [&](std::string text) {
    if (note) *note = std::move(text);
    return DirectiveUse::Ignored;
  };
  if (is("set", 1) || is("set", 2) || is("generalise", 1) || is("generalize", 1) ||
      is("modeh", 2) || is("modeb", 2) || is("mode", 2) || is("determination", 2) ||
      is("aleph_set", 2) || is("lgg", 1) || is("lazy_evaluate", 1) || is("positive_only", 1))
    return DirectiveUse::Learner;
  // The learning itself, seeding (runs are reproducible from the `seed` setting), Aleph
  // loading itself and SWI-Prolog's rendering hooks.
  if (is("aleph", 0) || is("aleph_read_all", 0) || is("induce", 0) || is("fixedseed", 0) ||
      is("set_random", 1) || is("use_rendering", 1) || is("use_rendering", 2))
    return DirectiveUse::Silent;
  if ((is("use_module", 1) || is("use_module", 2)) && a.is_compound(a.arg(g, 0), "library", 1) &&
      a.is_atom(a.arg(a.arg(g, 0), 0), intern("aleph")))
    return DirectiveUse::Silent;
  if (is("induce_tree", 0)) return say("tree learning (Aleph's induce_tree) is out of scope; ilp learn learns clauses");
  if (is("induce_features", 0)) return say("feature construction (Aleph's induce_features) is out of scope");
  if (is("induce_constraints", 0)) return say("learning integrity constraints (Aleph's induce_constraints) is out of scope");
  if (is("induce_modes", 0)) return say("learning mode declarations (Aleph's induce_modes) is out of scope");
  for (const char* v : {"induce_cover", "induce_max", "induce_incremental", "induce_theory",
                        "induce_clauses"})
    if (is(v, 0)) return say(std::string(v) + " is not implemented; ilp learn runs Progol's covering loop (Aleph's induce)");
  if (is("abducible", 1)) return say("abduction (Aleph's abducible/1) is out of scope");
  if (is("constraint", 1)) return say("CProgol's constraint/1 (constraint and invented predicates) is out of scope");
  if (is("read_all", 1)) return say("ilp learn reads Aleph's STEM.b, STEM.f and STEM.n itself (`ilp learn STEM`)");
  for (const char* v :
       {"unset", "observable", "commutative", "sat", "reduce", "hide", "man", "example_saturated"})
    if (a.is_compound(g, v, 1) || is(v, 0)) return say("not used by ilp learn");
  return DirectiveUse::Run;
}

// A hash of a ground term's structure (equal terms hash alike), or nothing when the term
// holds a variable.
std::optional<uint64_t> ground_hash(const ast::Arena& a, ast::NodeId id) {
  uint64_t h = 14695981039346656037ull;
  auto mix = [&h](uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  std::vector<ast::NodeId> pending{id};  // subterms still to hash
  while (!pending.empty()) {
    ast::NodeId t = pending.back();
    pending.pop_back();
    const ast::Node& n = a.node(t);
    mix(static_cast<uint64_t>(n.kind));
    switch (n.kind) {
      case ast::Kind::Var:
        return std::nullopt;
      case ast::Kind::Atom:
        mix(n.atom.id);
        break;
      case ast::Kind::Int:
        mix(static_cast<uint64_t>(n.integer));
        break;
      case ast::Kind::Float: {
        double v = n.real == 0 ? 0.0 : n.real;  // 0.0 and -0.0 are equal
        uint64_t bits = 0;
        std::memcpy(&bits, &v, sizeof bits);
        mix(bits);
        break;
      }
      case ast::Kind::Compound:
        mix(n.atom.id);
        mix(n.arity);
        for (ast::NodeId c : a.args(t)) pending.push_back(c);
        break;
    }
  }
  return h;
}

// The ground facts recordings gave so far, each once: several recordings each state what
// they share (the players, the board's x/1 and y/1, home_row/2, supply/2 and aside/2), and
// the merged background is the set of what they saw. Each repeat would be one more answer
// of every call that reaches it, so a proof through k such facts of n recordings would take
// n^k times the inferences of one recording's (hexapawn's ahead/4: two rank/3 calls, each
// through home_row/2 and the x/1 and y/1 of place/1, n^6) and return each answer n^k times.
class RecordedFacts {
 public:
  // Drops from `into.background` the ground facts of `file` (its own, not the files it
  // consults) from index `from` on that are already in the set; adds the others.
  void drop_repeats(InputSet& into, size_t from, const std::string& file) {
    std::vector<InputSet::Item> keep(into.background.begin(), into.background.begin() + from);
    for (size_t k = from; k < into.background.size(); ++k) {
      InputSet::Item& b = into.background[k];
      std::optional<uint64_t> h;
      if (b.loc.file == file && !into.arena.is_compound(b.term, ":-", 2))
        h = ground_hash(into.arena, b.term);
      if (h && !insert(into.arena, *h, b.term)) continue;
      keep.push_back(std::move(b));
    }
    into.background = std::move(keep);
  }

 private:
  bool insert(const ast::Arena& a, uint64_t h, ast::NodeId t) {
    std::vector<ast::NodeId>& same = by_hash_[h];
    for (ast::NodeId u : same)
      if (a.equal(u, t)) return false;
    same.push_back(t);
    return true;
  }
  std::unordered_map<uint64_t, std::vector<ast::NodeId>> by_hash_;
};

}  // namespace

bool read_input(const std::string& path, const OperatorTable& ops, InputSet& into,
                Diagnostics& diags, const std::string& local_tag) {
  namespace fs = std::filesystem;
  if (ends_with(path, ".json")) return read_prolog(path, ops, into, diags, true, local_tag);
  if (ends_with(path, ".f") || ends_with(path, ".n")) {
    into.aleph = true;
    return read_examples(path, ends_with(path, ".f"), ops, into, diags);
  }
  std::error_code ec;
  if (!fs::exists(path, ec) && fs::exists(path + ".b", ec)) {
    into.aleph = true;
    bool ok = read_prolog(path + ".b", ops, into, diags);
    if (fs::exists(path + ".f", ec)) ok = read_examples(path + ".f", true, ops, into, diags) && ok;
    else {
      diags.error({path + ".f", 0, 0}, "Aleph stem '" + path + "' has no positive examples file " + path + ".f");
      ok = false;
    }
    if (fs::exists(path + ".n", ec)) ok = read_examples(path + ".n", false, ops, into, diags) && ok;
    return ok;
  }
  return read_prolog(path, ops, into, diags, false, local_tag);
}

bool read_inputs(const std::vector<std::string>& paths, const OperatorTable& ops, InputSet& into,
                 Diagnostics& diags) {
  namespace fs = std::filesystem;
  // Every input that is one file of clauses is parsed here, once: its piece/1 and state/1
  // facts say whether it is a recording. The others (Aleph's .f / .n and stems, files that
  // cannot be read) are read by read_input, which reports their problems.
  struct Input {
    std::string path;
    std::optional<ParsedInput> parsed;
    uint64_t hash = 0;
    bool recording = false;
  };
  std::vector<Input> inputs;
  size_t recordings = 0;
  for (const std::string& path : paths) {
    Input in{path, std::nullopt};
    std::error_code ec;
    std::string text;
    Diagnostics quiet;  // read_input reports a file it cannot open
    if (!ends_with(path, ".f") && !ends_with(path, ".n") && fs::is_regular_file(path, ec) &&
        read_text(path, text, quiet)) {
      in.parsed.emplace();
      Diagnostics& d = in.parsed->diags;
      in.parsed->cs = ends_with(path, ".json") ? clause_set_from_json(text, path, d)
                                               : clause_set_from_prolog(text, path, ops, d);
      in.recording = !local_constants(in.parsed->cs).empty();
      in.hash = text_hash(text);
      recordings += in.recording;
    }
    inputs.push_back(std::move(in));
  }
  auto read = [&](Input& in, const std::string& tag) {
    if (!in.parsed) return read_input(in.path, ops, into, diags, tag);
    return read_prolog(in.path, ops, into, diags, ends_with(in.path, ".json"), tag, &*in.parsed);
  };
  bool ok = true;
  if (recordings < 2) {
    for (Input& in : inputs) ok = read(in, {}) && ok;
    return ok;
  }
  // Several recordings: the other inputs first, in their order (kb/games.pl, whose folder
  // the recordings' bias directives are looked for in), then the recordings by hash.
  // Identical texts are the same observations: any order of them merges to the same set.
  std::vector<Input*> by_hash;
  for (Input& in : inputs) {
    if (in.recording) by_hash.push_back(&in);
    else ok = read(in, {}) && ok;
  }
  std::stable_sort(by_hash.begin(), by_hash.end(),
                   [](const Input* a, const Input* b) { return a->hash < b->hash; });
  std::string previous;
  int repeat = 1;
  RecordedFacts facts;
  for (Input* r : by_hash) {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(r->hash));
    std::string tag = "r" + std::string(hex, 8);
    if (tag == previous) {
      tag += "_" + std::to_string(++repeat);
    } else {
      previous = tag;
      repeat = 1;
    }
    diags.add({Severity::Note, "recording " + tag + ": its pieces and states are named " + tag + "_NAME",
               {r->path, 0, 0}, {}});
    size_t from = into.background.size();
    ok = read(*r, tag) && ok;
    facts.drop_repeats(into, from, r->path);
  }
  return ok;
}

void classify_examples(InputSet& in) {
  std::set<PredKey> heads;
  for (const auto& m : in.modes)
    if (m.head && !m.aleph_mode)  // mode/2 also declares background predicates
      if (auto k = head_pred(in.arena, m.atom)) heads.insert(*k);
  std::vector<InputSet::Item> keep;
  for (const auto& b : in.background) {
    auto k = head_pred(in.arena, b.term);
    bool is_rule = in.arena.is_compound(b.term, ":-", 2);
    if (!is_rule && !b.pinned && k && heads.count(*k)) in.positives.push_back(b);
    else keep.push_back(b);
  }
  in.background = std::move(keep);
  std::vector<InputSet::Item> dirs;
  for (const auto& d : in.directives) {
    auto k = head_pred(in.arena, d.term);
    if (k && heads.count(*k)) in.negatives.push_back(d);
    else dirs.push_back(d);
  }
  in.directives = std::move(dirs);
}

bool load_background(const InputSet& in, Engine& engine, Diagnostics& diags) {
  size_t before = diags.error_count();
  std::set<PredKey> refused;  // one error per predicate, naming it
  for (const auto& b : in.background) {
    ast::NodeId head = in.arena.is_compound(b.term, ":-", 2) ? in.arena.arg(b.term, 0) : b.term;
    if (in.arena.is_atom(head, intern("false"))) {  // Aleph's integrity constraint
      diags.warning(b.loc, "an integrity constraint (false :- Body, as Aleph writes them) is not "
                           "used by ilp learn: hypotheses are not checked against it; ignored");
      continue;
    }
    if (engine.add_clause(in.arena, b.term, true)) continue;
    auto k = head_pred(in.arena, head);
    if (k && !refused.insert(*k).second) continue;
    diags.error(b.loc, k ? "the engine refuses clauses for " + pred_text(*k) +
                               " (a builtin it does not let a program redefine)"
                         : std::string("this clause cannot be added to the background knowledge"));
  }
  Limits lim;
  lim.inferences = 10'000'000;
  lim.seconds = 10;
  for (const auto& d : in.directives) {
    if (directive_use(in.arena, d.term) != DirectiveUse::Run) continue;
    Query q = engine.query(in.arena, d.term, lim);
    bool ok = q.next();
    if (q.outcome() == Outcome::Error)
      diags.warning(d.loc, "directive raised " + q.error_text());
    else if (!ok)
      diags.warning(d.loc, "directive failed");
    q.close();
  }
  return diags.error_count() == before;
}

// Lazy evaluation (Aleph's lazy_evaluate/1 and positive_only/1): marks the body modes of
// the named predicates. A comparison `+V >= #C` or `+V =< #C` (either order) is lazy
// without a directive: saturation could not call it with C unbound.
static void mark_lazy_modes(Problem& problem, const std::vector<std::pair<PredKey, Location>>& lazy,
                            const std::vector<std::pair<PredKey, Location>>& positives,
                            Diagnostics& diags) {
  for (Mode& m : problem.modes)
    if (!m.head && is_bound_mode(m)) m.lazy = true;
  for (const auto& [k, loc] : lazy) {
    bool any = false;
    for (Mode& m : problem.modes) {
      if (m.head || !(m.pred == k)) continue;
      any = true;
      if (std::any_of(m.places.begin(), m.places.end(),
                      [](const Place& p) { return p.io == Io::Out; })) {
        diags.warning(loc, "lazy_evaluate(" + pred_text(k) + "): " + m.text +
                               " has output places, which ilp learn does not compute lazily; "
                               "the mode is used as an ordinary one");
        continue;
      }
      m.lazy = true;
    }
    if (!any) diags.warning(loc, "lazy_evaluate(" + pred_text(k) + ") names no body mode");
  }
  for (const auto& [k, loc] : positives) {
    bool any = false;
    for (Mode& m : problem.modes)
      if (!m.head && m.pred == k && m.lazy) any = m.lazy_positives_only = true;
    if (!any)
      diags.warning(loc, "positive_only(" + pred_text(k) + ") names no lazily evaluated body mode");
  }
}

bool build_problem(const InputSet& in, const std::vector<std::string>& overrides,
                   Problem& problem, Diagnostics& diags) {
  size_t before = diags.error_count();
  for (const auto& [name, item] : in.settings) {
    if (!setting_value(problem.settings, name)) {
      // Not ours: Aleph and CProgol have many more settings. A warning names it.
      auto why = foreign_setting(name);
      diags.warning(item.loc, "setting '" + name + "' ignored: " +
                                  (why ? *why : std::string("neither ilp learn, Aleph nor CProgol has it (see `ilp settings`)")));
      continue;
    }
    std::string v = value_text(in.arena, item.term);
    if (auto why = foreign_value(name, v)) {
      diags.warning(item.loc, "setting '" + name + "' ignored: " + *why);
      continue;
    }
    std::string err = v.empty() ? "the value of setting '" + name + "' must be an atom or a number"
                                : apply_setting(problem.settings, name, v);
    if (!err.empty()) diags.error(item.loc, err);
  }
  // The predicates of lazy_evaluate/1 and of positive_only/1 directives.
  std::vector<std::pair<PredKey, Location>> lazy, lazy_positives;
  // A predicate indicator Name/Arity.
  auto indicator = [&](ast::NodeId pi) -> std::optional<PredKey> {
    const ast::Arena& a = in.arena;
    if (!a.is_compound(pi, "/", 2) || a.kind(a.arg(pi, 0)) != ast::Kind::Atom ||
        a.kind(a.arg(pi, 1)) != ast::Kind::Int || a.node(a.arg(pi, 1)).integer < 0)
      return std::nullopt;
    return PredKey{a.name(a.arg(pi, 0)), static_cast<uint32_t>(a.node(a.arg(pi, 1)).integer)};
  };
  for (const auto& d : in.directives) {
    const ast::Arena& a = in.arena;
    if (a.is_compound(d.term, "set", 1)) {
      ast::NodeId flag = a.arg(d.term, 0);
      if (a.is_atom(flag, intern("posonly"))) problem.settings.evalfn = EvalFn::PosOnly;
      else diags.warning(d.loc, "CProgol flag set(" + value_text(a, flag) + ") is not used by ilp learn; ignored");
    } else if (a.is_compound(d.term, "generalise", 1) || a.is_compound(d.term, "generalize", 1)) {
      if (auto k = indicator(a.arg(d.term, 0)))
        problem.targets.push_back(*k);
      else diags.error(d.loc, "generalise/1 takes a predicate indicator Name/Arity");
    } else if (a.is_compound(d.term, "lazy_evaluate", 1) ||
               a.is_compound(d.term, "positive_only", 1)) {
      if (auto k = indicator(a.arg(d.term, 0))) {
        (a.is_compound(d.term, "lazy_evaluate", 1) ? lazy : lazy_positives).push_back({*k, d.loc});
      } else {
        diags.error(d.loc, std::string(atom_name(a.name(d.term))) +
                               "/1 takes a predicate indicator Name/Arity");
      }
    } else if (a.is_compound(d.term, "lgg", 1)) {
      if (auto k = indicator(a.arg(d.term, 0))) {
        auto& l = problem.lgg_targets;
        if (std::find(l.begin(), l.end(), *k) == l.end()) l.push_back(*k);
      } else {
        diags.error(d.loc,
                    "lgg/1 takes a predicate indicator Name/Arity (the target learned by lgg)");
      }
    } else {
      std::string note;
      if (directive_use(a, d.term, &note) == DirectiveUse::Ignored)
        diags.warning(d.loc, "directive ignored: " + note);
    }
  }
  for (const std::string& o : overrides) {
    size_t eq = o.find('=');
    if (eq == std::string::npos) {
      diags.error({"--set", 0, 0}, "expected NAME=VALUE, not '" + o + "'");
      continue;
    }
    std::string name = o.substr(0, eq), value = o.substr(eq + 1);
    if (!setting_value(problem.settings, name)) {
      if (auto why = foreign_setting(name)) {
        diags.warning({"--set", 0, 0}, "setting '" + name + "' ignored: " + *why);
        continue;
      }
    } else if (auto why = foreign_value(name, value)) {
      diags.warning({"--set", 0, 0}, "setting '" + name + "' ignored: " + *why);
      continue;
    }
    std::string err = apply_setting(problem.settings, name, value);
    if (!err.empty()) diags.error({"--set", 0, 0}, err);
  }
  // Aleph scores clauses by coverage (p - n) unless told otherwise; its users' files
  // (whose settings are tuned for that) get the same default.
  if (in.aleph && !problem.settings.evalfn) problem.settings.evalfn = EvalFn::Coverage;
  std::set<PredKey> with_examples;
  for (const auto& e : in.positives)
    if (auto k = head_pred(in.arena, e.term)) with_examples.insert(*k);
  for (const auto& m : in.modes) {
    if (m.head && m.aleph_mode) {  // Aleph's mode/2: a target only where examples say so
      auto k = head_pred(in.arena, m.atom);
      if (!k || !with_examples.count(*k)) continue;
    }
    Mode mode;
    mode.head = m.head;
    mode.recall = m.recall < 0 ? 0 : static_cast<uint64_t>(m.recall);
    mode.loc = m.loc;
    if (m.recall == 0) {
      diags.error(m.loc, "a mode's recall must be a positive integer or *");
      continue;
    }
    if (m.head && in.arena.is_atom(m.atom, intern("false"))) {
      diags.warning(m.loc, "modeh with head false asks for integrity constraints (CProgol, "
                           "Aleph's induce_constraints), which are out of scope; ignored");
      continue;
    }
    std::string err = parse_mode_template(in.arena, m.atom, problem.bank, mode);
    if (!err.empty()) {
      diags.error(m.loc, "malformed mode: " + err);
      continue;
    }
    mode.text = mode_text(mode, problem.bank);
    problem.modes.push_back(std::move(mode));
  }
  mark_lazy_modes(problem, lazy, lazy_positives, diags);
  for (const auto& d : in.determinations) {
    Determination det;
    det.loc = d.loc;
    std::string err = parse_determination(in.arena, d.term, det);
    if (!err.empty()) diags.error(d.loc, err);
    else problem.determinations.push_back(det);
  }
  auto add_examples = [&](const std::vector<InputSet::Item>& items, std::vector<TermId>& out,
                          std::vector<Location>& locs, const char* what) {
    for (const auto& e : items) {
      auto t = problem.bank.from_ast(in.arena, e.term);
      if (!t) {
        diags.warning(e.loc, std::string(what) + " example is not ground; ilp learn uses ground examples only, skipped");
        continue;
      }
      out.push_back(*t);
      locs.push_back(e.loc);
    }
  };
  problem.recordings = in.recordings;
  add_examples(in.positives, problem.positives, problem.positive_locs, "a positive");
  add_examples(in.negatives, problem.negatives, problem.negative_locs, "a negative");
  return diags.error_count() == before;
}

}  // namespace onlooker::logic::learn
