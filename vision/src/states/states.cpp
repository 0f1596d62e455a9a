// 7. The game states (each state's semantic graph, positions, places and stacks) and the
// moves between consecutive states.
#include <algorithm>
#include <map>

#include "pipeline/sequence.hpp"

namespace onlooker::vision::pipeline {

void make_states(Extraction& x, const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                 const StateRuns& runs, int first_frame, const SceneParams& scene) {
  std::map<int, std::string> name_of;
  for (const auto& p : x.pieces) name_of[p.track] = p.name;
  for (size_t s = 0; s < runs.states.size(); ++s) {
    const int f = runs.rep[s];
    const FrameResult& r = seq.at(f);
    GameState st;
    st.frame = first_frame + static_cast<int>(seq.used[f]);
    st.first_frame = first_frame + static_cast<int>(seq.used[runs.states[s].first]);
    st.last_frame = first_frame + static_cast<int>(seq.used[runs.states[s].last]);
    st.frame_name = x.frame_names[f];
    // The frame's objects and surfaces, and the pieces hidden there as last seen.
    std::vector<Object> all = r.objects;
    std::vector<std::vector<uint64_t>> keys = r.keys;
    std::vector<std::string> names(all.size());
    for (int t : pieces) {
      const int g = perm.seen_at[t][f];
      if (g == f) {
        names[seq.tracks[t].obs[f]] = name_of.at(t);
      } else {
        all.push_back(*seq.obj(t, g));
        keys.push_back(seq.at(g).keys[seq.tracks[t].obs[g]]);
        names.push_back(name_of.at(t));
      }
    }
    all.insert(all.end(), r.surfaces.begin(), r.surfaces.end());
    names.resize(all.size());
    keys.resize(all.size());
    st.graph = scene_graph(all, names, keys, scene);
    std::map<std::pair<int, int>, std::vector<std::pair<double, std::string>>> stacks;
    for (const auto& p : x.pieces) {
      const Object* o = perm.piece_at(seq, p.track, f);
      Vec3 q = x.board.to_board(o->foot);
      q.z = o->bottom;
      st.positions.push_back(q);
      const auto [px, py] = x.board.place(o->foot);
      st.px.push_back(px);
      st.py.push_back(py);
      // Stacked bottom to top by the median height of their points (Object::middle): a bottom
      // percentile takes the mixed pixels of the edge down to what is below (2 m away at
      // noise 2 a red disk's bottom was 8 mm under the green disk's it stood on), a top one
      // the tip of a pole left on a disk (a Hanoi disk's top 130 mm up, over the disk on it).
      stacks[{st.px.back(), st.py.back()}].push_back({o->middle, p.name});
    }
    for (auto& [place, items] : stacks) {
      std::sort(items.begin(), items.end());
      std::vector<std::string> names_bottom_up;
      for (auto& it : items) names_bottom_up.push_back(it.second);
      st.stacks.push_back({place, names_bottom_up});
    }
    x.states.push_back(std::move(st));
  }
}

namespace {

// A two-player piece carried from the board to a put-aside place: captured by the move.
bool captured(const Board& b, int from_x, int to_x) {
  return b.sides.two_player && from_x > 0 && to_x < 0 && !off_board_supply(-to_x - 1);
}

}  // namespace

void drop_capture_states(Extraction& x) {
  if (!x.board.sides.two_player) return;
  std::vector<GameState> kept;
  for (GameState& st : x.states) {
    bool only_captures = !kept.empty();
    bool any = false;
    if (!kept.empty())
      for (size_t i = 0; i < x.pieces.size() && only_captures; ++i) {
        const GameState& p = kept.back();
        if (p.px[i] == st.px[i] && p.py[i] == st.py[i]) continue;
        any = true;
        only_captures = captured(x.board, p.px[i], st.px[i]);
      }
    if (only_captures && any) continue;  // the capturing piece's carry follows
    kept.push_back(std::move(st));
  }
  x.states = std::move(kept);
}

void make_moves(Extraction& x, const std::function<void(size_t state, int changed)>& not_one_move) {
  auto stack_at = [](const GameState& st, int px, int py) {
    for (const auto& [place, names] : st.stacks)
      if (place.first == px && place.second == py) return names;
    return std::vector<std::string>{};
  };
  for (size_t s = 1; s < x.states.size(); ++s) {
    const GameState &p = x.states[s - 1], &q = x.states[s];
    int changed = 0;
    for (size_t i = 0; i < x.pieces.size(); ++i) {
      if (p.px[i] == q.px[i] && p.py[i] == q.py[i]) continue;
      if (captured(x.board, p.px[i], q.px[i])) continue;
      ++changed;
      Move m;
      m.piece = x.pieces[i].name;
      m.from_x = p.px[i], m.from_y = p.py[i], m.to_x = q.px[i], m.to_y = q.py[i];
      m.from_before = stack_at(p, m.from_x, m.from_y);
      m.to_after = stack_at(q, m.to_x, m.to_y);
      m.state = static_cast<int>(s);
      x.moves.push_back(m);
    }
    if (changed != 1) not_one_move(s, changed);
  }
}

}  // namespace onlooker::vision::pipeline
