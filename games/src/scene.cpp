// Scene layout (camera, table, board, fixtures, pieces, hand) and the move timeline.
#include "onlooker/games/scene.hpp"

#include <algorithm>
#include <cmath>

namespace onlooker::games {
namespace {

constexpr float kPalmAbovePiece = 0.045f;  // palm centre above the top of a gripped piece
constexpr float kLiftMargin = 0.02f;       // clearance above the tallest stack or pole
const Vec3 kHandRest{0.95f, 0.10f, 0.30f};  // out of view, to the right (x mirrored: left)
const Vec3 kShoulder{1.05f, 0.40f, 0.38f};  // out of view
constexpr Rgb kSkin{225, 180, 150};
constexpr Rgb kSleeve{70, 80, 110};

Vec3 lerp(const Vec3& a, const Vec3& b, float s) { return a + (b - a) * s; }
float smooth(float u) { return u * u * (3 - 2 * u); }

Primitive piece_primitive(const Piece& p, int16_t owner, const Vec3& centre) {
  Primitive q;
  q.owner = owner;
  q.colour = p.rgb;
  const float h = static_cast<float>(p.height);
  switch (p.shape) {
    case Shape::Cylinder:
      q.kind = PrimKind::Cylinder;
      q.a = {centre.x, centre.y, centre.z - h / 2};
      q.r = static_cast<float>(p.radius);
      q.h = h;
      break;
    case Shape::Box:
      q.kind = PrimKind::Box;
      q.a = centre;
      q.b = {static_cast<float>(p.half_x), static_cast<float>(p.half_y), h / 2};
      break;
    case Shape::Sphere:
      q.kind = PrimKind::Sphere;
      q.a = centre;
      q.r = static_cast<float>(p.radius);
      break;
  }
  return q;
}

Primitive capsule(const Vec3& a, const Vec3& b, float r, Rgb c) {
  Primitive q;
  q.kind = PrimKind::Capsule;
  q.a = a;
  q.b = b;
  q.r = r;
  q.colour = c;
  q.owner = kOwnerHand;
  return q;
}

}  // namespace

Ray Camera::pixel_ray(float u, float v) const {
  const float dx = static_cast<float>((u - cx) / fx), dy = static_cast<float>((v - cy) / fy);
  const auto& R = rotation;
  return {{static_cast<float>(position[0]), static_cast<float>(position[1]),
           static_cast<float>(position[2])},
          {static_cast<float>(R[0] * dx + R[1] * dy + R[2]),
           static_cast<float>(R[3] * dx + R[4] * dy + R[5]),
           static_cast<float>(R[6] * dx + R[7] * dy + R[8])}};
}

Vec3 Camera::to_camera(const Vec3& w) const {
  const double p[3] = {w.x - position[0], w.y - position[1], w.z - position[2]};
  const auto& R = rotation;
  return {static_cast<float>(R[0] * p[0] + R[3] * p[1] + R[6] * p[2]),
          static_cast<float>(R[1] * p[0] + R[4] * p[1] + R[7] * p[2]),
          static_cast<float>(R[2] * p[0] + R[5] * p[1] + R[8] * p[2])};
}

Vec3 Camera::to_world(const Vec3& c) const {
  const auto& R = rotation;
  return {static_cast<float>(R[0] * c.x + R[1] * c.y + R[2] * c.z + position[0]),
          static_cast<float>(R[3] * c.x + R[4] * c.y + R[5] * c.z + position[1]),
          static_cast<float>(R[6] * c.x + R[7] * c.y + R[8] * c.z + position[2])};
}

Camera make_camera(int width, int height, double focal_at_640, double distance, double pitch_deg,
                   const Vec3& target) {
  Camera c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = focal_at_640 * width / 640.0;
  c.cx = (width - 1) / 2.0;
  c.cy = (height - 1) / 2.0;
  const double p = pitch_deg * M_PI / 180.0;
  c.position = {target.x, target.y - distance * std::cos(p), target.z + distance * std::sin(p)};
  const double z[3] = {0, std::cos(p), -std::sin(p)};  // forward
  const double x[3] = {1, 0, 0};                      // right = forward x up, normalised
  const double y[3] = {z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2],
                       z[0] * x[1] - z[1] * x[0]};    // down = forward x right
  for (int i = 0; i < 3; ++i) {
    c.rotation[i * 3 + 0] = x[i];
    c.rotation[i * 3 + 1] = y[i];
    c.rotation[i * 3 + 2] = z[i];
  }
  return c;
}

bool Primitive::intersect(const Ray& ray, float& t, Vec3& n) const {
  switch (kind) {
    case PrimKind::Plane: return intersect_plane(ray, a, r, t, n);
    case PrimKind::Box: return intersect_box(ray, a, b, cos_yaw, sin_yaw, t, n);
    case PrimKind::Cylinder: return intersect_cylinder(ray, a, r, h, t, n);
    case PrimKind::Sphere: return intersect_sphere(ray, a, r, t, n);
    case PrimKind::Capsule: return intersect_capsule(ray, a, b, r, t, n);
  }
  return false;
}

void Primitive::bounds(Vec3& lo, Vec3& hi) const {
  switch (kind) {
    case PrimKind::Plane:
      lo = {-1e30f, -1e30f, -1e30f};
      hi = {1e30f, 1e30f, 1e30f};
      return;
    case PrimKind::Box: {
      const float ex = std::fabs(cos_yaw) * b.x + std::fabs(sin_yaw) * b.y;
      const float ey = std::fabs(sin_yaw) * b.x + std::fabs(cos_yaw) * b.y;
      lo = {a.x - ex, a.y - ey, a.z - b.z};
      hi = {a.x + ex, a.y + ey, a.z + b.z};
      return;
    }
    case PrimKind::Cylinder:
      lo = {a.x - r, a.y - r, a.z};
      hi = {a.x + r, a.y + r, a.z + h};
      return;
    case PrimKind::Sphere:
      lo = {a.x - r, a.y - r, a.z - r};
      hi = {a.x + r, a.y + r, a.z + r};
      return;
    case PrimKind::Capsule:
      lo = {std::min(a.x, b.x) - r, std::min(a.y, b.y) - r, std::min(a.z, b.z) - r};
      hi = {std::max(a.x, b.x) + r, std::max(a.y, b.y) + r, std::max(a.z, b.z) + r};
      return;
  }
}

Rgb Primitive::colour_at(const Vec3& p) const {
  if (checker <= 0) return colour;
  const int i = static_cast<int>(std::floor((p.x - checker_origin_x) / checker));
  const int j = static_cast<int>(std::floor((p.y - checker_origin_y) / checker));
  return ((i + j) & 1) ? colour : colour2;
}

Vec3 piece_centre(const Piece& p, float x, float y, float bottom_z) {
  const float h = static_cast<float>(p.shape == Shape::Sphere ? 2 * p.radius : p.height);
  return {x, y, bottom_z + h / 2};
}

std::vector<Primitive> static_primitives(const Game& g) {
  const BoardLook& look = g.look();
  const float thick = static_cast<float>(look.thickness);
  std::vector<Primitive> out;
  Primitive floor;
  floor.kind = PrimKind::Plane;
  floor.a = {0, 0, 1};
  floor.r = -0.75f;
  floor.colour = {110, 110, 115};
  floor.owner = kOwnerFloor;
  out.push_back(floor);
  Primitive table;
  table.kind = PrimKind::Box;
  table.a = {0, 0.40f, -thick - 0.02f};
  table.b = {1.0f, 0.85f, 0.02f};
  table.colour = {165, 125, 85};
  table.owner = kOwnerTable;
  out.push_back(table);
  Primitive board;
  board.kind = PrimKind::Box;
  board.a = {0, 0, -thick / 2};
  board.b = {static_cast<float>(look.size_x / 2), static_cast<float>(look.size_y / 2), thick / 2};
  board.colour = look.colour;
  board.owner = kOwnerBoard;
  if (look.checkered) {
    // Squares centred on the places: place (1,1) is dark, as on a chess board.
    board.checker = static_cast<float>(look.square);
    board.colour2 = look.dark_colour;
    board.checker_origin_x = static_cast<float>(g.places().front().x - look.square / 2);
    board.checker_origin_y = static_cast<float>(g.places().front().y - look.square / 2);
  }
  out.push_back(board);
  if (look.grid_line > 0 && look.square > 0) {
    // Lines around every square of the grid places (gx, gy >= 1), 1 mm proud of the top.
    double x0 = 1e9, y0 = 1e9;
    int cols = 0, rows = 0;
    for (const Place& pl : g.places())
      if (pl.role == PlaceRole::Board && pl.gx >= 1 && pl.gy >= 1) {
        x0 = std::min(x0, pl.x - look.square / 2);
        y0 = std::min(y0, pl.y - look.square / 2);
        cols = std::max(cols, pl.gx);
        rows = std::max(rows, pl.gy);
      }
    const float w = static_cast<float>(look.grid_line / 2), lift = 0.0005f;
    auto line = [&](double cx, double cy, double hx, double hy) {
      Primitive q;
      q.kind = PrimKind::Box;
      q.a = {static_cast<float>(cx), static_cast<float>(cy), lift};
      q.b = {static_cast<float>(hx), static_cast<float>(hy), lift};
      q.colour = look.line_colour;
      q.owner = kOwnerBoard;
      out.push_back(q);
    };
    const double sq = look.square, len_x = cols * sq, len_y = rows * sq;
    for (int i = 0; i <= cols; ++i) line(x0 + i * sq, y0 + len_y / 2, w, len_y / 2 + w);
    for (int j = 0; j <= rows; ++j) line(x0 + len_x / 2, y0 + j * sq, len_x / 2 + w, w);
  }
  for (const Place& pl : g.places()) {
    const float x = static_cast<float>(pl.x), y = static_cast<float>(pl.y);
    if (look.pole_radius > 0) {
      Primitive pole;
      pole.kind = PrimKind::Cylinder;
      pole.a = {x, y, 0};
      pole.r = static_cast<float>(look.pole_radius);
      pole.h = static_cast<float>(look.pole_height);
      pole.colour = look.pole_colour;
      pole.owner = kOwnerFixture;
      out.push_back(pole);
    }
    if (look.hole_radius > 0) {
      Primitive hole;  // drawn as a thin dark disk on the board
      hole.kind = PrimKind::Cylinder;
      hole.a = {x, y, 0};
      hole.r = static_cast<float>(look.hole_radius);
      hole.h = 0.001f;
      hole.colour = look.hole_colour;
      hole.owner = kOwnerFixture;
      out.push_back(hole);
    }
  }
  for (size_t i = 0; i < g.pieces().size(); ++i) {
    const Piece& p = g.pieces()[i];
    if (p.movable) continue;
    out.push_back(piece_primitive(
        p, static_cast<int16_t>(i),
        piece_centre(p, static_cast<float>(p.fixed_x), static_cast<float>(p.fixed_y), 0)));
  }
  return out;
}

void dynamic_primitives(const Game& g, const FrameSpec& f, std::vector<Primitive>& out) {
  for (size_t i = 0; i < g.pieces().size(); ++i)
    if (g.pieces()[i].movable)
      out.push_back(piece_primitive(g.pieces()[i], static_cast<int16_t>(i), f.centres[i]));
  if (!f.hand.visible) return;
  const HandPose& h = f.hand;
  Primitive palm;
  palm.kind = PrimKind::Sphere;
  palm.a = h.palm;
  palm.r = 0.035f;
  palm.colour = kSkin;
  palm.owner = kOwnerHand;
  out.push_back(palm);
  const Vec3 shoulder{kShoulder.x * static_cast<float>(h.side), kShoulder.y, kShoulder.z};
  Vec3 toward{shoulder.x - h.palm.x, shoulder.y - h.palm.y, 0};
  toward = normalized(toward);
  const Vec3 wrist = h.palm + toward * 0.05f + Vec3{0, 0, 0.015f};
  const Vec3 elbow = (wrist + shoulder) * 0.5f + Vec3{0, 0, -0.06f};
  out.push_back(capsule(wrist, elbow, 0.028f, kSkin));
  out.push_back(capsule(elbow, shoulder, 0.04f, kSleeve));
  const Vec3 side = normalized(cross(toward, Vec3{0, 0, 1}));
  for (float s : {-1.0f, 1.0f}) {
    const Vec3 root = h.palm + side * (0.028f * s) + Vec3{0, 0, -0.01f};
    Vec3 tip;
    if (h.gripping)
      tip = h.grip_centre + side * ((h.grip_radius + 0.01f + h.open * 0.025f) * s);
    else
      tip = h.palm + side * ((0.03f + h.open * 0.02f) * s) + Vec3{0, 0, -0.055f};
    out.push_back(capsule(root, tip, s > 0 ? 0.011f : 0.009f, kSkin));
  }
}

namespace {

float stack_height(const Game& g, const std::vector<int>& stack, size_t count) {
  float z = 0;
  for (size_t i = 0; i < count && i < stack.size(); ++i)
    z += static_cast<float>(g.pieces()[stack[i]].height);
  return z;
}

bool spread_out(const Place& p) {
  return p.role != PlaceRole::Board;
}

// Piece centres and support contacts of a state at rest (movable pieces where their places
// put them, the others where they stand).
void rest_layout(const Game& g, const State& s, int skip, std::vector<Vec3>& centres,
                 std::vector<std::pair<int, int>>& contacts) {
  const auto& pieces = g.pieces();
  centres.assign(pieces.size(), Vec3{});
  contacts.clear();
  for (size_t i = 0; i < pieces.size(); ++i)
    if (!pieces[i].movable) {
      centres[i] = piece_centre(pieces[i], static_cast<float>(pieces[i].fixed_x),
                                static_cast<float>(pieces[i].fixed_y), 0);
      contacts.emplace_back(static_cast<int>(i), -1);
    }
  for (size_t p = 0; p < s.places.size(); ++p) {
    const bool table = spread_out(g.places()[p]);
    int below = -1;
    for (size_t k = 0; k < s.places[p].size(); ++k) {
      const int piece = s.places[p][k];
      if (piece == skip) continue;
      const Vec3 at = rest_position(g, s, static_cast<int>(p), static_cast<int>(k));
      centres[piece] = piece_centre(pieces[piece], at.x, at.y, at.z);
      contacts.emplace_back(piece, table ? kContactTable : below);
      below = piece;
    }
  }
  std::sort(contacts.begin(), contacts.end());
}

// The highest top of anything the hand must clear in `s` (stacks on the board, poles).
float clearance_top(const Game& g, const State& s) {
  float top = static_cast<float>(g.look().pole_height);
  for (size_t p = 0; p < s.places.size(); ++p)
    if (!spread_out(g.places()[p]))
      top = std::max(top, stack_height(g, s.places[p], s.places[p].size()));
  return top;
}

int frames_for(double seconds, double fps, double speed, int minimum) {
  const int n = static_cast<int>(std::lround(seconds * fps / speed));
  return std::max(minimum, n);
}

// One piece carried by the hand from one place to another: `before` is the state it is
// taken from, `after` the state once it is put down.
struct Carry {
  int piece, from, to;
  State before, after;
};

// The carries of move `m` from `s` to `next`: one, or for a capture first the taken piece
// from the target square to the put-aside place, then the mover's piece.
std::vector<Carry> carries_of(const State& s, const Move& m, const State& next) {
  const auto& target = s.places[m.to];
  if (target.empty() || next.places[m.to].size() != target.size())
    return {{m.piece, m.from, m.to, s, next}};
  const int taken = target.back();
  int aside = -1;
  for (size_t p = 0; p < next.places.size(); ++p)
    if (!next.places[p].empty() && next.places[p].back() == taken) aside = static_cast<int>(p);
  State mid = s;
  mid.places[m.to].pop_back();
  mid.places[aside].push_back(taken);
  return {{taken, m.to, aside, s, mid}, {m.piece, m.from, m.to, mid, next}};
}

}  // namespace

Vec3 rest_position(const Game& g, const State& s, int place, int k) {
  const Place& pl = g.places()[place];
  if (!spread_out(pl))
    return {static_cast<float>(pl.x), static_cast<float>(pl.y),
            stack_height(g, s.places[place], k)};
  int rows = 1;
  for (const Place& q : g.places()) rows = std::max(rows, q.gy);
  const double pitch = g.look().square > 0 ? g.look().square : 0.045;
  const int col = k / rows, row = k % rows;
  const double out = pl.x < 0 ? -1 : 1;  // away from the board
  return {static_cast<float>(pl.x + out * col * pitch),
          static_cast<float>(pl.y + (row - (rows - 1) / 2.0) * pitch),
          static_cast<float>(-g.look().thickness)};
}

Timeline build_timeline(const Game& g, const std::vector<Move>& moves, double fps, double speed,
                        bool hand, const Pace& pace) {
  Timeline tl;
  State s = g.start();
  tl.states.push_back(s);
  tl.moves = moves;
  const auto& pieces = g.pieces();
  const bool two_player = g.players() > 1;

  auto idle = [&](double seconds, int state_index) {
    FrameSpec f;
    rest_layout(g, s, -1, f.centres, f.contacts);
    f.state = state_index;
    const int first = static_cast<int>(tl.frames.size());
    const int n = frames_for(seconds, fps, speed, 2);
    for (int k = 0; k < n; ++k) tl.frames.push_back(f);
    tl.state_frames.emplace_back(first, first + n - 1);
  };
  idle(pace.start_idle, 0);

  for (size_t mi = 0; mi < moves.size(); ++mi) {
    const Move& m = moves[mi];
    if (!g.is_legal(s, m))
      throw GameError("move " + std::to_string(mi + 1) + " (" + move_text(g, m) +
                      ") is not legal in state " + state_text(g, s));
    const State next = g.apply(s, m);
    // The mover's arm: the first player's from the left, everyone else's from the right.
    const int side = two_player && s.turn == 0 ? -1 : 1;
    const Vec3 rest{kHandRest.x * side, kHandRest.y, kHandRest.z};
    const int first = static_cast<int>(tl.frames.size());
    const std::vector<Carry> carries = carries_of(s, m, next);
    Vec3 hand_at = rest;  // where the hand is when the next carry begins
    for (size_t ci = 0; ci < carries.size(); ++ci) {
      const Carry& c = carries[ci];
      const bool last = ci + 1 == carries.size();
      const Piece& pc = pieces[c.piece];
      const float h = static_cast<float>(pc.height);
      const Vec3 src =
          rest_position(g, c.before, c.from, static_cast<int>(c.before.places[c.from].size()) - 1);
      const Vec3 dst =
          rest_position(g, c.before, c.to, static_cast<int>(c.before.places[c.to].size()));
      const float clear_bottom = clearance_top(g, c.before) + kLiftMargin;
      const Vec3 up_src{src.x, src.y, clear_bottom + h + kPalmAbovePiece};
      const Vec3 grip_src{src.x, src.y, src.z + h + kPalmAbovePiece};
      const Vec3 up_dst{dst.x, dst.y, clear_bottom + h + kPalmAbovePiece};
      const Vec3 grip_dst{dst.x, dst.y, dst.z + h + kPalmAbovePiece};
      const float grip_r = static_cast<float>(pc.shape == Shape::Box ? pc.half_x : pc.radius);

      // One phase: hand from a to b, fingers from open0 to open1; `carrying` = the piece
      // hangs from the hand (lifted); `after` = the carry has been completed (rest at dst).
      auto phase = [&](const char* name, double seconds, Vec3 a, Vec3 b, float open0, float open1,
                       bool touching, bool carrying, bool land_at_end, bool after) {
        const int n = frames_for(seconds, fps, speed, 1);
        for (int k = 0; k < n; ++k) {
          const float u = smooth(static_cast<float>(k + 1) / n);
          FrameSpec f;
          f.phase = name;
          f.move = static_cast<int>(mi);
          const bool landed = after || (land_at_end && k == n - 1);
          const Vec3 palm = lerp(a, b, u);
          if (carrying && !landed) {
            rest_layout(g, c.before, c.piece, f.centres, f.contacts);
            f.centres[c.piece] = palm - Vec3{0, 0, kPalmAbovePiece + h / 2};
            f.lifted = c.piece;
          } else {
            rest_layout(g, landed ? c.after : c.before, -1, f.centres, f.contacts);
          }
          if (touching) f.held = c.piece;
          f.hand.visible = hand;
          f.hand.side = side;
          f.hand.palm = palm;
          f.hand.open = open0 + (open1 - open0) * u;
          f.hand.gripping = touching;
          f.hand.grip_centre = f.centres[c.piece];
          f.hand.grip_radius = grip_r;
          tl.frames.push_back(std::move(f));
        }
      };
      if (hand) {
        phase("reach", pace.reach, hand_at, up_src, 1, 1, false, false, false, false);
        phase("descend", pace.descend, up_src, grip_src, 1, 1, false, false, false, false);
        phase("grasp", pace.grasp, grip_src, grip_src, 1, 0, true, false, false, false);
      }
      phase("lift", pace.lift, grip_src, up_src, 0, 0, hand, true, false, false);
      phase("carry", pace.carry, up_src, up_dst, 0, 0, hand, true, false, false);
      phase("lower", pace.lower, up_dst, grip_dst, 0, 0, hand, true, true, false);
      if (hand) {
        phase("release", pace.release, grip_dst, grip_dst, 0, 1, true, false, false, true);
        phase("ascend", pace.ascend, grip_dst, up_dst, 1, 1, false, false, false, true);
        if (last) phase("withdraw", pace.withdraw, up_dst, rest, 1, 1, false, false, false, true);
      }
      hand_at = up_dst;
    }
    tl.move_frames.emplace_back(first, static_cast<int>(tl.frames.size()) - 1);
    s = next;
    tl.states.push_back(s);
    idle(mi + 1 == moves.size() ? pace.end_idle : pace.idle, static_cast<int>(mi + 1));
  }
  return tl;
}

}  // namespace onlooker::games
