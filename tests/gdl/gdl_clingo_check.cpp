// GDL checked by an independent reasoner: a game description (KIF, as `games export gdl`
// writes it) is translated to ASP, clingo computes init, legal, next, goal and terminal, and
// the states reachable by clingo's own legal and next are enumerated breadth first (this
// program only keeps the set of states). Every state, legal move, successor, goal value and
// terminal flag is compared with the game model's (Game::legal_moves, apply, is_goal; where
// the model has no goal and the theory defines goal/1, the goal with the theory's own).
//
//   gdl_clingo_check FILE.kif GAME THEORY.pl [--obs DIR] [--kb FILE] [--OPTION N]... [--clingo
//   PATH]
//
// THEORY.pl, --obs and --kb name the vocabulary the export used (piece names, place terms).
// Exit: 0 identical, 1 a difference (the first ones printed), 2 bad input, 77 no clingo.
//
// The translation: a relation that depends on `true` gets the state's number as a first
// argument, one that depends on `does` the state's number and the move; (true F) is
// true(I,F), (does R M) is does(I,M,R,M) for the legal moves of the one role, (not L) is
// `not L`, (distinct A B) is A != B, (f a b) is f(a,b), ?x is a variable.
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "onlooker/games/game.hpp"
#include "onlooker/games/learned_two_player.hpp"
#include "onlooker/games/play.hpp"
#include "onlooker/games/theory.hpp"

namespace og = onlooker::games;

namespace {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// --- KIF s-expressions ---------------------------------------------------------------------

struct Sx {
  std::string atom;  // a symbol, number or ?variable when `list` is empty and !is_list
  std::vector<Sx> list;
  bool is_list = false;
  const std::string& head() const {
    static const std::string none;
    return is_list && !list.empty() && !list[0].is_list ? list[0].atom : is_list ? none : atom;
  }
};

std::vector<Sx> parse_kif(const std::string& text) {
  std::vector<Sx> top;
  std::vector<Sx> stack;  // open lists
  size_t i = 0;
  auto emit = [&](Sx x) {
    if (stack.empty())
      top.push_back(std::move(x));
    else
      stack.back().list.push_back(std::move(x));
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '(') {
      Sx x;
      x.is_list = true;
      stack.push_back(std::move(x));
      ++i;
    } else if (c == ')') {
      if (stack.empty()) throw Error("unbalanced ')' at offset " + std::to_string(i));
      Sx x = std::move(stack.back());
      stack.pop_back();
      emit(std::move(x));
      ++i;
    } else {
      size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) &&
             text[j] != '(' && text[j] != ')' && text[j] != ';')
        ++j;
      Sx x;
      x.atom = text.substr(i, j - i);
      emit(std::move(x));
      i = j;
    }
  }
  if (!stack.empty())
    throw Error("unbalanced '(': " + std::to_string(stack.size()) + " open at the end");
  return top;
}

// --- GDL to ASP ----------------------------------------------------------------------------

enum class Level { Static = 0, State = 1, Move = 2 };

std::string asp_constant(const std::string& s) {
  if (s.empty()) throw Error("empty symbol");
  if (s[0] == '?') {
    std::string v = "V";
    for (char c : s.substr(1)) v += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return v;
  }
  bool number = true;
  for (size_t i = 0; i < s.size(); ++i)
    if (!(std::isdigit(static_cast<unsigned char>(s[i])) ||
          (i == 0 && s[i] == '-' && s.size() > 1)))
      number = false;
  if (number) return s;
  std::string low;
  for (char c : s) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  bool plain = std::islower(static_cast<unsigned char>(low[0]));
  for (char c : low) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  return plain ? low : "\"" + low + "\"";
}

std::string asp_term(const Sx& x) {
  if (!x.is_list) return asp_constant(x.atom);
  if (x.list.empty() || x.list[0].is_list) throw Error("a term must start with a function symbol");
  std::string out = asp_constant(x.list[0].atom) + "(";
  for (size_t i = 1; i < x.list.size(); ++i) out += (i > 1 ? "," : "") + asp_term(x.list[i]);
  return out + ")";
}

struct Translator {
  std::map<std::string, Level> level;  // per relation name
  std::vector<std::string> roles;

  static const Sx& rule_head(const Sx& s) { return s.head() == "<=" ? s.list.at(1) : s; }

  Level literal_level(const Sx& l) const {
    const std::string& h = l.head();
    if (h == "true") return Level::State;
    if (h == "does") return Level::Move;
    if (h == "not") return literal_level(l.list.at(1));
    if (h == "distinct") return Level::Static;
    auto it = level.find(h);
    return it == level.end() ? Level::Static : it->second;
  }

  void levels(const std::vector<Sx>& desc) {
    for (const Sx& s : desc) {
      level.emplace(rule_head(s).head(), Level::Static);
      if (rule_head(s).head() == "role") roles.push_back(rule_head(s).list.at(1).atom);
    }
    level["legal"] = std::max(level["legal"], Level::State);  // read in every state
    level["goal"] = std::max(level["goal"], Level::State);
    level["terminal"] = std::max(level["terminal"], Level::State);
    level["next"] = Level::Move;
    for (bool grew = true; grew;) {
      grew = false;
      for (const Sx& s : desc) {
        if (s.head() != "<=") continue;
        Level l = level[rule_head(s).head()];
        for (size_t i = 2; i < s.list.size(); ++i) l = std::max(l, literal_level(s.list[i]));
        if (l > level[rule_head(s).head()]) {
          level[rule_head(s).head()] = l;
          grew = true;
        }
      }
    }
  }

  std::string atom(const Sx& l, Level ctx) const {
    const std::string& h = l.head();
    if (h == "true") return "true(I," + asp_term(l.list.at(1)) + ")";
    if (h == "does")
      return "does(I,M," + asp_term(l.list.at(1)) + "," + asp_term(l.list.at(2)) + ")";
    const auto it = level.find(h);
    const Level lv = it == level.end() ? Level::Static : it->second;
    if (lv > ctx)
      throw Error("relation " + h + " depends on more than the rule it is used in allows");
    std::string args;
    if (lv >= Level::State) args += "I";
    if (lv == Level::Move) args += ",M";
    if (l.is_list)
      for (size_t i = 1; i < l.list.size(); ++i)
        args += (args.empty() ? "" : ",") + asp_term(l.list[i]);
    return asp_constant(h) + (args.empty() ? "" : "(" + args + ")");
  }

  std::string literal(const Sx& l, Level ctx) const {
    const std::string& h = l.head();
    if (h == "not") return "not " + atom(l.list.at(1), ctx);
    if (h == "distinct") return asp_term(l.list.at(1)) + "!=" + asp_term(l.list.at(2));
    if (h == "or") throw Error("(or ...) is not supported by this translator");
    return atom(l, ctx);
  }

  std::string program(const std::vector<Sx>& desc) {
    levels(desc);
    if (roles.empty()) throw Error("the description has no role");
    std::string out;
    for (const Sx& s : desc) {
      const Sx& h = rule_head(s);
      const Level lv = level[h.head()];
      std::vector<std::string> body;
      if (lv == Level::State) body.push_back("state(I)");
      if (lv == Level::Move) body.push_back("trans(I,M)");
      if (s.head() == "<=")
        for (size_t i = 2; i < s.list.size(); ++i) body.push_back(literal(s.list[i], lv));
      out += atom(h, lv);
      for (size_t i = 0; i < body.size(); ++i) out += (i ? ", " : " :- ") + body[i];
      out += ".\n";
    }
    if (roles.size() == 1) {
      out += "trans(I,M) :- legal(I," + asp_constant(roles[0]) + ",M).\n";
      out += "does(I,M," + asp_constant(roles[0]) + ",M) :- trans(I,M).\n";
    } else {
      // Several roles: a joint move j(M1, ..., Mn) takes one legal move of each role.
      std::vector<std::string> ms, legals;
      for (size_t k = 0; k < roles.size(); ++k) {
        ms.push_back("M" + std::to_string(k));
        legals.push_back("legal(I," + asp_constant(roles[k]) + "," + ms.back() + ")");
      }
      std::string j = "j(" + ms[0], body = legals[0];
      for (size_t k = 1; k < roles.size(); ++k) {
        j += "," + ms[k];
        body += ", " + legals[k];
      }
      j += ")";
      out += "trans(I," + j + ") :- " + body + ".\n";
      for (size_t k = 0; k < roles.size(); ++k)
        out += "does(I," + j + "," + asp_constant(roles[k]) + "," + ms[k] + ") :- trans(I," + j +
               ").\n";
    }
    out +=
        "#show init/1.\n#show base/1.\n#show input/2.\n#show legal/3.\n#show next/3.\n#show "
        "goal/3.\n"
        "#show terminal/1.\n";
    return out;
  }
};

// --- clingo --------------------------------------------------------------------------------

// Splits "f(a,g(b,c),d)" into "f" and its top-level arguments.
std::pair<std::string, std::vector<std::string>> split_atom(const std::string& a) {
  const size_t p = a.find('(');
  if (p == std::string::npos) return {a, {}};
  std::vector<std::string> args;
  int depth = 0;
  bool quoted = false;
  std::string cur;
  for (size_t i = p + 1; i + 1 < a.size(); ++i) {
    const char c = a[i];
    if (c == '"') quoted = !quoted;
    if (!quoted && c == '(') ++depth;
    if (!quoted && c == ')') --depth;
    if (!quoted && depth == 0 && c == ',') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  args.push_back(cur);
  return {a.substr(0, p), args};
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs clingo on the files and returns the atoms of its one answer set.
// (`true` facts come from the states file, which holds none in the first call.)
std::vector<std::string> run_clingo(const std::string& clingo,
                                    const std::vector<std::string>& files,
                                    const std::string& err_path) {
  std::string cmd = shell_quote(clingo) + " -V0 --out-atomf=%s -Wno-atom-undefined";
  for (const auto& f : files) cmd += " " + shell_quote(f);
  cmd += " 2> " + shell_quote(err_path);
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw Error("cannot run " + clingo);
  std::string text;
  char buf[65536];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  const int st = pclose(p);
  const int code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  // clingo's exit code: 10 satisfiable, 20 unsatisfiable, 30 satisfiable and exhausted;
  // anything else is an error or an interruption.
  if (code != 10 && code != 20 && code != 30) {
    std::ifstream e(err_path);
    std::stringstream es;
    es << e.rdbuf();
    throw Error("clingo failed (exit " + std::to_string(code) + "):\n" + es.str().substr(0, 4000));
  }
  std::istringstream in(text);
  std::string first;
  std::getline(in, first);
  if (first == "UNSATISFIABLE") throw Error("clingo: the description has no answer set");
  std::vector<std::string> atoms;
  std::istringstream words(first);
  for (std::string w; words >> w;) atoms.push_back(w);
  return atoms;
}

using Fluents = std::set<std::string>;

std::string key(const Fluents& f) {
  std::string out;
  for (const auto& x : f) out += x + " ";
  return out;
}

struct Facts {  // what clingo says of one state
  std::set<std::string> legal;
  std::map<std::string, Fluents> next;  // per move, while its batch is read
  std::map<std::string, size_t> succ;   // per legal move: the number of the state it leads to
  std::string goal;                     // the value (one role), "" when none
  bool terminal = false;
};

// --- the model in the description's vocabulary ---------------------------------------------

std::string asp_of_prolog(const std::string& text) {
  const auto sx = parse_kif(og::gdl_term(text));
  return asp_term(sx.at(0));
}

struct ModelView {
  const og::Game& g;
  std::vector<std::string> piece, place;  // ASP text per piece / place
  Fluents fluents(const og::State& s) const {
    Fluents out;
    for (size_t i = 0; i < s.places.size(); ++i)
      for (size_t k = 0; k < s.places[i].size(); ++k)
        out.insert("at(" + piece[s.places[i][k]] + "," + place[i] + "," + std::to_string(k + 1) +
                   ")");
    return out;
  }
  std::string move(const og::Move& m) const {
    return "move_piece(" + piece[m.piece] + "," + place[m.from] + "," + place[m.to] + ")";
  }
};

// What the description says before any state: init, base and input (role, move).
struct Declared {
  Fluents init, base;
  std::set<std::pair<std::string, std::string>> input;
};

Declared declared(const std::string& clingo, const std::string& prog_path,
                  const std::string& states_path, const std::string& err_path) {
  { std::ofstream(states_path) << ""; }
  Declared d;
  for (const auto& a : run_clingo(clingo, {prog_path, states_path}, err_path)) {
    const auto [name, args] = split_atom(a);
    if (name == "init" && args.size() == 1) d.init.insert(args[0]);
    if (name == "base" && args.size() == 1) d.base.insert(args[0]);
    if (name == "input" && args.size() == 2) d.input.insert({args[0], args[1]});
  }
  return d;
}

// --- two-player games ------------------------------------------------------------------------

struct TwoPlayerView {
  const ModelView& mv;
  std::vector<std::string> roles;  // the description's, = the model's players in turn order
  Fluents fluents(const og::State& s) const {
    Fluents f = mv.fluents(s);
    f.insert("control(" + roles.at(s.turn) + ")");
    return f;
  }
  // The joint move: the player to move's move, noop for the others.
  std::string joint(const og::State& s, const og::Move& m) const {
    std::string out = "j(";
    for (size_t k = 0; k < roles.size(); ++k) {
      if (k) out += ',';
      out += static_cast<int>(k) == s.turn ? mv.move(m) : "noop";
    }
    return out + ")";
  }
};

// What an outcome means as goal values: the winner 100, the others 0; a draw 50 each.
std::map<std::string, std::string> goals_of(const og::Outcome& o,
                                            const std::vector<std::string>& roles) {
  std::map<std::string, std::string> out;
  for (size_t k = 0; k < roles.size(); ++k)
    out[roles[k]] = o.winner < 0 ? "50" : static_cast<int>(k) == o.winner ? "100" : "0";
  return out;
}

// The model's states (every reachable one, or a seeded sample of random games' states, as
// games check takes them) given to clingo in batches; in each, clingo's terminal, goal
// values, legal moves of both roles and the successor of every legal move are compared twice:
// with the game model, and with the learned rules as games check and games play read them
// (LearnedTurns: the moves legal/4 generates, the outcome wins/2 and draw/1 give).
int run_two_player(const og::Game& g, og::LearnedRules& rules, const ModelView& mv,
                   const std::vector<std::string>& roles, const std::string& clingo,
                   const std::string& prog_path, const std::string& states_path,
                   const std::string& err_path, size_t batch, const og::TwoPlayerCheckOptions& o) {
  const auto names = g.player_names();
  if (roles.size() != names.size())
    throw Error("the description has " + std::to_string(roles.size()) + " roles, " + g.name() +
                " " + std::to_string(names.size()) + " players");
  TwoPlayerView tv{mv, {}};
  for (const auto& n : names) tv.roles.push_back(asp_of_prolog(n));
  if (tv.roles != roles) throw Error("the roles are not the players in turn order");

  bool sampled = false;
  const std::vector<og::State> states = og::two_player_states(g, o, &sampled);
  og::LearnedTurns turns(g, rules);
  struct Said {
    std::map<std::string, std::set<std::string>> legal;  // per role
    std::map<std::string, Fluents> next;                 // per joint move
    std::map<std::string, std::string> goal;             // per role ("a|b": several)
    bool terminal = false;
  };
  size_t diffs[2] = {0, 0}, moves = 0, over = 0, calls = 0;
  const char* side[2] = {"model", "learned rules"};
  auto report = [&](int who, const std::string& what) {
    if (++diffs[who] <= 10) std::cout << "DIFF (" << side[who] << "): " << what << "\n";
  };
  const Declared d = declared(clingo, prog_path, states_path, err_path);
  const Fluents& base = d.base;
  Fluents input;  // "role move"
  for (const auto& [r, m] : d.input) input.insert(r + " " + m);
  ++calls;
  if (d.init != tv.fluents(g.start())) report(0, "init is not the model's start state");
  for (size_t done = 0; done < states.size(); done += batch) {
    const size_t end = std::min(states.size(), done + batch);
    {
      std::ofstream out(states_path);
      for (size_t i = done; i < end; ++i) {
        out << "state(" << i << ").\n";
        for (const auto& f : tv.fluents(states[i])) out << "true(" << i << "," << f << ").\n";
      }
    }
    std::vector<Said> said(end - done);
    for (const auto& a : run_clingo(clingo, {prog_path, states_path}, err_path)) {
      const auto [name, args] = split_atom(a);
      if (name == "init" || name == "base" || name == "input") continue;
      const size_t i = std::stoul(args.at(0));
      if (i < done || i >= end) throw Error("clingo answered about state " + args[0]);
      Said& f = said[i - done];
      if (name == "legal")
        f.legal[args.at(1)].insert(args.at(2));
      else if (name == "next")
        f.next[args.at(1)].insert(args.at(2));
      else if (name == "terminal")
        f.terminal = true;
      else if (name == "goal")
        f.goal[args.at(1)] += (f.goal[args.at(1)].empty() ? "" : "|") + args.at(2);
    }
    ++calls;
    for (size_t i = done; i < end; ++i) {
      const og::State& s = states[i];
      const Said& f = said[i - done];
      const Fluents fl = tv.fluents(s);
      const std::string where = " in " + og::state_text(g, s);
      for (const auto& x : fl)
        if (!base.empty() && !base.count(x)) report(0, "fluent " + x + " is not in base");
      // The two references: the model's moves and outcome, and the learned rules'.
      const std::vector<og::Move> ref_moves[2] = {g.legal_moves(s), turns.moves(s)};
      // No learned move and not over: play ends there in a draw (play_game, AlphaBeta).
      const og::Outcome learned = turns.outcome(s);
      const og::Outcome ref_outcome[2] = {
          g.outcome(s), learned.over || !ref_moves[1].empty() ? learned : og::Outcome::draw()};
      over += ref_outcome[0].over;
      for (int who = 0; who < 2; ++who) {
        const og::Outcome& ro = ref_outcome[who];
        if (f.terminal != ro.over) {
          report(who, std::string("terminal is ") + (f.terminal ? "true" : "false") + ", " +
                          side[who] + ": " + og::outcome_text(g, ro) + where);
          continue;
        }
        if (ro.over) {
          if (f.goal != goals_of(ro, roles)) {
            std::string got;
            for (const auto& [r, v] : f.goal) got += " " + r + "=" + v;
            report(who, "goal" + got + ", " + side[who] + ": " + og::outcome_text(g, ro) + where);
          }
          continue;  // GDL says nothing of moves in a terminal state
        }
        std::set<std::string> want;
        for (const og::Move& m : ref_moves[who]) want.insert(mv.move(m));
        for (size_t k = 0; k < roles.size(); ++k) {
          const auto it = f.legal.find(roles[k]);
          const std::set<std::string> got =
              it == f.legal.end() ? std::set<std::string>{} : it->second;
          const std::set<std::string> expect =
              static_cast<int>(k) == s.turn ? want : std::set<std::string>{"noop"};
          if (got != expect) {
            std::string w;
            for (const auto& m : got)
              if (!expect.count(m)) w += " +" + m;
            for (const auto& m : expect)
              if (!got.count(m)) w += " -" + m;
            report(who, "legal moves of " + roles[k] + " differ (+clingo only, -" + side[who] +
                            " only):" + w + where);
          }
          for (const auto& m : got)
            if (!input.empty() && !input.count(roles[k] + " " + m))
              report(0, "legal move " + m + " of " + roles[k] + " is not in input");
        }
        for (const og::Move& m : ref_moves[who]) {
          const auto nx = f.next.find(tv.joint(s, m));
          if (nx == f.next.end()) continue;  // reported as a legal-move difference
          try {
            if (nx->second != tv.fluents(g.apply(s, m)))
              report(who, "next of " + mv.move(m) + " is not the model's successor" + where);
          } catch (const std::logic_error& e) {
            report(who, "the model cannot make the move " + mv.move(m) + where + ": " + e.what());
          }
        }
        if (who == 0) moves += ref_moves[0].size();
      }
    }
  }
  std::cout << g.name();
  for (const auto& [k, v] : g.params()) std::cout << " " << k << "=" << v;
  std::cout << ": " << states.size()
            << (sampled ? " states of seeded random games" : " reachable states") << ", " << moves
            << " legal moves of the model compared, " << over << " terminal states; base "
            << base.size() << " fluents, input " << input.size() << " moves; " << calls
            << " clingo calls: "
            << (diffs[0] ? "DIFFERENT (" + std::to_string(diffs[0]) + " differences)" : "identical")
            << "\n";
  std::cout << g.name() << " against its learned rules (LearnedTurns: legal/4, wins/2, draw/1): "
            << (diffs[1] ? "DIFFERENT (" + std::to_string(diffs[1]) + " differences)" : "identical")
            << "\n";
  return diffs[0] || diffs[1] ? 1 : 0;
}

int run(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: gdl_clingo_check FILE.kif GAME THEORY.pl [--obs DIR] [--kb FILE] "
                 "[--OPTION N]... "
                 "[--clingo PATH] [--batch N] [--sample N --seed S --max-states N]\n";
    return 2;
  }
  const std::string kif_path = argv[1], game = argv[2];
  og::TheorySources src;
  src.theory_path = argv[3];
  std::string clingo = "clingo";
  size_t batch = 2000;
  og::GameOptions opts;
  og::TwoPlayerCheckOptions tpo;  // which states a two-player game is compared in
  const og::GameSpec* spec = og::find_game(game);
  if (!spec) throw Error("unknown game " + game);
  for (int i = 4; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) throw Error(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--obs")
      src.obs_dir = v;
    else if (a == "--kb")
      src.kb_path = v;
    else if (a == "--clingo")
      clingo = v;
    else if (a == "--batch")
      batch = std::stoul(v);
    else if (a == "--sample")
      tpo.sample = std::stoul(v);
    else if (a == "--seed")
      tpo.seed = std::stoull(v);
    else if (a == "--max-states")
      tpo.max_states = std::stoul(v);
    else if (a.rfind("--", 0) == 0 && spec->param(a.substr(2)))
      opts.*(spec->param(a.substr(2))->field) = std::stoi(v);
    else
      throw Error("unknown option " + a);
  }
  if (std::system((shell_quote(clingo) + " --version > /dev/null 2>&1").c_str()) != 0) {
    std::cout << "SKIP: " << clingo
              << " not found (Debian's gringo package; scripts/deps.sh installs it)\n";
    return 77;
  }
  const auto g = og::make_game(game, opts);
  og::LearnedRules rules(*g, src);
  ModelView mv{*g, {}, {}};
  for (size_t i = 0; i < g->pieces().size(); ++i)
    mv.piece.push_back(asp_of_prolog(rules.piece_name(static_cast<int>(i))));
  for (size_t i = 0; i < g->places().size(); ++i)
    mv.place.push_back(asp_of_prolog(rules.place_term(static_cast<int>(i))));

  std::ifstream in(kif_path, std::ios::binary);
  if (!in) throw Error("cannot read " + kif_path);
  std::stringstream ss;
  ss << in.rdbuf();
  Translator tr;
  const std::string program = tr.program(parse_kif(ss.str()));
  const auto dir = std::filesystem::path(kif_path).parent_path() /
                   (std::filesystem::path(kif_path).stem().string() + ".asp");
  std::filesystem::create_directories(dir);
  const std::string prog_path = (dir / "game.lp").string(),
                    states_path = (dir / "states.lp").string(),
                    err_path = (dir / "clingo.err").string();
  { std::ofstream(prog_path) << program; }
  if (g->players() == 2)
    return run_two_player(*g, rules, mv, tr.roles, clingo, prog_path, states_path, err_path, batch,
                          tpo);

  // clingo's side: init, then breadth first over its own legal and next.
  std::vector<Fluents> states;
  std::map<std::string, size_t> index;
  std::vector<Facts> facts;
  const Declared d = declared(clingo, prog_path, states_path, err_path);
  const Fluents& base = d.base;  // (base F) and (input R M), when the description has them
  Fluents input;
  for (const auto& rm : d.input) input.insert(rm.second);
  states.push_back(d.init);
  index[key(d.init)] = 0;
  size_t calls = 1;
  for (size_t done = 0; done < states.size();) {
    const size_t end = std::min(states.size(), done + batch);
    {
      std::ofstream o(states_path);
      for (size_t i = done; i < end; ++i) {
        o << "state(" << i << ").\n";
        for (const auto& f : states[i]) o << "true(" << i << "," << f << ").\n";
      }
    }
    facts.resize(end);
    for (const auto& a : run_clingo(clingo, {prog_path, states_path}, err_path)) {
      const auto [name, args] = split_atom(a);
      if (name == "init" || name == "base" || name == "input") continue;
      const size_t i = std::stoul(args.at(0));
      if (i < done || i >= end)
        throw Error("clingo answered about state " + args[0] + " outside the batch");
      Facts& f = facts[i];
      if (name == "legal")
        f.legal.insert(args.at(2));
      else if (name == "next")
        f.next[args.at(1)].insert(args.at(2));
      else if (name == "terminal")
        f.terminal = true;
      else if (name == "goal") {
        if (!f.goal.empty() && f.goal != args.at(2)) f.goal += "|";
        f.goal += args.at(2);
      }
    }
    ++calls;
    for (size_t i = done; i < end; ++i) {
      for (const auto& m : facts[i].legal) {
        const Fluents& n = facts[i].next[m];
        const auto [it, added] = index.emplace(key(n), states.size());
        if (added) states.push_back(n);
        facts[i].succ[m] = it->second;
      }
      facts[i].next.clear();  // kept as state numbers: chess has over a million moves
    }
    done = end;
  }

  // The model's side, compared state by state.
  og::BreadthFirst bfs(*g, g->start(), [&](const og::State& s) { return g->legal_moves(s); });
  bfs.run();
  size_t diffs = 0, moves = 0, goals = 0, terminals = 0;
  auto report = [&](const std::string& what) {
    if (++diffs <= 10) std::cout << "DIFF: " << what << "\n";
  };
  if (mv.fluents(g->start()) != states[0]) report("init is not the model's start state");
  std::set<std::string> model_keys;
  for (const og::State& s : bfs.states()) {
    const Fluents fl = mv.fluents(s);
    model_keys.insert(key(fl));
    const auto it = index.find(key(fl));
    if (it == index.end()) {
      report("a state the model reaches and clingo does not: " + key(fl));
      continue;
    }
    const Facts& f = facts[it->second];
    for (const auto& x : fl)
      if (!base.empty() && !base.count(x)) report("fluent " + x + " is not in base");
    for (const auto& m : f.legal)
      if (!input.empty() && !input.count(m)) report("legal move " + m + " is not in input");
    const auto legal = g->legal_moves(s);
    std::set<std::string> want;
    for (const og::Move& m : legal) {
      want.insert(mv.move(m));
      const auto after = index.find(key(mv.fluents(g->apply(s, m))));
      const auto nx = f.succ.find(mv.move(m));
      if (f.legal.count(mv.move(m)) &&
          (nx == f.succ.end() || after == index.end() || nx->second != after->second))
        report("next of " + mv.move(m) + " in " + key(fl) + " is not the model's successor");
    }
    moves += want.size();
    if (want != f.legal) {
      std::string w;
      for (const auto& m : f.legal)
        if (!want.count(m)) w += " +" + m;
      for (const auto& m : want)
        if (!f.legal.count(m)) w += " -" + m;
      report("legal moves in " + key(fl) + "differ (+clingo only, -model only):" + w);
    }
    // The goal to compare with: the model's; where the model has none (chess, free play) and
    // the theory defines goal/1, the learned goal as the theory's engine decides it, so the
    // translation is still checked (the learned goal's states are counted, not judged).
    const bool by_theory = !g->has_goal() && rules.defines_goal();
    const bool goal = g->has_goal() ? g->is_goal(s) : by_theory && rules.goal_holds(s);
    goals += goal;
    if (f.goal != (goal ? "100" : "0"))
      report("goal in " + key(fl) + "is " + f.goal + (by_theory ? ", the theory's goal/1 " : ", the model's ") +
             (goal ? "100" : "0"));
    const bool term = goal || legal.empty();
    terminals += term;
    if (f.terminal != term)
      report("terminal in " + key(fl) + "is " + (f.terminal ? "true" : "false"));
  }
  for (const auto& [k, i] : index)
    if (!model_keys.count(k)) report("a state clingo reaches and the model does not: " + k);
  std::cout << g->name();
  for (const auto& [k, v] : g->params()) std::cout << " " << k << "=" << v;
  std::cout << ": clingo " << states.size() << " reachable states (model " << bfs.states().size()
            << "), " << moves << " legal moves of the model compared, " << goals
            << (!g->has_goal() && rules.defines_goal() ? " learned-goal (the model has no goal)" : " goal") << " and "
            << terminals << " terminal states; base " << base.size() << " fluents, input "
            << input.size() << " moves; " << calls << " clingo calls: "
            << (diffs ? "DIFFERENT (" + std::to_string(diffs) + " differences)" : "identical")
            << "\n";
  return diffs ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "gdl_clingo_check: error: " << e.what() << "\n";
    return 2;
  }
}
