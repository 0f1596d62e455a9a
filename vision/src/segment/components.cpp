// 5. Connected components per colour on the organized grid: grid neighbours (and
// neighbours two pixels away, which bridges single missing returns) closer than the
// neighbour tolerance in 3-D, of one colour class and one layer (surfaces.cpp). The
// organized counterpart of Euclidean cluster extraction: O(pixels), no kd-tree.
#include <algorithm>

#include "segment/stages.hpp"

namespace onlooker::vision::segment_stages {

void find_components(FrameWork& w) {
  // Union-find over the pixels of `above` (the others are never joined), the root of a set
  // its smallest pixel.
  int* parent = w.parent;
  auto find = [parent](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  const int W = w.W, H = w.H;
  const float* xyz = w.xyz;
  const int8_t* cls = w.cls.data();  // locals: the stores into parent cannot move them
  const uint8_t* layer = w.layer.data();
  const Tolerance tol = w.tol;
  for (int i : w.above) parent[i] = i;
  static const int offsets[][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}, {2, 0}, {0, 2}};
  const int steps[6] = {1, W, W + 1, W - 1, 2, 2 * W};  // the same neighbours as indices
  for (int i : w.above) {
    const int r = i / W, c = i - r * W;
    const bool inside = c >= 1 && c + 2 < W && r + 2 < H;  // every neighbour in the image
    const int8_t ci = cls[i];
    const uint8_t li = layer[i];
    int ri = -1;  // root of i's set, found at the first join
    for (int k = 0; k < 6; ++k) {
      if (!inside) {
        const int cc = c + offsets[k][0], rr = r + offsets[k][1];
        if (cc < 0 || cc >= W || rr >= H) continue;
      }
      const int j = i + steps[k];
      if (cls[j] != ci || layer[j] != li) continue;
      if (dist2(&xyz[3 * i], &xyz[3 * j]) < tol.squared(&xyz[3 * i], &xyz[3 * j])) {
        if (ri < 0) ri = find(i);
        const int rj = find(j);
        if (ri != rj) {
          parent[std::max(ri, rj)] = std::min(ri, rj);
          ri = std::min(ri, rj);
        }
      }
    }
  }
  int* comp_of = w.comp_of;
  for (int i : w.above) comp_of[i] = -1;
  w.comps.clear();
  for (int i : w.above) {
    const int root = find(i);
    if (comp_of[root] < 0) {
      comp_of[root] = static_cast<int>(w.comps.size());
      w.comps.push_back({w.cls[i], {}});
    }
    w.comp_index[i] = comp_of[root];
    w.comps[comp_of[root]].pixels.push_back(i);
  }
}

}  // namespace onlooker::vision::segment_stages
