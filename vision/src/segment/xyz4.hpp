// Four organized-cloud points at a time with SSE2 (x86-64's baseline): their 12 floats,
// x y z one point after another, regrouped into a vector of the four x, one of y, one of z.
// The loops that use it (crop.cpp, colour.cpp) keep a scalar loop for the tail and for
// other processors, and compare exactly as that loop does.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>

namespace onlooker::vision::segment_stages {

inline void load_xyz4(const float* p, __m128& x, __m128& y, __m128& z) {
  const __m128 a = _mm_loadu_ps(p);      // x0 y0 z0 x1
  const __m128 b = _mm_loadu_ps(p + 4);  // y1 z1 x2 y2
  const __m128 c = _mm_loadu_ps(p + 8);  // z2 x3 y3 z3
  // Each pair of shuffles puts points 0 and 1 in lanes 0 and 2 of one vector, points 2 and 3
  // in lanes 0 and 2 of another; the last takes those lanes.
  auto pick = [](__m128 lo, __m128 hi) { return _mm_shuffle_ps(lo, hi, _MM_SHUFFLE(2, 0, 2, 0)); };
  x = pick(_mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 3, 0, 0)),
           _mm_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2)));
  y = pick(_mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 1, 1)),
           _mm_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3)));
  z = pick(_mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2)),
           _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 3, 0, 0)));
}

}  // namespace onlooker::vision::segment_stages
#endif
