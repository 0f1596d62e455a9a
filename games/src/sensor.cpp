// The sensor model (see render.hpp's SensorOptions): dropouts at depth edges and on dark
// surfaces, depth noise per 4x4 block, disparity quantisation, colour noise per 2x2 block,
// depth to the millimetre, and the points from the depths. Each pixel goes through the
// scalar functions below; the SSE2 loops do the same operations in the same order on four
// pixels at once (no FMA, no reassociation, the same comparisons), so their bytes are equal.
#include "sensor.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace onlooker::games::detail {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Irwin-Hall approximation of a standard normal from 64 random bits (4 x 16-bit uniforms).
inline float gauss4(uint64_t h) {
  const float s =
      float(h & 0xFFFF) + float((h >> 16) & 0xFFFF) + float((h >> 32) & 0xFFFF) + float(h >> 48);
  return (s * (1.0f / 65536.0f) - 2.0f) * 1.7320508f;
}

// Triangular approximation of a standard normal from 20 random bits.
inline float gauss2(uint64_t bits) {
  const float s = float(bits & 0x3FF) + float((bits >> 10) & 0x3FF);
  return (s * (1.0f / 1024.0f) - 1.0f) * 2.4494897f;
}

// round_half_away for 0 <= x < 2^31, as an integer.
inline uint32_t round_nonnegative(float x) {
  const int32_t t = static_cast<int32_t>(x);
  return static_cast<uint32_t>(t + (x - static_cast<float>(t) >= 0.5f));
}

inline uint32_t clamp_u8(float v) {
  return round_nonnegative(std::min(255.0f, std::max(0.0f, v)));
}

// The float bounds equivalent to comparing a float with a double: z >= d exactly when
// z >= at_least(d), and z <= d exactly when z <= at_most(d).
float at_least(double d) {
  float f = static_cast<float>(d);
  if (static_cast<double>(f) < d) f = std::nextafter(f, kInf);
  return f;
}
float at_most(double d) {
  float f = static_cast<float>(d);
  if (static_cast<double>(f) > d) f = std::nextafter(f, -kInf);
  return f;
}

struct Model {
  int W, H;
  bool effects, depth_noise, quantise, colour_noise, edge_dropout, dark_dropout;
  float level, fb, p_edge, p_dark, min_range, max_range, inv_fx, inv_fy, cx, cy;
  uint64_t base;
};

// The random draw of a pixel that drops out with probability pd.
inline float decide(const Model& m, size_t i, float pd) {
  const uint64_t h = mix64(m.base + i * 0x9E3779B97F4A7C15ull + 3);
  return (h >> 40) * (1.0f / 16777216.0f) < pd ? 1.0f : 0.0f;
}

// Whether pixel i = (u, v) returns no depth (its neighbours' clean depths decide edges).
inline float dropped(const Model& m, const float* depth, const uint32_t* rgb, int u, int v,
                     size_t i) {
  const float z = depth[i];
  float pd = 0;
  if (!std::isfinite(z)) return 0;
  if (m.edge_dropout) {
    float jump = 0;
    if (u + 1 < m.W) jump = std::max(jump, std::fabs(std::min(depth[i + 1], 1e3f) - z));
    if (u > 0) jump = std::max(jump, std::fabs(std::min(depth[i - 1], 1e3f) - z));
    if (v + 1 < m.H) jump = std::max(jump, std::fabs(std::min(depth[i + m.W], 1e3f) - z));
    if (v > 0) jump = std::max(jump, std::fabs(std::min(depth[i - m.W], 1e3f) - z));
    if (jump > 0.03f * z) pd = m.p_edge;
  }
  if (m.dark_dropout) {
    const uint32_t c = rgb[i];
    const float lum =
        0.299f * ((c >> 16) & 0xFF) + 0.587f * ((c >> 8) & 0xFF) + 0.114f * (c & 0xFF);
    if (lum < 50) pd = std::max(pd, m.p_dark * (1 - lum / 50));
  }
  return pd > 0 ? decide(m, i, pd) : 0;
}

// Per row of pixels, the noise of each pixel's block: depth noise as the factor k of
// z += k z^2, colour noise per channel as the value added.
struct RowNoise {
  std::vector<float> depth_k, red, green, blue;
};

// Pixel i = (u, v) from its clean depth and colour to its point and sensed colour.
inline void finish(const Model& m, const RowNoise& rn, int u, int v, size_t i, float* x, float* y,
                   float* zs, uint32_t* rgb, const float* drop) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  float z = zs[i];
  if (!(z >= m.min_range && z <= m.max_range) || drop[i] != 0) {
    x[i] = y[i] = zs[i] = nan;
    rgb[i] = pack_rgb(0, 0, 0);
    return;
  }
  if (m.effects) {
    // Depth noise is correlated over 4x4 pixel blocks (a structured-light sensor matches
    // correlation windows, so neighbours err together) and colour noise over 2x2 blocks
    // (Bayer demosaicing); this also keeps the PCD files compressible.
    if (m.depth_noise) z += rn.depth_k[u] * z * z;
    if (m.quantise) z = m.fb / (round_half_away(8 * m.fb / z) / 8);
    if (m.colour_noise) {
      const uint32_t c = rgb[i];
      rgb[i] = 0xFF000000u | clamp_u8(((c >> 16) & 0xFF) + rn.red[u]) << 16 |
               clamp_u8(((c >> 8) & 0xFF) + rn.green[u]) << 8 | clamp_u8((c & 0xFF) + rn.blue[u]);
    }
  }
  z = round_half_away(z * 1000.0f) * 0.001f;  // depth to the millimetre
  zs[i] = z;
  x[i] = (static_cast<float>(u) - m.cx) * z * m.inv_fx;
  y[i] = (static_cast<float>(v) - m.cy) * z * m.inv_fy;
}

#if defined(__SSE2__)
inline __m128 abs4(__m128 x) {
  return _mm_and_ps(x, _mm_castsi128_ps(_mm_set1_epi32(0x7FFFFFFF)));
}
inline __m128 select4(__m128 mask, __m128 a, __m128 b) {
  return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
}
inline __m128 round_half_away4(__m128 x) {
  const __m128 big = _mm_cmpnlt_ps(abs4(x), _mm_set1_ps(8388608.0f));
  const __m128 one = _mm_set1_ps(1.0f);
  const __m128 t = _mm_cvtepi32_ps(_mm_cvttps_epi32(x));
  const __m128 f = _mm_sub_ps(x, t);
  const __m128 r = _mm_sub_ps(_mm_add_ps(t, _mm_and_ps(_mm_cmpge_ps(f, _mm_set1_ps(0.5f)), one)),
                              _mm_and_ps(_mm_cmple_ps(f, _mm_set1_ps(-0.5f)), one));
  return select4(big, x, r);
}
inline __m128i clamp_u8_4(__m128 v) {
  const __m128 c = _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(255.0f));
  const __m128i t = _mm_cvttps_epi32(c);
  const __m128 up = _mm_cmpge_ps(_mm_sub_ps(c, _mm_cvtepi32_ps(t)), _mm_set1_ps(0.5f));
  return _mm_sub_epi32(t, _mm_castps_si128(up));  // the mask is -1 where rounding up
}
inline __m128 channel4(__m128i c, int shift) {
  return _mm_cvtepi32_ps(_mm_and_si128(_mm_srli_epi32(c, shift), _mm_set1_epi32(0xFF)));
}

// dropped() for pixels i .. i+3, none on the frame's border.
inline void dropped4(const Model& m, const float* depth, const uint32_t* rgb, size_t i,
                     float* drop) {
  const __m128 z = _mm_loadu_ps(depth + i);
  const __m128 finite = _mm_cmplt_ps(abs4(z), _mm_set1_ps(kInf));
  __m128 pd = _mm_setzero_ps();
  if (m.edge_dropout) {
    const __m128 cap = _mm_set1_ps(1e3f);
    __m128 jump = _mm_setzero_ps();
    // min(cap, d) is std::min(d, cap) and max(diff, jump) std::max(jump, diff), NaN too.
    for (const float* n : {depth + i + 1, depth + i - 1, depth + i + m.W, depth + i - m.W})
      jump = _mm_max_ps(abs4(_mm_sub_ps(_mm_min_ps(cap, _mm_loadu_ps(n)), z)), jump);
    pd = _mm_and_ps(_mm_cmpgt_ps(jump, _mm_mul_ps(_mm_set1_ps(0.03f), z)), _mm_set1_ps(m.p_edge));
  }
  if (m.dark_dropout) {
    const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rgb + i));
    const __m128 lum = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(0.299f), channel4(c, 16)),
                                             _mm_mul_ps(_mm_set1_ps(0.587f), channel4(c, 8))),
                                  _mm_mul_ps(_mm_set1_ps(0.114f), channel4(c, 0)));
    const __m128 fifty = _mm_set1_ps(50.0f);
    const __m128 dark =
        _mm_mul_ps(_mm_set1_ps(m.p_dark), _mm_sub_ps(_mm_set1_ps(1.0f), _mm_div_ps(lum, fifty)));
    pd = select4(_mm_cmplt_ps(lum, fifty), _mm_max_ps(dark, pd), pd);
  }
  pd = _mm_and_ps(pd, finite);
  _mm_storeu_ps(drop + i, _mm_setzero_ps());
  if (const int any = _mm_movemask_ps(_mm_cmpgt_ps(pd, _mm_setzero_ps()))) {
    float p[4];
    _mm_storeu_ps(p, pd);
    for (int k = 0; k < 4; ++k)
      if (any >> k & 1) drop[i + k] = decide(m, i + k, p[k]);
  }
}

// finish() for pixels u .. u+3 of row v (i the first's index).
inline void finish4(const Model& m, const RowNoise& rn, int u, int v, size_t i, float* x, float* y,
                    float* zs, uint32_t* rgb, const float* drop) {
  __m128 z = _mm_loadu_ps(zs + i);
  const __m128 valid = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(z, _mm_set1_ps(m.min_range)),
                                             _mm_cmple_ps(z, _mm_set1_ps(m.max_range))),
                                  _mm_cmpeq_ps(_mm_loadu_ps(drop + i), _mm_setzero_ps()));
  __m128i* const rgb4 = reinterpret_cast<__m128i*>(rgb + i);
  __m128i colour = _mm_loadu_si128(rgb4);
  if (m.effects) {
    if (m.depth_noise)
      z = _mm_add_ps(z, _mm_mul_ps(_mm_mul_ps(_mm_loadu_ps(&rn.depth_k[u]), z), z));
    if (m.quantise) {
      const __m128 q = round_half_away4(_mm_div_ps(_mm_set1_ps(8 * m.fb), z));
      z = _mm_div_ps(_mm_set1_ps(m.fb), _mm_mul_ps(q, _mm_set1_ps(0.125f)));  // q / 8 exactly
    }
    if (m.colour_noise) {
      const __m128i r = clamp_u8_4(_mm_add_ps(channel4(colour, 16), _mm_loadu_ps(&rn.red[u])));
      const __m128i g = clamp_u8_4(_mm_add_ps(channel4(colour, 8), _mm_loadu_ps(&rn.green[u])));
      const __m128i b = clamp_u8_4(_mm_add_ps(channel4(colour, 0), _mm_loadu_ps(&rn.blue[u])));
      colour = _mm_or_si128(
          _mm_or_si128(_mm_set1_epi32(static_cast<int>(0xFF000000u)), _mm_slli_epi32(r, 16)),
          _mm_or_si128(_mm_slli_epi32(g, 8), b));
    }
  }
  z = _mm_mul_ps(round_half_away4(_mm_mul_ps(z, _mm_set1_ps(1000.0f))), _mm_set1_ps(0.001f));
  const float fu = static_cast<float>(u);  // u .. u+3 are exact in float (u < 4096)
  const __m128 us = _mm_add_ps(_mm_set1_ps(fu), _mm_set_ps(3, 2, 1, 0));
  const __m128 px =
      _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(us, _mm_set1_ps(m.cx)), z), _mm_set1_ps(m.inv_fx));
  const __m128 py =
      _mm_mul_ps(_mm_mul_ps(_mm_set1_ps(static_cast<float>(v) - m.cy), z), _mm_set1_ps(m.inv_fy));
  const __m128 nan = _mm_set1_ps(std::numeric_limits<float>::quiet_NaN());
  _mm_storeu_ps(zs + i, select4(valid, z, nan));
  _mm_storeu_ps(x + i, select4(valid, px, nan));
  _mm_storeu_ps(y + i, select4(valid, py, nan));
  const __m128i keep = _mm_castps_si128(valid);
  _mm_storeu_si128(
      rgb4, _mm_or_si128(_mm_and_si128(keep, colour),
                         _mm_andnot_si128(keep, _mm_set1_epi32(static_cast<int>(0xFF000000u)))));
}
#endif

}  // namespace

void apply_sensor(const Camera& cam, const SensorOptions& sensor, uint64_t seed, FrameBuffer& out,
                  bool vector) {
  Model m;
  m.W = out.width;
  m.H = out.height;
  m.effects = sensor.level > 0;
  m.depth_noise = m.effects && sensor.depth_noise;
  m.quantise = sensor.quantise;
  m.colour_noise = m.effects && sensor.colour_noise;
  m.edge_dropout = m.effects && sensor.edge_dropout;
  m.dark_dropout = m.effects && sensor.dark_dropout;
  m.level = static_cast<float>(sensor.level);
  m.fb = 580.0f * 0.075f;
  m.p_edge = std::min(1.0f, 0.5f * m.level);
  m.p_dark = std::min(1.0f, 0.7f * m.level);
  m.min_range = at_least(sensor.min_range);
  m.max_range = at_most(sensor.max_range);
  m.inv_fx = static_cast<float>(1.0 / cam.fx);
  m.inv_fy = static_cast<float>(1.0 / cam.fy);
  m.cx = static_cast<float>(cam.cx);
  m.cy = static_cast<float>(cam.cy);
  m.base = mix64(seed ^ 0xA0761D6478BD642Full);
#if !defined(__SSE2__)
  vector = false;
#endif
  const int W = m.W, H = m.H;
  float* const zs = out.z.data();  // the clean depth until a row is finished
  float* const xs = out.x.data();  // the dropout mask until a row is finished
  float* const ys = out.y.data();
  uint32_t* const rgb = out.rgb.data();
  const bool drops = m.edge_dropout || m.dark_dropout;

  // Dropout decisions need the clean depth of the neighbours: row v's are made before row
  // v - 1 is finished (which overwrites its depths), so each row is finished once the rows
  // next to it have their decisions.
  auto drop_row = [&](int v) {
    float* const drop = xs + static_cast<size_t>(v) * W;
    if (!drops) {
      std::fill(drop, drop + W, 0.0f);
      return;
    }
    const size_t row = static_cast<size_t>(v) * W;
    int u = 0;
#if defined(__SSE2__)
    if (vector && v > 0 && v + 1 < H) {
      drop[0] = dropped(m, zs, rgb, 0, v, row);
      for (u = 1; u + 4 < W; u += 4) dropped4(m, zs, rgb, row + u, xs);
    }
#endif
    for (; u < W; ++u) drop[u] = dropped(m, zs, rgb, u, v, row + u);
  };

  // The noise draws are per 4x4 block (depth) and per 2x2 block (colour), so each block's
  // draw is made once per block row, not once per pixel.
  RowNoise rn;
  rn.depth_k.assign(W + 4, 0.0f);
  rn.red.assign(W + 4, 0.0f);
  rn.green.assign(W + 4, 0.0f);
  rn.blue.assign(W + 4, 0.0f);
  auto finish_row = [&](int v) {
    if (m.depth_noise && v % 4 == 0)
      for (int b = 0; b * 4 < W; ++b) {
        const uint64_t block4 = static_cast<uint64_t>(v / 4) * 4096 + b;
        const float k =
            gauss4(mix64(m.base + block4 * 0x9E3779B97F4A7C15ull + 1)) * m.level * 1.425e-3f;
        std::fill(&rn.depth_k[b * 4], &rn.depth_k[b * 4 + 4], k);
      }
    if (m.colour_noise && v % 2 == 0) {
      const float sd = 4 * m.level;
      for (int b = 0; b * 2 < W; ++b) {
        const uint64_t block2 = static_cast<uint64_t>(v / 2) * 4096 + b;
        const uint64_t h2 = mix64(m.base + block2 * 0x9E3779B97F4A7C15ull + 2);
        rn.red[b * 2] = rn.red[b * 2 + 1] = sd * gauss2(h2);
        rn.green[b * 2] = rn.green[b * 2 + 1] = sd * gauss2(h2 >> 20);
        rn.blue[b * 2] = rn.blue[b * 2 + 1] = sd * gauss2(h2 >> 40);
      }
    }
    const size_t row = static_cast<size_t>(v) * W;
    int u = 0;
#if defined(__SSE2__)
    if (vector)
      for (; u + 4 <= W; u += 4) finish4(m, rn, u, v, row + u, xs, ys, zs, rgb, xs);
#endif
    for (; u < W; ++u) finish(m, rn, u, v, row + u, xs, ys, zs, rgb, xs);
  };

  for (int v = 0; v <= H; ++v) {
    if (v < H) drop_row(v);
    if (v > 0) finish_row(v - 1);
  }
}

}  // namespace onlooker::games::detail
