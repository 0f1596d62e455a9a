// --trace: the pipeline's events as JSON lines, built by the driver from the stages'
// results (the stages themselves print nothing). docs/vision.md lists the events.
#include <nlohmann/json.hpp>

#include "pipeline/sequence.hpp"

namespace onlooker::vision::pipeline {

std::string trace_frame_event(const Sequence& seq, int f, const std::string& name) {
  nlohmann::ordered_json e;
  e["event"] = "frame";
  e["frame"] = name;
  e["objects"] = nlohmann::ordered_json::array();
  const auto& objs = seq.at(f).objects;
  for (size_t d = 0; d < objs.size(); ++d) {
    int track = -1;
    for (const auto& t : seq.tracks)
      if (t.obs[f] == static_cast<int>(d)) track = t.id;
    const Object& o = objs[d];
    e["objects"].push_back({{"colour", o.colour},
                            {"track", track},
                            {"points", o.points},
                            {"centroid", {o.centroid.x, o.centroid.y, o.centroid.z}},
                            {"bottom", o.bottom},
                            {"top", o.top},
                            {"hand_gap", o.hand_gap}});
  }
  const FrameResult& r = seq.at(f);
  if (r.hand_points > 0)
    e["hand"] = {{"points", r.hand_points},
                 {"u", r.hand_u},
                 {"u_min", r.hand_u_min},
                 {"u_max", r.hand_u_max}};
  return e.dump();
}

std::string trace_quiet_event(const Sequence& seq, int f, const std::string& name, bool quiet,
                              const std::vector<int>& pieces, const Permanence& perm) {
  nlohmann::ordered_json e;
  e["event"] = "quiet";
  e["frame"] = name;
  e["quiet"] = quiet;
  e["pieces"] = nlohmann::ordered_json::array();
  for (int t : pieces) {
    nlohmann::ordered_json p;
    p["track"] = t;
    const Object* o = perm.piece_at(seq, t, f);
    p["view"] = o ? (perm.seen_at[t][f] == f ? "seen" : "hidden") : "unseen";
    p["resting"] = o && perm.rests_at(seq, t, f);
    if (o) {
      p["u"] = o->plane_u;
      p["v"] = o->plane_v;
      p["bottom"] = o->bottom;
    }
    e["pieces"].push_back(std::move(p));
  }
  return e.dump();
}

}  // namespace onlooker::vision::pipeline
