// states.json codec (see states.hpp). The writer keeps the layout vision has always written,
// with two members added since (frames.range and warnings, which older readers ignore and
// this reader does without), so version 1 stays.
#include "onlooker/obs/states.hpp"

#include "json_read.hpp"

namespace onlooker::obs {

namespace {

using Json = nlohmann::ordered_json;
using detail::Node;

Json vec(const States::Vec3& v) { return Json::array({v[0], v[1], v[2]}); }

Json places(const std::vector<States::Place>& ps) {
  Json a = Json::array();
  for (const auto& p : ps) a.push_back({{"number", p.number}, {"centre", p.centre}});
  return a;
}

Json pairs(const std::vector<std::pair<std::string, std::string>>& ps) {
  Json a = Json::array();
  for (const auto& [x, y] : ps) a.push_back({x, y});
  return a;
}

States::Vec3 vec_of(const Node& n) {
  const auto items = n.items();
  if (items.size() != 3) n.expected("an array of 3 numbers");
  return {items[0].number(), items[1].number(), items[2].number()};
}

std::vector<States::Place> places_of(const Node& n) {
  std::vector<States::Place> out;
  for (const Node& p : n.items()) out.push_back({p.at("number").integer(), p.at("centre").number()});
  return out;
}

std::vector<std::pair<std::string, std::string>> pairs_of(const Node& n) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Node& p : n.items()) {
    const auto ab = p.items();
    if (ab.size() != 2) p.expected("an array of 2 names");
    out.emplace_back(ab[0].string(), ab[1].string());
  }
  return out;
}

// A place of a move: a number on 1-D boards, [x, y] on 2-D ones.
void place_of(const Node& n, bool two_d, int64_t& x, int64_t& y) {
  if (!two_d) {
    x = n.integer();
    return;
  }
  if (!n.is_array() || n.json().size() != 2) n.expected("an array [x, y]");
  const auto xy = n.items();
  x = xy[0].integer();
  y = xy[1].integer();
}

}  // namespace

std::string states_to_json(const States& s) {
  const bool two_d = s.two_d();
  Json j;
  j["format"] = kStatesFormat;
  j["version"] = kStatesVersion;
  j["frames"] = {{"count", s.frames.count},
                 {"first", s.frames.first},
                 {"last", s.frames.last},
                 {"width", s.frames.width},
                 {"height", s.frames.height},
                 {"skipped", s.frames.skipped},
                 {"range", {s.frames.range_first, s.frames.range_end}}};
  Json warnings = Json::array();
  for (const auto& w : s.warnings) {
    Json e = {{"kind", w.kind}};
    if (w.frame) e["frame"] = *w.frame;
    if (!w.file.empty()) e["file"] = w.file;
    e["skipped"] = w.skipped;
    e["message"] = w.message;
    warnings.push_back(e);
  }
  j["warnings"] = warnings;
  j["plane"] = {{"normal", vec(s.plane.normal)}, {"d", s.plane.d}};
  const States::Board& b = s.board;
  j["board"] = {{"dimensions", b.dimensions},
                {"origin", vec(b.origin)},
                {"x_axis", vec(b.x_axis)},
                {"y_axis", vec(b.y_axis)},
                {"z_axis", vec(b.z_axis)},
                {"singular_values", b.singular_values},
                {"x_places", places(b.x_places)},
                {"x_sse", b.x_sse}};
  if (two_d) {
    j["board"]["y_places"] = places(b.y_places);
    j["board"]["y_sse"] = b.y_sse;
  }
  if (!b.off_board.empty()) {
    Json off = Json::array();
    for (const auto& o : b.off_board) off.push_back({{"name", o.name}, {"role", o.role}, {"player", o.player}});
    j["board"]["off_board"] = off;
  }
  Json pieces = Json::array();
  for (const auto& p : s.pieces) {
    Json e = {{"name", p.name},
              {"track", p.track},
              {"colour", p.colour},
              {"size_mm", p.size_mm},
              {"height_mm", p.height_mm},
              {"rgb", {p.rgb[0], p.rgb[1], p.rgb[2]}},
              {"frames_seen", p.frames_seen}};
    if (!p.owner.empty()) e["owner"] = p.owner;
    pieces.push_back(e);
  }
  j["pieces"] = pieces;
  if (!s.players.empty()) j["players"] = s.players;
  Json states = Json::array();
  for (const auto& st : s.states) {
    Json ps = Json::array();
    for (const auto& p : st.pieces) {
      Json e = {{"name", p.name}, {"x", p.x}};
      if (two_d) e["y"] = p.y;
      if (!p.place.empty()) e["place"] = p.place;
      e["position"] = vec(p.position);
      ps.push_back(e);
    }
    Json rep = Json::array();
    for (const auto& c : st.representation) {
      Json cell = {{"x", c.x}};
      if (two_d) cell["y"] = c.y;
      if (!c.place.empty()) cell["place"] = c.place;
      cell["stack"] = c.stack;
      rep.push_back(cell);
    }
    Json e = {{"index", st.index},
              {"frame", st.frame},
              {"frame_name", st.frame_name},
              {"frames", {st.first_frame, st.last_frame}},
              {"graph", {{"nodes", st.graph.nodes}, {"on", pairs(st.graph.on)}, {"contact", pairs(st.graph.contact)}}},
              {"pieces", ps},
              {"representation", rep}};
    if (!st.turn.empty()) e["turn"] = st.turn;
    states.push_back(e);
  }
  j["states"] = states;
  Json moves = Json::array();
  for (const auto& m : s.moves) {
    Json mv = {{"state", m.state}, {"piece", m.piece}};
    if (two_d) {
      mv["from"] = {m.from_x, m.from_y};
      mv["to"] = {m.to_x, m.to_y};
    } else {
      mv["from"] = m.from_x;
      mv["to"] = m.to_x;
    }
    if (!m.from_place.empty()) mv["from_place"] = m.from_place;
    if (!m.to_place.empty()) mv["to_place"] = m.to_place;
    mv["from_before"] = m.from_before;
    mv["to_after"] = m.to_after;
    if (!m.player.empty()) mv["player"] = m.player;
    moves.push_back(mv);
  }
  j["moves"] = moves;
  return j.dump(2) + "\n";
}

States states_from_json(const std::string& text, const std::string& file) {
  const Json j = detail::parse_document(text, file, kStatesFormat, kStatesVersion);
  const Node top(j, file, "");
  States s;
  const Node fr = top.at("frames");
  s.frames.count = static_cast<uint64_t>(fr.at("count").integer());
  s.frames.first = fr.at("first").string();
  s.frames.last = fr.at("last").string();
  s.frames.width = fr.at("width").integer();
  s.frames.height = fr.at("height").integer();
  s.frames.skipped = fr.at("skipped").strings();
  if (auto range = fr.find("range")) {
    const auto r = range->integers();
    if (r.size() != 2 || r[0] > r[1]) range->expected("an array [first, end] with first <= end");
    s.frames.range_first = r[0];
    s.frames.range_end = r[1];
  } else {
    s.frames.range_end = static_cast<int64_t>(s.frames.count + s.frames.skipped.size());
  }
  if (auto ws = top.find("warnings"))
    for (const Node& w : ws->items()) {
      States::Warning e;
      e.kind = w.at("kind").string();
      if (auto f = w.find("frame")) e.frame = f->integer();
      if (auto f = w.find("file")) e.file = f->string();
      e.skipped = w.at("skipped").boolean();
      e.message = w.at("message").string();
      s.warnings.push_back(std::move(e));
    }
  const Node pl = top.at("plane");
  s.plane.normal = vec_of(pl.at("normal"));
  s.plane.d = pl.at("d").number();
  const Node b = top.at("board");
  s.board.dimensions = b.at("dimensions").integer();
  if (s.board.dimensions != 1 && s.board.dimensions != 2)
    b.at("dimensions").fail("expected 1 or 2, found " + std::to_string(s.board.dimensions));
  const bool two_d = s.two_d();
  s.board.origin = vec_of(b.at("origin"));
  s.board.x_axis = vec_of(b.at("x_axis"));
  s.board.y_axis = vec_of(b.at("y_axis"));
  s.board.z_axis = vec_of(b.at("z_axis"));
  s.board.singular_values = b.at("singular_values").numbers();
  s.board.x_places = places_of(b.at("x_places"));
  s.board.x_sse = b.at("x_sse").numbers();
  if (two_d) {
    s.board.y_places = places_of(b.at("y_places"));
    s.board.y_sse = b.at("y_sse").numbers();
  }
  if (auto off = b.find("off_board"))
    for (const Node& o : off->items())
      s.board.off_board.push_back({o.at("name").string(), o.at("role").string(), o.at("player").string()});
  for (const Node& p : top.at("pieces").items()) {
    States::Piece q;
    q.name = p.at("name").string();
    q.track = p.at("track").integer();
    q.colour = p.at("colour").string();
    q.size_mm = p.at("size_mm").integer();
    q.height_mm = p.at("height_mm").integer();
    const Node rgb = p.at("rgb");
    const auto c = rgb.integers();
    if (c.size() != 3) rgb.expected("an array of 3 integers");
    q.rgb = {c[0], c[1], c[2]};
    q.frames_seen = p.at("frames_seen").integer();
    if (auto o = p.find("owner")) q.owner = o->string();
    s.pieces.push_back(std::move(q));
  }
  if (auto pl = top.find("players")) s.players = pl->strings();
  for (const Node& st : top.at("states").items()) {
    States::State t;
    t.index = static_cast<uint64_t>(st.at("index").integer());
    t.frame = st.at("frame").integer();
    t.frame_name = st.at("frame_name").string();
    const Node range = st.at("frames");
    const auto fl = range.integers();
    if (fl.size() != 2) range.expected("an array [first, last]");
    t.first_frame = fl[0];
    t.last_frame = fl[1];
    const Node g = st.at("graph");
    t.graph.nodes = g.at("nodes").strings();
    t.graph.on = pairs_of(g.at("on"));
    t.graph.contact = pairs_of(g.at("contact"));
    for (const Node& p : st.at("pieces").items()) {
      States::PiecePlace q;
      q.name = p.at("name").string();
      q.x = p.at("x").integer();
      if (two_d) q.y = p.at("y").integer();
      q.position = vec_of(p.at("position"));
      if (auto pl = p.find("place")) q.place = pl->string();
      t.pieces.push_back(std::move(q));
    }
    for (const Node& c : st.at("representation").items()) {
      States::Cell cell;
      cell.x = c.at("x").integer();
      if (two_d) cell.y = c.at("y").integer();
      cell.stack = c.at("stack").strings();
      if (auto pl = c.find("place")) cell.place = pl->string();
      t.representation.push_back(std::move(cell));
    }
    if (auto tu = st.find("turn")) t.turn = tu->string();
    s.states.push_back(std::move(t));
  }
  for (const Node& m : top.at("moves").items()) {
    States::Move mv;
    mv.state = m.at("state").integer();
    mv.piece = m.at("piece").string();
    place_of(m.at("from"), two_d, mv.from_x, mv.from_y);
    place_of(m.at("to"), two_d, mv.to_x, mv.to_y);
    mv.from_before = m.at("from_before").strings();
    mv.to_after = m.at("to_after").strings();
    if (auto f = m.find("from_place")) mv.from_place = f->string();
    if (auto t = m.find("to_place")) mv.to_place = t->string();
    if (auto pl = m.find("player")) mv.player = pl->string();
    s.moves.push_back(std::move(mv));
  }
  return s;
}

States read_states(const std::string& path) { return states_from_json(read_text_file(path), path); }

}  // namespace onlooker::obs
