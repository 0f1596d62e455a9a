// truth.json: the ground truth beside a recording (camera, world, pieces, places, per-frame
// poses and contacts, states as pieces per place, moves), filled into obs::Truth and written
// by its codec (onlooker/obs/truth.hpp). Schema: docs/games.md.
#include <algorithm>
#include <cmath>

#include "onlooker/games/recorder.hpp"
#include "onlooker/obs/truth.hpp"

namespace onlooker::games {
namespace {

double r4(double v) {  // 0.1 mm / 1e-4 resolution keeps the file short and exact
  const double r = std::round(v * 1e4) / 1e4;
  return r == 0 ? 0.0 : r;  // no "-0.0"
}
obs::Truth::Vec3 vec(const Vec3& v) { return {r4(v.x), r4(v.y), r4(v.z)}; }
std::vector<std::string> labels(const Game& g, const std::vector<int>& pieces) {
  std::vector<std::string> a;
  for (int p : pieces) a.push_back(g.pieces()[p].label);
  return a;
}
std::array<obs::Truth::Row, 3> matrix4(const std::array<double, 9>& R, const std::array<double, 3>& t) {
  std::array<obs::Truth::Row, 3> m{};
  for (int i = 0; i < 3; ++i) m[i] = {r4(R[i * 3]), r4(R[i * 3 + 1]), r4(R[i * 3 + 2]), r4(t[i])};
  return m;
}
std::string list_text(const std::vector<std::string>& xs) {
  std::string out = "[";
  for (size_t i = 0; i < xs.size(); ++i) out += (i ? "," : "") + xs[i];
  return out + "]";
}

}  // namespace

std::string truth_json(const Game& g, const Timeline& tl, const Camera& cam,
                       const RecordOptions& o,
                       const std::vector<std::vector<uint32_t>>* visible) {
  obs::Truth t;
  t.game.name = g.name();
  for (const auto& [k, v] : g.params()) t.game.params.emplace_back(k, v);
  t.game.moves = o.moves_spec;
  t.game.seed = o.seed;
  t.game.has_goal = g.has_goal();
  t.game.hand = o.hand;
  t.game.pace = o.pace;
  const bool two_player = g.players() > 1;
  const auto players = g.player_names();
  auto player = [&](int p) {
    return p >= 0 && p < static_cast<int>(players.size()) ? players[p] : std::string();
  };
  if (two_player) {
    t.game.players = players;
    t.game.outcome = outcome_text(g, g.outcome(tl.states.back()));
  }
  t.counts = {tl.frames.size(), tl.states.size(), tl.states.size() - 1, g.pieces().size(), g.places().size()};
  // world_from_camera maps camera-frame points (as stored in the PCD files) to the board frame.
  std::array<double, 9> Rt{};
  std::array<double, 3> tinv{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Rt[r * 3 + c] = cam.rotation[c * 3 + r];
  for (int r = 0; r < 3; ++r)
    tinv[r] = -(Rt[r * 3] * cam.position[0] + Rt[r * 3 + 1] * cam.position[1] +
                Rt[r * 3 + 2] * cam.position[2]);
  obs::Truth::Camera& c = t.camera;
  c.width = cam.width;
  c.height = cam.height;
  c.fx = cam.fx;
  c.fy = cam.fy;
  c.cx = cam.cx;
  c.cy = cam.cy;
  c.fps = o.fps;
  c.points_frame = "camera optical frame: x right, y down, z forward (metres); "
                   "pixel (u,v) = (fx*x/z+cx, fy*y/z+cy), row v, column u";
  c.depth_resolution = 0.001;
  c.position = {r4(cam.position[0]), r4(cam.position[1]), r4(cam.position[2])};
  c.world_from_camera = matrix4(cam.rotation, cam.position);
  c.camera_from_world = matrix4(Rt, tinv);
  c.noise = o.noise;
  c.distance = o.cam_distance;
  c.pitch_deg = o.cam_pitch;
  const BoardLook& look = g.look();
  obs::Truth::World& w = t.world;
  w.frame = "board frame: origin at the centre of the board's top surface, x to the right "
            "as seen from the camera, y away from the camera, z up (metres)";
  w.board_centre_z = r4(-look.thickness / 2);
  w.board_size = {r4(look.size_x), r4(look.size_y), r4(look.thickness)};
  w.checkered = look.checkered;
  w.square = r4(look.square);
  w.table_top_z = r4(-look.thickness);
  w.pole_radius = r4(look.pole_radius);
  w.pole_height = r4(look.pole_height);
  w.hole_radius = r4(look.hole_radius);
  for (size_t i = 0; i < g.places().size(); ++i) {
    const Place& p = g.places()[i];
    obs::Truth::Place e{p.label, i, r4(p.x), r4(p.y), {}};
    e.grid = p.gy ? std::vector<int64_t>{p.gx, p.gy} : std::vector<int64_t>{p.gx};
    if (two_player) {
      e.role = p.role == PlaceRole::Board    ? "board"
               : p.role == PlaceRole::Supply ? "supply"
                                             : "aside";
      if (p.owner >= 0) e.owner = player(p.owner);
    }
    t.places.push_back(std::move(e));
  }
  for (const Piece& p : g.pieces()) {
    obs::Truth::Piece e;
    e.label = p.label;
    e.kind = p.kind;
    e.colour = p.colour;
    e.rgb = {p.rgb.r, p.rgb.g, p.rgb.b};
    e.shape = shape_name(p.shape);
    e.size = p.size;
    e.movable = p.movable;
    if (p.shape == Shape::Box)
      e.half_extents = obs::Truth::Vec3{r4(p.half_x), r4(p.half_y), r4(p.height / 2)};
    else
      e.radius = r4(p.radius);
    e.height = r4(p.shape == Shape::Sphere ? 2 * p.radius : p.height);
    if (two_player && p.owner >= 0) e.owner = player(p.owner);
    t.pieces.push_back(std::move(e));
  }

  for (size_t i = 0; i < tl.states.size(); ++i) {
    const State& s = tl.states[i];
    obs::Truth::State e;
    e.index = i;
    e.first_frame = tl.state_frames[i].first;
    e.last_frame = tl.state_frames[i].second;
    for (size_t p = 0; p < s.places.size(); ++p) {
      e.places.push_back(labels(g, s.places[p]));
      for (size_t k = 0; k < s.places[p].size(); ++k) {
        const std::string& label = g.pieces()[s.places[p][k]].label;
        auto it = std::find_if(e.assignment.begin(), e.assignment.end(),
                               [&](const auto& a) { return a.first == label; });
        if (it == e.assignment.end()) e.assignment.emplace_back(label, g.places()[p].label);
        else it->second = g.places()[p].label;
        // Supply and put-aside places lay their pieces side by side: nothing is on another.
        if (k > 0 && g.places()[p].role == PlaceRole::Board)
          e.on.emplace_back(label, g.pieces()[s.places[p][k - 1]].label);
      }
    }
    e.text = state_text(g, s);
    e.goal = g.has_goal() && g.is_goal(s);
    if (two_player) {
      e.turn = player(s.turn);
      e.outcome = outcome_text(g, g.outcome(s));
    }
    t.states.push_back(std::move(e));
  }

  for (size_t i = 0; i + 1 < tl.states.size(); ++i) {
    const State& before = tl.states[i];
    const State& after = tl.states[i + 1];
    const Move& m = tl.moves[i];
    const int from = m.from, to = m.to, piece = m.piece;
    obs::Truth::Move e;
    e.index = i;
    e.piece = g.pieces()[piece].label;
    e.from = g.places()[from].label;
    e.to = g.places()[to].label;
    e.first_frame = tl.move_frames[i].first;
    e.last_frame = tl.move_frames[i].second;
    e.from_before = labels(g, before.places[from]);
    e.to_after = labels(g, after.places[to]);
    e.fromto = "fromto(" + e.from + "," + list_text(e.from_before) + "," + e.piece + "," + e.to + "," +
               list_text(e.to_after) + ")";
    if (g.places()[from].gy)
      e.grid = std::array<std::array<int64_t, 2>, 2>{
          {{g.places()[from].gx, g.places()[from].gy}, {g.places()[to].gx, g.places()[to].gy}}};
    if (two_player) {
      e.player = player(before.turn);
      // A capture: the square's piece before the move went to a put-aside place.
      if (!before.places[to].empty() && before.places[to].back() != piece) {
        const int taken = before.places[to].back();
        e.captured = g.pieces()[taken].label;
        for (size_t p = 0; p < after.places.size(); ++p)
          if (g.places()[p].role == PlaceRole::Aside &&
              std::find(after.places[p].begin(), after.places[p].end(), taken) !=
                  after.places[p].end())
            e.aside = g.places()[p].label;
      }
    }
    t.moves.push_back(std::move(e));
  }

  for (size_t i = 0; i < tl.frames.size(); ++i) {
    const FrameSpec& f = tl.frames[i];
    obs::Truth::Frame e;
    e.index = i;
    e.file = frame_file(i, o);
    e.time = std::round(i / o.fps * 1e4) / 1e4;
    if (f.state >= 0) e.state = f.state;
    if (f.move >= 0) e.move = f.move;
    e.phase = f.phase;
    if (f.held >= 0) e.held = g.pieces()[f.held].label;
    if (f.lifted >= 0) e.lifted = g.pieces()[f.lifted].label;
    if (f.hand.visible) e.hand = vec(f.hand.palm);
    for (size_t p = 0; p < g.pieces().size(); ++p) e.poses.emplace_back(g.pieces()[p].label, vec(f.centres[p]));
    for (const auto& [up, low] : f.contacts)
      e.contacts.emplace_back(g.pieces()[up].label, low == kContactTable ? std::string("table")
                                                    : low < 0            ? std::string("board")
                                                                         : g.pieces()[low].label);
    if (visible) {
      std::vector<std::pair<std::string, uint64_t>> vis;
      for (size_t p = 0; p < g.pieces().size(); ++p) vis.emplace_back(g.pieces()[p].label, (*visible)[i][p]);
      e.visible_pixels = std::move(vis);
    }
    t.frames.push_back(std::move(e));
  }
  return obs::truth_to_json(t);
}

}  // namespace onlooker::games
