#include "image/etc.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace valo {

namespace {

constexpr int kOffsets[8][4] = {
    {2, 8, -2, -8}, {5, 17, -5, -17}, {9, 29, -9, -29}, {13, 42, -13, -42},
    {18, 60, -18, -60}, {24, 80, -24, -80}, {33, 106, -33, -106}, {47, 183, -47, -183},
};

// flip 0: left (x < 2) and right columns; flip 1: top (y < 2) and bottom rows. Texels are
// numbered column-major (x * 4 + y), as ETC numbers them.
constexpr int kHalves[2][2][8] = {
    {{0, 1, 2, 3, 4, 5, 6, 7}, {8, 9, 10, 11, 12, 13, 14, 15}},
    {{0, 1, 4, 5, 8, 9, 12, 13}, {2, 3, 6, 7, 10, 11, 14, 15}},
};

int expand4(int v) { return (v << 4) | v; }
int expand5(int v) { return (v << 3) | (v >> 2); }
// Math.round's rounding of halves upwards, as in the TS core, so both cores pick the same bases.
int quantise(double v, int max) { return static_cast<int>(std::max(0.0, std::min(static_cast<double>(max), std::floor((v * max) / 255 + 0.5)))); }

struct Block {
  int px[48];
  std::uint8_t modifier[16];
  int fittedTable = 0;

  /** Squared error of one half with base (r, g, b) and its best table; the texels' offsets go to `out`. */
  double fitHalf(const int* half, int r, int g, int b, std::uint8_t* out) {
    // Where base + offset stays in 0..255 on every channel the error is exactly
    // sum d^2 + 2 o sum d + 3 o^2; only offsets that clamp need each channel.
    const int lo = std::min({r, g, b}), hi = std::max({r, g, b});
    double bestError = std::numeric_limits<double>::infinity();
    int bestTable = 0;
    for (int t = 0; t < 8; ++t) {
      double total = 0;
      for (int i = 0; i < 8; ++i) {
        const int p = half[i];
        const int dr = r - px[p * 3], dg = g - px[p * 3 + 1], db = b - px[p * 3 + 2];
        const int sum = dr + dg + db, squares = dr * dr + dg * dg + db * db;
        int e = std::numeric_limits<int>::max(), which = 0;
        for (int m = 0; m < 4; ++m) {
          const int o = kOffsets[t][m];
          int err;
          if (lo + o >= 0 && hi + o <= 255) {
            err = squares + 2 * o * sum + 3 * o * o;
          } else {
            const int er = std::min(255, std::max(0, r + o)) - px[p * 3];
            const int eg = std::min(255, std::max(0, g + o)) - px[p * 3 + 1];
            const int eb = std::min(255, std::max(0, b + o)) - px[p * 3 + 2];
            err = er * er + eg * eg + eb * eb;
          }
          if (err < e) {
            e = err;
            which = m;
          }
        }
        modifier[p] = static_cast<std::uint8_t>(which);
        total += e;
        if (total >= bestError) break;
      }
      if (total < bestError) {
        bestError = total;
        bestTable = t;
        for (int i = 0; i < 8; ++i) out[half[i]] = modifier[half[i]];
      }
    }
    fittedTable = bestTable;
    return bestError;
  }

  void encode(std::uint8_t* out) {
    double bestError = std::numeric_limits<double>::infinity();
    std::uint8_t header[4] = {0, 0, 0, 0};
    std::uint8_t best[16] = {}, trial[16] = {};
    for (int flip = 0; flip < 2; ++flip) {
      double mean[6] = {0, 0, 0, 0, 0, 0};
      for (int h = 0; h < 2; ++h)
        for (int i = 0; i < 8; ++i)
          for (int c = 0; c < 3; ++c) mean[h * 3 + c] += px[kHalves[flip][h][i] * 3 + c] / 8.0;
      // Differential (5-bit bases, the second within -4..3 of the first) where the halves
      // are that close; individual (4-bit bases) always.
      for (int diff = 1; diff >= 0; --diff) {
        const int max = diff ? 31 : 15;
        int base[6];
        for (int c = 0; c < 6; ++c) base[c] = quantise(mean[c], max);
        if (diff) {
          bool fits = true;
          for (int c = 0; c < 3; ++c) {
            const int d = base[3 + c] - base[c];
            if (d < -4 || d > 3) fits = false;
          }
          if (!fits) continue;
        }
        auto x = diff ? expand5 : expand4;
        const double e0 = fitHalf(kHalves[flip][0], x(base[0]), x(base[1]), x(base[2]), trial);
        const int t0 = fittedTable;
        const double e1 = fitHalf(kHalves[flip][1], x(base[3]), x(base[4]), x(base[5]), trial);
        const int t1 = fittedTable;
        if (e0 + e1 < bestError) {
          bestError = e0 + e1;
          for (int c = 0; c < 3; ++c) header[c] = static_cast<std::uint8_t>(diff ? (base[c] << 3) | ((base[3 + c] - base[c]) & 7) : (base[c] << 4) | base[3 + c]);
          header[3] = static_cast<std::uint8_t>((t0 << 5) | (t1 << 2) | (diff << 1) | flip);
          std::copy(trial, trial + 16, best);
        }
      }
    }
    std::copy(header, header + 4, out);
    int msb = 0, lsb = 0;
    for (int p = 0; p < 16; ++p) {
      msb |= (best[p] >> 1) << p;
      lsb |= (best[p] & 1) << p;
    }
    out[4] = static_cast<std::uint8_t>(msb >> 8);
    out[5] = static_cast<std::uint8_t>(msb & 255);
    out[6] = static_cast<std::uint8_t>(lsb >> 8);
    out[7] = static_cast<std::uint8_t>(lsb & 255);
  }
};

}  // namespace

void encodeEtcRows(const std::uint8_t* rgba, int width, int height, std::uint8_t* out, int from, int to) {
  const int bw = (width + 3) / 4;
  Block block;
  for (int by = from; by < to; ++by)
    for (int bx = 0; bx < bw; ++bx) {
      for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 4; ++y) {
          const int sx = std::min(bx * 4 + x, width - 1), sy = std::min(by * 4 + y, height - 1);
          const std::uint8_t* s = rgba + (static_cast<std::size_t>(sy) * width + sx) * 4;
          for (int c = 0; c < 3; ++c) block.px[(x * 4 + y) * 3 + c] = s[c];
        }
      block.encode(out + (static_cast<std::size_t>(by) * bw + bx) * 8);
    }
}

}  // namespace valo
