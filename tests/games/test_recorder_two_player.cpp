// The recorder on two-player games: recordings of tic-tac-toe, hexapawn and Connect Four whose
// truth.json replays legally in the model, with alternating turns, each mover's hand from its
// side of the table, placements from the mover's supply, captured pawns in the put-aside area,
// the model's outcome; seeded play covering wins of both sides and draws; byte-identical
// repeated renders.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "onlooker/games/recorder.hpp"
#include "onlooker/games/two_player.hpp"
#include "onlooker/obs/truth.hpp"

using namespace onlooker::games;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path dir;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "onlooker-rec2p-XXXXXX").string();
    REQUIRE(mkdtemp(t.data()));
    dir = t;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

std::string bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A low-resolution, fast recording's options.
RecordOptions tiny(const fs::path& out) {
  RecordOptions o;
  o.out_dir = out.string();
  o.width = 64;
  o.height = 48;
  o.pace = 4;
  o.threads = 2;
  return o;
}

// The model state a truth.json state describes (pieces per place by label).
State state_of(const Game& g, const onlooker::obs::Truth::State& t, int turn) {
  State s;
  for (const auto& names : t.places) {
    std::vector<int> stack;
    for (const auto& n : names) stack.push_back(g.piece_index(n));
    s.places.push_back(stack);
  }
  s.turn = turn;
  return s;
}

int player_index(const Game& g, const std::string& name) {
  const auto names = g.player_names();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

// Records `moves` of `g` and checks that truth.json replays them in the model: every state
// follows from the one before by the recorded legal move of the player whose turn it was,
// turns alternate from the first player, placements come from the mover's supply, the
// mover's hand comes from its side of the table, and the outcomes are the model's.
onlooker::obs::Truth record_and_replay(const Game& g, const std::vector<Move>& moves,
                                       const fs::path& out) {
  record(g, moves, tiny(out));
  const auto t = onlooker::obs::read_truth((out / "truth.json").string());
  REQUIRE(t.game.players);
  CHECK(*t.game.players == g.player_names());
  REQUIRE(t.states.size() == moves.size() + 1);
  REQUIRE(t.moves.size() == moves.size());
  State s = g.start();
  for (size_t i = 0; i < t.states.size(); ++i) {
    CAPTURE(i);
    const auto& ts = t.states[i];
    REQUIRE(ts.turn);
    CHECK(player_index(g, *ts.turn) == static_cast<int>(i % 2));  // alternating, x/white/red first
    CHECK(state_of(g, ts, s.turn) == s);
    REQUIRE(ts.outcome);
    CHECK(*ts.outcome == outcome_text(g, g.outcome(s)));
    CHECK(g.outcome(s).over == (i + 1 == t.states.size()));  // played to its end, no further
    if (i + 1 == t.states.size()) break;
    const auto& tm = t.moves[i];
    const Move m{g.piece_index(tm.piece), -1, -1};
    int from = -1, to = -1;
    for (size_t p = 0; p < g.places().size(); ++p) {
      if (g.places()[p].label == tm.from) from = static_cast<int>(p);
      if (g.places()[p].label == tm.to) to = static_cast<int>(p);
    }
    const Move played{m.piece, from, to};
    REQUIRE_MESSAGE(g.is_legal(s, played), tm.fromto);
    REQUIRE(tm.player);
    CHECK(player_index(g, *tm.player) == s.turn);
    CHECK(g.pieces()[played.piece].owner == s.turn);
    const Place& src = g.places()[from];
    if (src.role != PlaceRole::Board) {
      CHECK(src.role == PlaceRole::Supply);
      CHECK(src.owner == s.turn);
    }
    // The mover's arm: the first player's from the left (x < 0), the second's from the right.
    const auto& first = t.frames[static_cast<size_t>(tm.first_frame)];
    const auto& last = t.frames[static_cast<size_t>(tm.last_frame)];
    REQUIRE(first.hand);
    REQUIRE(last.hand);
    const double side = s.turn == 0 ? -1 : 1;
    const double edge = t.world.board_size[0] / 2;
    CHECK((*first.hand)[0] * side > edge);  // enters from the mover's side ...
    CHECK((*last.hand)[0] * side > 0.5);    // ... and leaves the view that way
    s = g.apply(s, played);
  }
  CHECK(*t.game.outcome == outcome_text(g, g.outcome(s)));
  return t;
}

}  // namespace

TEST_CASE(
    "two-player recordings replay legally: turns alternate, hands from each side, the outcome") {
  TempDir tmp;
  const std::pair<const char*, const char*> cases[] = {
      {"tic-tac-toe", "random"}, {"hexapawn", "strong"}, {"connect-four", "strong,random"}};
  for (const auto& [name, play] : cases) {
    CAPTURE(name);
    GameOptions opts;
    if (std::string(name) == "connect-four") opts.columns = 5, opts.rows = 4;
    const auto g = make_game(name, opts);
    const auto moves = play_moves(*g, parse_play_spec(play), 3);
    const auto t = record_and_replay(*g, moves, tmp.dir / name);
    // Places say what they are for; pieces whose they are.
    for (size_t p = 0; p < g->places().size(); ++p) {
      REQUIRE(t.places[p].role);
      const PlaceRole role = g->places()[p].role;
      CHECK(*t.places[p].role == (role == PlaceRole::Board    ? "board"
                                  : role == PlaceRole::Supply ? "supply"
                                                              : "aside"));
    }
    for (size_t i = 0; i < g->pieces().size(); ++i)
      CHECK(t.pieces[i].owner == g->player_names()[g->pieces()[i].owner]);
    // Pieces waiting in a supply lie on the table beside the board, one beside another.
    const auto& rest = t.frames.front();
    const State start = g->start();
    for (const auto& [upper, lower] : rest.contacts) {
      const int piece = g->piece_index(upper);
      int place = -1;
      for (size_t p = 0; p < start.places.size(); ++p)
        for (int q : start.places[p])
          if (q == piece) place = static_cast<int>(p);
      REQUIRE(place >= 0);
      const bool board = g->places()[place].role == PlaceRole::Board;
      CHECK(lower == (board ? "board" : "table"));
      for (const auto& [label, at] : rest.poses)
        if (label == upper) {
          CHECK(std::fabs(at[2] -
                          ((board ? 0 : t.world.table_top_z) + t.pieces[piece].height / 2)) < 1e-3);
          if (!board) CHECK(std::fabs(at[0]) > t.world.board_size[0] / 2);  // off the board
        }
    }
  }
}

TEST_CASE("hexapawn: a captured pawn is carried to the capturer's put-aside area and lies there") {
  TempDir tmp;
  const auto g = make_game("hexapawn", {});
  const auto moves = play_moves(*g, parse_play_spec("strong"), 1);
  const auto t = record_and_replay(*g, moves, tmp.dir / "hexapawn");
  size_t captures = 0;
  for (size_t i = 0; i < t.moves.size(); ++i) {
    const auto& m = t.moves[i];
    if (!m.captured) continue;
    ++captures;
    REQUIRE(m.aside);
    const int aside = [&] {
      for (size_t p = 0; p < g->places().size(); ++p)
        if (g->places()[p].label == *m.aside) return static_cast<int>(p);
      return -1;
    }();
    REQUIRE(aside >= 0);
    CHECK(g->places()[aside].role == PlaceRole::Aside);
    CHECK(g->places()[aside].owner == player_index(*g, *m.player));  // the capturer's
    // The state after the move has it there ...
    for (const auto& [piece, place] : t.states[i + 1].assignment)
      if (piece == *m.captured) CHECK(place == *m.aside);
    // ... and so do the frames: lifted from the square before the mover's pawn is, then
    // lying on the table in the put-aside area, off the board on the capturer's side.
    int lifted_captured = -1, lifted_mover = -1;
    for (int64_t f = m.first_frame; f <= m.last_frame; ++f) {
      const auto& fr = t.frames[static_cast<size_t>(f)];
      if (fr.lifted == *m.captured && lifted_captured < 0) lifted_captured = static_cast<int>(f);
      if (fr.lifted == m.piece && lifted_mover < 0) lifted_mover = static_cast<int>(f);
    }
    CHECK(lifted_captured >= 0);
    CHECK(lifted_mover > lifted_captured);
    const auto& after = t.frames[static_cast<size_t>(t.states[i + 1].first_frame)];
    const double side = g->places()[aside].x < 0 ? -1 : 1;
    for (const auto& [label, at] : after.poses)
      if (label == *m.captured) {
        CHECK(at[0] * side > t.world.board_size[0] / 2);
        CHECK(std::fabs(at[2] -
                        (t.world.table_top_z + t.pieces[g->piece_index(label)].height / 2)) < 1e-3);
      }
    bool on_table = false;
    for (const auto& [upper, lower] : after.contacts)
      on_table |= upper == *m.captured && lower == "table";
    CHECK(on_table);
  }
  CHECK(captures >= 1);  // the strong players' game captures (the test would be empty otherwise)
}

TEST_CASE("seeded play ends in wins of either player and in draws") {
  for (const char* name : {"tic-tac-toe", "hexapawn", "connect-four"}) {
    CAPTURE(name);
    GameOptions opts;
    if (std::string(name) == "connect-four") opts.columns = 4, opts.rows = 4;  // draws occur
    const auto g = make_game(name, opts);
    std::map<std::string, int> seen;
    for (uint64_t seed = 1; seed <= 200; ++seed) {
      const auto moves = play_moves(*g, parse_play_spec("random"), seed);
      State s = g->start();
      for (const Move& m : moves) s = g->apply(s, m);
      REQUIRE(g->outcome(s).over);
      ++seen[outcome_text(*g, g->outcome(s))];
      CHECK(play_moves(*g, parse_play_spec("random"), seed) == moves);  // seeded: the same game
    }
    for (const auto& p : g->player_names()) CHECK(seen[p + " wins"] > 0);
    if (std::string(name) != "hexapawn") CHECK(seen["draw"] > 0);  // hexapawn has no draws
  }
  // Strong against strong: tic-tac-toe is a draw, hexapawn a win for black (the second player).
  for (const auto& [name, outcome] :
       {std::pair{"tic-tac-toe", "draw"}, {"hexapawn", "black wins"}}) {
    const auto g = make_game(name, {});
    State s = g->start();
    for (const Move& m : play_moves(*g, parse_play_spec("strong"), 1)) s = g->apply(s, m);
    CHECK(outcome_text(*g, g->outcome(s)) == outcome);
  }
  CHECK(parse_play_spec("strong,random").text() == "strong,random");
  CHECK(parse_play_spec("random,random").text() == "random");
  CHECK_THROWS_AS(parse_play_spec("strong,"), GameError);
  CHECK_THROWS_AS(play_moves(*make_game("hanoi", {}), parse_play_spec("random"), 1), GameError);
}

TEST_CASE("games render of a two-player game: the same seed gives byte-identical recordings") {
  TempDir tmp;
  const std::string games = ONLOOKER_GAMES_BINARY;
  for (const char* run : {"a", "b"}) {
    const std::string cmd = games +
                            " render tic-tac-toe --play random --seed 5 --width 64 --height 48"
                            " --pace 4 --quiet --threads " +
                            (run[0] == 'a' ? "1" : "2") + " --out " + (tmp.dir / run).string() +
                            " >/dev/null 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
  }
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(tmp.dir / "a")) {
    const std::string name = e.path().filename().string();
    CHECK_MESSAGE(bytes_of(e.path()) == bytes_of(tmp.dir / "b" / name), name);
    ++files;
  }
  CHECK(files == static_cast<size_t>(std::distance(fs::directory_iterator(tmp.dir / "b"),
                                                   fs::directory_iterator())));
  const std::string text = bytes_of(tmp.dir / "a" / "truth.json");
  const auto t = onlooker::obs::truth_from_json(text, "truth.json");
  CHECK(onlooker::obs::truth_to_json(t) == text);  // the new keys survive a read and a write
  CHECK(files == t.frames.size() + 1);
  CHECK(t.game.moves == "play:random");
  CHECK(t.game.seed == 5);
}
