// truth.json codec (see truth.hpp). The writer keeps the layout the recorder has always
// written (byte-identical files for the same recording).
#include "onlooker/obs/truth.hpp"

#include "json_read.hpp"

namespace onlooker::obs {

namespace {

using Json = nlohmann::ordered_json;
using detail::Node;

Json vec(const Truth::Vec3& v) { return Json::array({v[0], v[1], v[2]}); }

Json matrix(const std::array<Truth::Row, 3>& rows) {
  Json m = Json::array();
  for (const auto& r : rows) m.push_back(Json::array({r[0], r[1], r[2], r[3]}));
  m.push_back(Json::array({0, 0, 0, 1}));
  return m;
}

Json pairs(const Truth::NamePairs& ps) {
  Json a = Json::array();
  for (const auto& [x, y] : ps) a.push_back(Json::array({x, y}));
  return a;
}

template <class T>
Json optional(const std::optional<T>& v) {
  return v ? Json(*v) : Json(nullptr);
}

// Top level one key per line, arrays one element per line, everything else compact.
std::string layout(const Json& j) {
  std::string out = "{\n";
  size_t k = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++k) {
    out += "  " + Json(it.key()).dump() + ": ";
    if (it->is_array() && !it->empty()) {
      out += "[\n";
      for (size_t i = 0; i < it->size(); ++i) out += "    " + (*it)[i].dump() + (i + 1 < it->size() ? ",\n" : "\n");
      out += "  ]";
    } else {
      out += it->dump();
    }
    out += k + 1 < j.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}

Truth::Vec3 vec_of(const Node& n) {
  const auto v = n.numbers();
  if (v.size() != 3) n.expected("an array of 3 numbers");
  return {v[0], v[1], v[2]};
}

std::array<Truth::Row, 3> matrix_of(const Node& n) {
  const auto rows = n.items();
  if (rows.size() != 4) n.expected("a 4x4 matrix (4 rows)");
  std::array<Truth::Row, 3> out{};
  for (size_t r = 0; r < 3; ++r) {
    const auto v = rows[r].numbers();
    if (v.size() != 4) rows[r].expected("a row of 4 numbers");
    out[r] = {v[0], v[1], v[2], v[3]};
  }
  return out;
}

Truth::NamePairs pairs_of(const Node& n) {
  Truth::NamePairs out;
  for (const Node& p : n.items()) {
    const auto ab = p.strings();
    if (ab.size() != 2) p.expected("an array of 2 names");
    out.emplace_back(ab[0], ab[1]);
  }
  return out;
}

Truth::NamePairs object_of_names(const Node& n) {
  Truth::NamePairs out;
  for (const auto& [k, v] : n.members()) out.emplace_back(k, v.string());
  return out;
}

void frame_range(const Node& n, int64_t& first, int64_t& last) {
  const auto v = n.integers();
  if (v.size() != 2) n.expected("an array [first, last]");
  first = v[0];
  last = v[1];
}

std::optional<int64_t> opt_integer(const Node& n) {
  if (n.is_null()) return std::nullopt;
  return n.integer();
}

std::optional<std::string> opt_string(const Node& n) {
  if (n.is_null()) return std::nullopt;
  return n.string();
}

}  // namespace

std::string truth_to_json(const Truth& t) {
  Json j;
  j["format"] = kTruthFormat;
  j["version"] = kTruthVersion;
  Json params = Json::object();
  for (const auto& [k, v] : t.game.params) params[k] = v;
  const Truth::Game& g = t.game;
  j["game"] = {{"name", g.name}, {"params", params},    {"moves", g.moves}, {"seed", g.seed},
               {"has_goal", g.has_goal}, {"hand", g.hand}, {"pace", g.pace}};
  if (g.players) j["game"]["players"] = *g.players;
  if (g.outcome) j["game"]["outcome"] = *g.outcome;
  const Truth::Counts& c = t.counts;
  j["counts"] = {{"frames", c.frames}, {"states", c.states}, {"moves", c.moves},
                 {"pieces", c.pieces}, {"places", c.places}};
  const Truth::Camera& cam = t.camera;
  j["camera"] = {{"model", cam.model},
                 {"width", cam.width},
                 {"height", cam.height},
                 {"fx", cam.fx},
                 {"fy", cam.fy},
                 {"cx", cam.cx},
                 {"cy", cam.cy},
                 {"fps", cam.fps},
                 {"points_frame", cam.points_frame},
                 {"depth_resolution", cam.depth_resolution},
                 {"position", vec(cam.position)},
                 {"world_from_camera", matrix(cam.world_from_camera)},
                 {"camera_from_world", matrix(cam.camera_from_world)},
                 {"noise", cam.noise},
                 {"distance", cam.distance},
                 {"pitch_deg", cam.pitch_deg}};
  const Truth::World& w = t.world;
  j["world"] = {{"frame", w.frame},
                {"board", {{"centre", Json::array({0, 0, w.board_centre_z})},
                           {"size", vec(w.board_size)},
                           {"checkered", w.checkered},
                           {"square", w.square}}},
                {"table_top_z", w.table_top_z},
                {"poles", {{"radius", w.pole_radius}, {"height", w.pole_height}}},
                {"holes", {{"radius", w.hole_radius}}}};
  Json places = Json::array();
  for (const auto& p : t.places) {
    Json e = {{"label", p.label}, {"index", p.index}, {"position", Json::array({p.x, p.y, 0})}};
    e["grid"] = p.grid;
    if (p.role) e["role"] = *p.role;
    if (p.owner) e["owner"] = *p.owner;
    places.push_back(e);
  }
  j["places"] = places;
  Json pieces = Json::array();
  for (const auto& p : t.pieces) {
    Json e = {{"label", p.label},   {"kind", p.kind}, {"colour", p.colour},
              {"rgb", Json::array({p.rgb[0], p.rgb[1], p.rgb[2]})},
              {"shape", p.shape},   {"size", p.size}, {"movable", p.movable}};
    if (p.half_extents) e["half_extents"] = vec(*p.half_extents);
    if (p.radius) e["radius"] = *p.radius;
    e["height"] = p.height;
    if (p.owner) e["owner"] = *p.owner;
    pieces.push_back(e);
  }
  j["pieces"] = pieces;
  Json states = Json::array();
  for (const auto& s : t.states) {
    Json assign = Json::object();
    for (const auto& [piece, place] : s.assignment) assign[piece] = place;
    Json rep = Json::array();
    for (const auto& names : s.places) rep.push_back(names);
    Json e = {{"index", s.index},
              {"frames", Json::array({s.first_frame, s.last_frame})},
              {"places", rep},
              {"text", s.text},
              {"assignment", assign},
              {"on", pairs(s.on)},
              {"goal", s.goal}};
    if (s.turn) e["turn"] = *s.turn;
    if (s.outcome) e["outcome"] = *s.outcome;
    states.push_back(e);
  }
  j["states"] = states;
  Json moves = Json::array();
  for (const auto& m : t.moves) {
    Json e = {{"index", m.index},
              {"piece", m.piece},
              {"from", m.from},
              {"to", m.to},
              {"frames", Json::array({m.first_frame, m.last_frame})},
              {"from_before", m.from_before},
              {"to_after", m.to_after}};
    e["fromto"] = m.fromto;
    if (m.grid)
      e["grid"] = Json::array({Json::array({(*m.grid)[0][0], (*m.grid)[0][1]}),
                               Json::array({(*m.grid)[1][0], (*m.grid)[1][1]})});
    if (m.player) e["player"] = *m.player;
    if (m.captured) e["captured"] = *m.captured;
    if (m.aside) e["aside"] = *m.aside;
    moves.push_back(e);
  }
  j["moves"] = moves;
  Json frames = Json::array();
  for (const auto& f : t.frames) {
    Json poses = Json::object();
    for (const auto& [piece, at] : f.poses) poses[piece] = vec(at);
    Json e = {{"index", f.index},
              {"file", f.file},
              {"time", f.time},
              {"state", optional(f.state)},
              {"move", optional(f.move)},
              {"phase", f.phase},
              {"held", optional(f.held)},
              {"lifted", optional(f.lifted)},
              {"hand", f.hand ? vec(*f.hand) : Json(nullptr)},
              {"poses", poses},
              {"contacts", pairs(f.contacts)}};
    if (f.visible_pixels) {
      Json vis = Json::object();
      for (const auto& [piece, n] : *f.visible_pixels) vis[piece] = n;
      e["visible_pixels"] = vis;
    }
    frames.push_back(e);
  }
  j["frames"] = frames;
  return layout(j);
}

Truth truth_from_json(const std::string& text, const std::string& file) {
  const Json j = detail::parse_document(text, file, kTruthFormat, kTruthVersion);
  const Node top(j, file, "");
  Truth t;
  const Node g = top.at("game");
  t.game.name = g.at("name").string();
  for (const auto& [k, v] : g.at("params").members()) t.game.params.emplace_back(k, v.integer());
  t.game.moves = g.at("moves").string();
  t.game.seed = static_cast<uint64_t>(g.at("seed").integer());
  t.game.has_goal = g.at("has_goal").boolean();
  t.game.hand = g.at("hand").boolean();
  t.game.pace = g.at("pace").number();
  if (auto players = g.find("players")) t.game.players = players->strings();
  if (auto outcome = g.find("outcome")) t.game.outcome = outcome->string();
  const Node c = top.at("counts");
  t.counts = {static_cast<uint64_t>(c.at("frames").integer()), static_cast<uint64_t>(c.at("states").integer()),
              static_cast<uint64_t>(c.at("moves").integer()), static_cast<uint64_t>(c.at("pieces").integer()),
              static_cast<uint64_t>(c.at("places").integer())};
  const Node cam = top.at("camera");
  t.camera.model = cam.at("model").string();
  t.camera.width = cam.at("width").integer();
  t.camera.height = cam.at("height").integer();
  t.camera.fx = cam.at("fx").number();
  t.camera.fy = cam.at("fy").number();
  t.camera.cx = cam.at("cx").number();
  t.camera.cy = cam.at("cy").number();
  t.camera.fps = cam.at("fps").number();
  t.camera.points_frame = cam.at("points_frame").string();
  t.camera.depth_resolution = cam.at("depth_resolution").number();
  t.camera.position = vec_of(cam.at("position"));
  t.camera.world_from_camera = matrix_of(cam.at("world_from_camera"));
  t.camera.camera_from_world = matrix_of(cam.at("camera_from_world"));
  t.camera.noise = cam.at("noise").number();
  t.camera.distance = cam.at("distance").number();
  t.camera.pitch_deg = cam.at("pitch_deg").number();
  const Node w = top.at("world");
  t.world.frame = w.at("frame").string();
  const Node board = w.at("board");
  t.world.board_centre_z = vec_of(board.at("centre"))[2];
  t.world.board_size = vec_of(board.at("size"));
  t.world.checkered = board.at("checkered").boolean();
  t.world.square = board.at("square").number();
  t.world.table_top_z = w.at("table_top_z").number();
  t.world.pole_radius = w.at("poles").at("radius").number();
  t.world.pole_height = w.at("poles").at("height").number();
  t.world.hole_radius = w.at("holes").at("radius").number();
  for (const Node& p : top.at("places").items()) {
    Truth::Place q;
    q.label = p.at("label").string();
    q.index = static_cast<uint64_t>(p.at("index").integer());
    const Truth::Vec3 at = vec_of(p.at("position"));
    q.x = at[0];
    q.y = at[1];
    const Node grid = p.at("grid");
    q.grid = grid.integers();
    if (q.grid.empty() || q.grid.size() > 2) grid.expected("[n] or [col, row]");
    if (auto role = p.find("role")) q.role = role->string();
    if (auto owner = p.find("owner")) q.owner = owner->string();
    t.places.push_back(std::move(q));
  }
  for (const Node& p : top.at("pieces").items()) {
    Truth::Piece q;
    q.label = p.at("label").string();
    q.kind = p.at("kind").string();
    q.colour = p.at("colour").string();
    const Node rgb = p.at("rgb");
    const auto v = rgb.integers();
    if (v.size() != 3) rgb.expected("an array of 3 integers");
    q.rgb = {v[0], v[1], v[2]};
    q.shape = p.at("shape").string();
    q.size = p.at("size").integer();
    q.movable = p.at("movable").boolean();
    if (auto h = p.find("half_extents")) q.half_extents = vec_of(*h);
    if (auto r = p.find("radius")) q.radius = r->number();
    q.height = p.at("height").number();
    if (auto owner = p.find("owner")) q.owner = owner->string();
    t.pieces.push_back(std::move(q));
  }
  for (const Node& s : top.at("states").items()) {
    Truth::State q;
    q.index = static_cast<uint64_t>(s.at("index").integer());
    frame_range(s.at("frames"), q.first_frame, q.last_frame);
    for (const Node& pl : s.at("places").items()) q.places.push_back(pl.strings());
    q.text = s.at("text").string();
    q.assignment = object_of_names(s.at("assignment"));
    q.on = pairs_of(s.at("on"));
    q.goal = s.at("goal").boolean();
    if (auto turn = s.find("turn")) q.turn = turn->string();
    if (auto outcome = s.find("outcome")) q.outcome = outcome->string();
    t.states.push_back(std::move(q));
  }
  for (const Node& m : top.at("moves").items()) {
    Truth::Move q;
    q.index = static_cast<uint64_t>(m.at("index").integer());
    q.piece = m.at("piece").string();
    q.from = m.at("from").string();
    q.to = m.at("to").string();
    frame_range(m.at("frames"), q.first_frame, q.last_frame);
    q.from_before = m.at("from_before").strings();
    q.to_after = m.at("to_after").strings();
    q.fromto = m.at("fromto").string();
    if (auto grid = m.find("grid")) {
      const auto ends = grid->items();
      if (ends.size() != 2) grid->expected("[[col,row],[col,row]]");
      std::array<std::array<int64_t, 2>, 2> cells{};
      for (size_t k = 0; k < 2; ++k) {
        const auto v = ends[k].integers();
        if (v.size() != 2) ends[k].expected("[col, row]");
        cells[k] = {v[0], v[1]};
      }
      q.grid = cells;
    }
    if (auto player = m.find("player")) q.player = player->string();
    if (auto captured = m.find("captured")) q.captured = captured->string();
    if (auto aside = m.find("aside")) q.aside = aside->string();
    t.moves.push_back(std::move(q));
  }
  for (const Node& f : top.at("frames").items()) {
    Truth::Frame q;
    q.index = static_cast<uint64_t>(f.at("index").integer());
    q.file = f.at("file").string();
    q.time = f.at("time").number();
    q.state = opt_integer(f.at("state"));
    q.move = opt_integer(f.at("move"));
    q.phase = f.at("phase").string();
    q.held = opt_string(f.at("held"));
    q.lifted = opt_string(f.at("lifted"));
    const Node hand = f.at("hand");
    if (!hand.is_null()) q.hand = vec_of(hand);
    for (const auto& [k, v] : f.at("poses").members()) q.poses.emplace_back(k, vec_of(v));
    q.contacts = pairs_of(f.at("contacts"));
    if (auto vis = f.find("visible_pixels")) {
      std::vector<std::pair<std::string, uint64_t>> counts;
      for (const auto& [k, v] : vis->members()) counts.emplace_back(k, static_cast<uint64_t>(v.integer()));
      q.visible_pixels = std::move(counts);
    }
    t.frames.push_back(std::move(q));
  }
  return t;
}

Truth read_truth(const std::string& path) { return truth_from_json(read_text_file(path), path); }

}  // namespace onlooker::obs
