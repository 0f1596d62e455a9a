// The one median of vision: the middle value of a sample (the upper one of an even count).
#pragma once

#include <algorithm>
#include <vector>

namespace onlooker::vision {

/// The middle value of `v` (the upper of the two middle ones of an even count); `v` must not
/// be empty. Takes a copy: the caller's order is kept.
template <class T>
T median(std::vector<T> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace onlooker::vision
