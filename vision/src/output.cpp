// The output folder: clauses.json (logic's codec), clauses.pl, states.json and one
// Graphviz file per state, written into a temporary sibling folder and renamed into place.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "onlooker/vision/clauses_text.hpp"
#include "onlooker/vision/extract.hpp"

namespace onlooker::vision {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

double r4(double v) { return std::round(v * 1e4) / 1e4; }
json vec(const Vec3& v) { return json::array({r4(v.x), r4(v.y), r4(v.z)}); }

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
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

std::string states_json(const Extraction& x) {
  json j;
  j["format"] = "onlooker-states";
  j["version"] = 1;
  j["frames"] = {{"count", x.frame_names.size()},
                 {"first", x.frame_names.empty() ? "" : x.frame_names.front()},
                 {"last", x.frame_names.empty() ? "" : x.frame_names.back()},
                 {"width", x.width},
                 {"height", x.height},
                 {"skipped", x.skipped}};
  j["plane"] = {{"normal", vec(x.plane.normal)}, {"d", r4(x.plane.d)}};
  const Board& b = x.board;
  auto places = [](const std::vector<double>& c, const std::vector<int>& n) {
    json a = json::array();
    for (size_t i = 0; i < c.size(); ++i) a.push_back({{"number", n[i]}, {"centre", r4(c[i])}});
    return a;
  };
  auto rounded = [](const std::vector<double>& v) {
    json a = json::array();
    for (double d : v) a.push_back(std::round(d * 1e8) / 1e8);
    return a;
  };
  j["board"] = {{"dimensions", b.dimensions},
                {"origin", vec(b.origin)},
                {"x_axis", vec(b.x_axis)},
                {"y_axis", vec(b.y_axis)},
                {"z_axis", vec(b.z_axis)},
                {"singular_values", rounded(b.singular_values)},
                {"x_places", places(b.x_centres, b.x_numbers)},
                {"x_sse", rounded(b.x_choice.sse)}};
  if (b.dimensions == 2) {
    j["board"]["y_places"] = places(b.y_centres, b.y_numbers);
    j["board"]["y_sse"] = rounded(b.y_choice.sse);
  }
  json pieces = json::array();
  for (const auto& p : x.pieces)
    pieces.push_back({{"name", p.name},
                      {"track", p.track},
                      {"colour", p.colour},
                      {"size_mm", p.size_mm},
                      {"height_mm", p.height_mm},
                      {"rgb", {std::lround(p.mean_rgb[0]), std::lround(p.mean_rgb[1]), std::lround(p.mean_rgb[2])}},
                      {"frames_seen", p.frames_seen}});
  j["pieces"] = pieces;
  int max_x = 0, max_y = 0;
  for (int v : b.x_numbers) max_x = std::max(max_x, v);
  for (int v : b.y_numbers) max_y = std::max(max_y, v);
  json states = json::array();
  for (size_t s = 0; s < x.states.size(); ++s) {
    const GameState& st = x.states[s];
    json on = json::array(), contact = json::array();
    for (const auto& e : st.graph.edges) (e.on ? on : contact).push_back({e.a, e.b});
    json ps = json::array();
    for (size_t i = 0; i < x.pieces.size(); ++i) {
      json p = {{"name", x.pieces[i].name}, {"x", st.px[i]}};
      if (b.dimensions == 2) p["y"] = st.py[i];
      p["position"] = vec(st.positions[i]);
      ps.push_back(p);
    }
    json rep = json::array();
    for (int py = b.dimensions == 2 ? 1 : 0; py <= (b.dimensions == 2 ? max_y : 0); ++py)
      for (int px = 1; px <= max_x; ++px) {
        json stack = json::array();
        for (const auto& [place, names] : st.stacks)
          if (place.first == px && place.second == py)
            for (const auto& nm : names) stack.push_back(nm);
        json cell = {{"x", px}};
        if (b.dimensions == 2) cell["y"] = py;
        cell["stack"] = stack;
        rep.push_back(cell);
      }
    states.push_back({{"index", s},
                      {"frame", st.frame},
                      {"frame_name", st.frame_name},
                      {"frames", {st.first_frame, st.last_frame}},
                      {"graph", {{"nodes", st.graph.nodes}, {"on", on}, {"contact", contact}}},
                      {"pieces", ps},
                      {"representation", rep}});
  }
  j["states"] = states;
  json moves = json::array();
  for (const auto& m : x.moves) {
    json mv = {{"state", m.state}, {"piece", m.piece}};
    if (b.dimensions == 2) {
      mv["from"] = {m.from_x, m.from_y};
      mv["to"] = {m.to_x, m.to_y};
    } else {
      mv["from"] = m.from_x;
      mv["to"] = m.to_x;
    }
    mv["from_before"] = m.from_before;
    mv["to_after"] = m.to_after;
    moves.push_back(mv);
  }
  j["moves"] = moves;
  return j.dump(2) + "\n";
}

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
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  std::error_code ec;
  const std::string tag = std::to_string(::getpid());
  const fs::path tmp = parent / ("." + out.filename().string() + ".tmp-" + tag);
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
    if (fs::exists(out)) {
      const fs::path old = parent / ("." + out.filename().string() + ".old-" + tag);
      fs::rename(out, old);
      try {
        fs::rename(tmp, out);
      } catch (...) {
        fs::rename(old, out, ec);  // put the earlier output back
        throw;
      }
      fs::remove_all(old, ec);
    } else {
      fs::rename(tmp, out);
    }
  } catch (const std::exception& e) {
    fs::remove_all(tmp, ec);
    throw std::runtime_error(out_dir + ": cannot write output (" + e.what() + ")");
  }
}

}  // namespace onlooker::vision
