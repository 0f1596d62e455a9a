// The output folder: clauses.json (logic's codec), clauses.pl, states.json (obs's codec) and
// one Graphviz file per state, written into a temporary sibling folder and renamed into place.
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "onlooker/logic/files.hpp"
#include "onlooker/obs/states.hpp"
#include "onlooker/vision/clauses_text.hpp"
#include "onlooker/vision/extract.hpp"
#include "onlooker/vision/output.hpp"

namespace onlooker::vision {
namespace fs = std::filesystem;

namespace {

double r4(double v) { return std::round(v * 1e4) / 1e4; }
obs::States::Vec3 vec(const Vec3& v) { return {r4(v.x), r4(v.y), r4(v.z)}; }

void write_file(const fs::path& path, const std::string& text) {
  if (std::string why; !logic::write_file_atomically(path.string(), text, &why))
    throw std::runtime_error(path.string() + ": " + why);
}

std::string dot_id(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string graph_dot(const SceneGraph& g, const std::string& title) {
  std::string out = "digraph " + dot_id(title) + " {\n  label=" + dot_id(title) + ";\n";
  for (const auto& n : g.nodes)
    out += "  " + dot_id(n) + (n == "board" ? " [shape=box];\n" : " [shape=ellipse];\n");
  for (const auto& e : g.edges)
    out += "  " + dot_id(e.a) + " -> " + dot_id(e.b) +
           (e.on ? " [label=\"on\"];\n" : " [dir=none, style=dashed, label=\"contact\"];\n");
  return out + "}\n";
}

namespace {

// The extraction as states.json's struct, every value rounded as it is to be printed.
obs::States observed_states(const Extraction& x) {
  obs::States s;
  s.frames.count = x.frame_names.size();
  s.frames.first = x.frame_names.empty() ? "" : x.frame_names.front();
  s.frames.last = x.frame_names.empty() ? "" : x.frame_names.back();
  s.frames.width = x.width;
  s.frames.height = x.height;
  s.frames.skipped = x.skipped;
  s.frames.range_first = x.first_frame;
  s.frames.range_end = x.end_frame;
  for (const auto& w : x.warnings)
    s.warnings.push_back({w.kind, w.frame >= 0 ? std::optional<int64_t>(w.frame) : std::nullopt,
                          w.file, w.skipped, w.message});
  s.plane.normal = vec(x.plane.normal);
  s.plane.d = r4(x.plane.d);
  const Board& b = x.board;
  const bool two_d = b.dimensions == 2;
  auto places = [](const std::vector<double>& c, const std::vector<int>& n) {
    std::vector<obs::States::Place> a;
    for (size_t i = 0; i < c.size(); ++i) a.push_back({n[i], r4(c[i])});
    return a;
  };
  auto rounded = [](const std::vector<double>& v) {
    std::vector<double> a;
    for (double d : v) a.push_back(std::round(d * 1e8) / 1e8);
    return a;
  };
  s.board.dimensions = b.dimensions;
  s.board.origin = vec(b.origin);
  s.board.x_axis = vec(b.x_axis);
  s.board.y_axis = vec(b.y_axis);
  s.board.z_axis = vec(b.z_axis);
  s.board.singular_values = rounded(b.singular_values);
  s.board.x_places = places(b.x_centres, b.x_numbers);
  s.board.x_sse = rounded(b.x_choice.sse);
  if (two_d) {
    s.board.y_places = places(b.y_centres, b.y_numbers);
    s.board.y_sse = rounded(b.y_choice.sse);
  }
  for (const auto& p : x.pieces)
    s.pieces.push_back({p.name, p.track, p.colour, p.size_mm, p.height_mm,
                        {std::lround(p.mean_rgb[0]), std::lround(p.mean_rgb[1]), std::lround(p.mean_rgb[2])},
                        p.frames_seen, p.owner >= 0 ? kSideNames[p.owner] : ""});
  for (int side : x.players) s.players.push_back(kSideNames[side]);
  // Two players: the off-board places seen holding a piece, and the name of a place.
  std::set<int> off;
  for (const GameState& st : x.states)
    for (int px : st.px)
      if (px < 0) off.insert(-px - 1);
  for (int k : off)
    s.board.off_board.push_back(
        {kOffBoardNames[k], off_board_supply(k) ? "supply" : "aside", kSideNames[off_board_side(k)]});
  auto off_name = [](int px) { return px < 0 ? std::string(kOffBoardNames[-px - 1]) : std::string(); };
  auto on_grid = [](int v) { return v < 0 ? 0 : v; };
  int max_x = 0, max_y = 0;
  for (int v : b.x_numbers) max_x = std::max(max_x, v);
  for (int v : b.y_numbers) max_y = std::max(max_y, v);
  for (size_t i = 0; i < x.states.size(); ++i) {
    const GameState& st = x.states[i];
    obs::States::State o;
    o.index = i;
    o.frame = st.frame;
    o.frame_name = st.frame_name;
    o.first_frame = st.first_frame;
    o.last_frame = st.last_frame;
    o.graph.nodes = st.graph.nodes;
    for (const auto& e : st.graph.edges) (e.on ? o.graph.on : o.graph.contact).emplace_back(e.a, e.b);
    for (size_t k = 0; k < x.pieces.size(); ++k)
      o.pieces.push_back({x.pieces[k].name, on_grid(st.px[k]), two_d ? st.py[k] : 0, vec(st.positions[k]),
                          off_name(st.px[k])});
    // Every place, empty ones too, row by row.
    for (int py = two_d ? 1 : 0; py <= (two_d ? max_y : 0); ++py)
      for (int px = 1; px <= max_x; ++px) {
        obs::States::Cell cell{px, py, {}};
        for (const auto& [place, names] : st.stacks)
          if (place.first == px && place.second == py)
            cell.stack.insert(cell.stack.end(), names.begin(), names.end());
        o.representation.push_back(std::move(cell));
      }
    for (int k : off) {
      obs::States::Cell cell{0, 0, {}, kOffBoardNames[k]};
      for (const auto& [place, names] : st.stacks)
        if (place.first == -(k + 1)) cell.stack.insert(cell.stack.end(), names.begin(), names.end());
      o.representation.push_back(std::move(cell));
    }
    if (st.turn >= 0) o.turn = kSideNames[st.turn];
    s.states.push_back(std::move(o));
  }
  for (const auto& m : x.moves)
    s.moves.push_back({m.state, m.piece, on_grid(m.from_x), two_d ? m.from_y : 0, on_grid(m.to_x),
                       two_d ? m.to_y : 0, m.from_before, m.to_after, off_name(m.from_x), off_name(m.to_x),
                       m.player >= 0 ? kSideNames[m.player] : ""});
  return s;
}

}  // namespace

std::string states_json(const Extraction& x) { return obs::states_to_json(observed_states(x)); }

namespace {

// The output folder as one clean path ("obs/" and "obs" alike).
fs::path clean_out(const std::string& out_dir) {
  fs::path out = fs::path(out_dir).lexically_normal();
  if (out.filename().empty()) out = out.parent_path();
  return out;
}

// Whether `inner` is `outer` or lies inside it (both absolute and canonical).
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

// The path with every symbolic link and ".." resolved, as far as it exists.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) r = fs::absolute(p, ec).lexically_normal();
  if (r.filename().empty()) r = r.parent_path();
  return r;
}

}  // namespace

const char* const kOutputMarker = ".onlooker-vision-extract";

void check_output(const std::string& out_dir, bool force, const std::string& input_dir) {
  const fs::path out = clean_out(out_dir);
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  std::error_code ec;
  if (!input_dir.empty()) {
    // Never write over, into or around the recording: --force would delete it.
    const fs::path in = resolved(input_dir), o = resolved(out);
    const char* how = nullptr;
    if (within(o, in) && within(in, o)) how = "is the recording ";
    else if (within(o, in)) how = "lies inside the recording ";
    else if (within(in, o)) how = "contains the recording ";
    if (how)
      throw std::runtime_error("output folder " + out_dir + " " + how + input_dir +
                               " (refused, also with --force: choose an output folder outside the recording)");
  }
  if (!fs::is_directory(parent, ec))
    throw std::runtime_error(out_dir + ": the folder " + parent.string() + " does not exist");
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec)) throw std::runtime_error(out_dir + ": exists and is not a folder");
    if (!fs::is_empty(out, ec)) {
      if (!force) throw std::runtime_error(out_dir + ": exists and is not empty (use --force to replace it)");
      if (!fs::is_regular_file(out / kOutputMarker, ec))
        throw std::runtime_error(out_dir + ": exists and was not written by vision extract (no " +
                                 std::string(kOutputMarker) +
                                 " file in it); --force only replaces earlier output, so remove it yourself");
    }
  }
}

void write_output(const Extraction& x, const std::string& out_dir, bool force, const std::string& input_dir) {
  check_output(out_dir, force, input_dir);
  const fs::path out = clean_out(out_dir);
  std::error_code ec;
  const fs::path tmp = logic::temporary_sibling(out.string(), "tmp");
  fs::remove_all(tmp, ec);
  try {
    fs::create_directories(tmp / "graphs");
    write_file(tmp / kOutputMarker, "written by vision extract: --force may replace this folder\n");
    write_file(tmp / "clauses.json", logic::clause_set_to_json(x.clauses));
    write_file(tmp / "clauses.pl", clauses_prolog_text(x.clauses));
    write_file(tmp / "states.json", states_json(x));
    for (size_t s = 0; s < x.states.size(); ++s) {
      char name[32];
      std::snprintf(name, sizeof name, "state_%03zu", s);
      write_file(tmp / "graphs" / (std::string(name) + ".dot"),
                 graph_dot(x.states[s].graph, std::string(name) + " (" + x.states[s].frame_name + ")"));
    }
    if (std::string why; !logic::replace_folder(tmp.string(), out.string(), &why)) throw std::runtime_error(why);
  } catch (const std::exception& e) {
    fs::remove_all(tmp, ec);
    throw std::runtime_error(out_dir + ": cannot write output (" + e.what() + ")");
  }
}

}  // namespace onlooker::vision
