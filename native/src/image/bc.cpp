#include "image/bc.h"

#include "image/etc.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace valo {

namespace {

int expand5(int v) { return (v << 3) | (v >> 2); }
int expand6(int v) { return (v << 2) | (v >> 4); }
// Math.round's rounding of halves upwards (the two agree for every value these see), so both cores pick the same endpoints.
double jsRound(double x) { return std::floor(x + 0.5); }

// For each 8-bit value, the endpoint pair (hi << 8 | lo) whose one-third point comes nearest.
std::array<std::uint16_t, 256> flatTable(int bits) {
  const int n = 1 << bits;
  std::array<std::uint16_t, 256> t{};
  for (int v = 0; v < 256; ++v) {
    double best = std::numeric_limits<double>::infinity();
    for (int hi = 0; hi < n; ++hi)
      for (int lo = 0; lo < n; ++lo) {
        const int eh = bits == 5 ? expand5(hi) : expand6(hi);
        const int el = bits == 5 ? expand5(lo) : expand6(lo);
        const double e = std::abs((2.0 * eh + el) / 3 - v) + std::abs(eh - el) * 0.03;
        if (e < best) {
          best = e;
          t[v] = static_cast<std::uint16_t>((hi << 8) | lo);
        }
      }
  }
  return t;
}

int pack565(double r, double g, double b) {
  auto q = [](double v, int m) { return static_cast<int>(std::max(0.0, std::min(static_cast<double>(m), jsRound((v * m) / 255)))); };
  return (q(r, 31) << 11) | (q(g, 63) << 5) | q(b, 31);
}

constexpr double W0[4] = {1, 0, 2.0 / 3, 1.0 / 3};

/** One block's texels and the encoder's scratch, as the module-level arrays of bc.ts. */
struct Block {
  double px[64];
  std::uint8_t idx[16];

  double assign(int c0, int c1) {
    const double r0 = expand5(c0 >> 11), g0 = expand6((c0 >> 5) & 63), b0 = expand5(c0 & 31);
    const double r1 = expand5(c1 >> 11), g1 = expand6((c1 >> 5) & 63), b1 = expand5(c1 & 31);
    const double pal[12] = {r0, g0, b0, r1, g1, b1, (2 * r0 + r1) / 3, (2 * g0 + g1) / 3, (2 * b0 + b1) / 3, (r0 + 2 * r1) / 3, (g0 + 2 * g1) / 3, (b0 + 2 * b1) / 3};
    double total = 0;
    for (int i = 0; i < 16; ++i) {
      const double r = px[i * 4], g = px[i * 4 + 1], b = px[i * 4 + 2];
      double best = std::numeric_limits<double>::infinity();
      int which = 0;
      for (int k = 0; k < 4; ++k) {
        const double dr = r - pal[k * 3], dg = g - pal[k * 3 + 1], db = b - pal[k * 3 + 2];
        const double e = dr * dr + dg * dg + db * db;
        if (e < best) {
          best = e;
          which = k;
        }
      }
      idx[i] = static_cast<std::uint8_t>(which);
      total += best;
    }
    return total;
  }

  bool refine(int& c0, int& c1) const {
    double aa = 0, ab = 0, bb = 0, ar = 0, ag = 0, abl = 0, br = 0, bg = 0, bbl = 0;
    for (int i = 0; i < 16; ++i) {
      const double w = W0[idx[i]], v = 1 - w;
      aa += w * w; ab += w * v; bb += v * v;
      const double r = px[i * 4], g = px[i * 4 + 1], b = px[i * 4 + 2];
      ar += w * r; ag += w * g; abl += w * b;
      br += v * r; bg += v * g; bbl += v * b;
    }
    const double det = aa * bb - ab * ab;
    if (std::abs(det) < 1e-9) return false;
    const double f = 1 / det;
    c0 = pack565((ar * bb - br * ab) * f, (ag * bb - bg * ab) * f, (abl * bb - bbl * ab) * f);
    c1 = pack565((br * aa - ar * ab) * f, (bg * aa - ag * ab) * f, (bbl * aa - abl * ab) * f);
    return true;
  }

  void colour(std::uint8_t* out) {
    static const auto flat5 = flatTable(5);
    static const auto flat6 = flatTable(6);
    double mr = 0, mg = 0, mb = 0;
    double minR = 255, minG = 255, minB = 255, maxR = 0, maxG = 0, maxB = 0;
    for (int i = 0; i < 16; ++i) {
      const double r = px[i * 4], g = px[i * 4 + 1], b = px[i * 4 + 2];
      mr += r; mg += g; mb += b;
      minR = std::min(minR, r); maxR = std::max(maxR, r);
      minG = std::min(minG, g); maxG = std::max(maxG, g);
      minB = std::min(minB, b); maxB = std::max(maxB, b);
    }
    int c0, c1;
    if (minR == maxR && minG == maxG && minB == maxB) {
      const int r = flat5[static_cast<int>(maxR)], g = flat6[static_cast<int>(maxG)], b = flat5[static_cast<int>(maxB)];
      c0 = ((r >> 8) << 11) | ((g >> 8) << 5) | (b >> 8);
      c1 = ((r & 255) << 11) | ((g & 255) << 5) | (b & 255);
      assign(c0, c1);
    } else {
      mr /= 16; mg /= 16; mb /= 16;
      double crr = 0, crg = 0, crb = 0, cgg = 0, cgb = 0, cbb = 0;
      for (int i = 0; i < 16; ++i) {
        const double r = px[i * 4] - mr, g = px[i * 4 + 1] - mg, b = px[i * 4 + 2] - mb;
        crr += r * r; crg += r * g; crb += r * b; cgg += g * g; cgb += g * b; cbb += b * b;
      }
      // From the bounding box's diagonal, or, where the covariance maps that to nothing (a
      // red and green checker), from the channel that varies most.
      double ax = maxR - minR, ay = maxG - minG, az = maxB - minB;
      for (int k = 0; k < 6; ++k) {
        const double x = crr * ax + crg * ay + crb * az;
        const double y = crg * ax + cgg * ay + cgb * az;
        const double z = crb * ax + cgb * ay + cbb * az;
        const double m = std::max({std::abs(x), std::abs(y), std::abs(z)});
        if (m < 1e-12) {
          if (k > 0) break;
          ax = crr >= cgg && crr >= cbb ? 1 : 0;
          ay = ax == 0 && cgg >= cbb ? 1 : 0;
          az = ax == 0 && ay == 0 ? 1 : 0;
          continue;
        }
        ax = x / m; ay = y / m; az = z / m;
      }
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      int iLo = 0, iHi = 0;
      for (int i = 0; i < 16; ++i) {
        const double d = px[i * 4] * ax + px[i * 4 + 1] * ay + px[i * 4 + 2] * az;
        if (d < lo) { lo = d; iLo = i; }
        if (d > hi) { hi = d; iHi = i; }
      }
      c0 = pack565(px[iHi * 4], px[iHi * 4 + 1], px[iHi * 4 + 2]);
      c1 = pack565(px[iLo * 4], px[iLo * 4 + 1], px[iLo * 4 + 2]);
      double err = assign(c0, c1);
      std::uint8_t best[16];
      std::copy(idx, idx + 16, best);
      for (int pass = 0; pass < 2 && err > 0; ++pass) {
        int n0, n1;
        if (!refine(n0, n1) || (n0 == c0 && n1 == c1)) break;
        const double e = assign(n0, n1);
        if (e >= err) break;
        c0 = n0;
        c1 = n1;
        err = e;
        std::copy(idx, idx + 16, best);
      }
      std::copy(best, best + 16, idx);
    }
    if (c0 < c1) {
      std::swap(c0, c1);
      for (auto& i : idx) i ^= 1;
    } else if (c0 == c1) {
      std::fill(idx, idx + 16, 0);  // equal endpoints select three-colour mode, where index 3 is black
    }
    std::uint32_t bits = 0;
    for (int i = 15; i >= 0; --i) bits = (bits << 2) | idx[i];
    out[0] = c0 & 255; out[1] = static_cast<std::uint8_t>(c0 >> 8);
    out[2] = c1 & 255; out[3] = static_cast<std::uint8_t>(c1 >> 8);
    for (int k = 0; k < 4; ++k) out[4 + k] = static_cast<std::uint8_t>(bits >> (8 * k));
  }

  void alpha(std::uint8_t* out) const {
    double a0 = 0, a1 = 255;
    for (int i = 0; i < 16; ++i) {
      a0 = std::max(a0, px[i * 4 + 3]);
      a1 = std::min(a1, px[i * 4 + 3]);
    }
    out[0] = static_cast<std::uint8_t>(a0);
    out[1] = static_cast<std::uint8_t>(a1);
    std::uint64_t bits = 0;
    for (int i = 0; i < 16; ++i) {
      std::uint64_t k = 0;
      if (a0 > a1) {
        const int t = static_cast<int>(jsRound(((a0 - px[i * 4 + 3]) * 7) / (a0 - a1)));
        k = t == 0 ? 0 : t == 7 ? 1 : static_cast<std::uint64_t>(t + 1);
      }
      bits |= k << (3 * i);
    }
    for (int k = 0; k < 6; ++k) out[2 + k] = static_cast<std::uint8_t>(bits >> (8 * k));
  }
};

}  // namespace

std::size_t blockByteLength(int width, int height, BlockFormat format) {
  return static_cast<std::size_t>((width + 3) / 4) * ((height + 3) / 4) * (format == BlockFormat::Bc3 ? 16 : 8);
}

BlockFormat blockFormatFor(const std::uint8_t* rgba, int width, int height) {
  const std::size_t n = static_cast<std::size_t>(width) * height * 4;
  for (std::size_t i = 3; i < n; i += 4)
    if (rgba[i] != 255) return BlockFormat::Bc3;
  return BlockFormat::Bc1;
}

std::vector<std::uint8_t> encodeBlocks(const std::uint8_t* rgba, int width, int height, BlockFormat format) {
  const int bw = (width + 3) / 4, bh = (height + 3) / 4;
  const std::size_t size = format == BlockFormat::Bc3 ? 16 : 8;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(bw) * bh * size);
  if (format == BlockFormat::Etc2) {
    encodeEtcRows(rgba, width, height, out.data(), 0, bh);
    return out;
  }
  Block block;
  for (int by = 0; by < bh; ++by)
    for (int bx = 0; bx < bw; ++bx) {
      // Edge texels repeat where the image ends.
      for (int y = 0; y < 4; ++y) {
        const int sy = std::min(by * 4 + y, height - 1);
        for (int x = 0; x < 4; ++x) {
          const int sx = std::min(bx * 4 + x, width - 1);
          const std::uint8_t* s = rgba + (static_cast<std::size_t>(sy) * width + sx) * 4;
          for (int c = 0; c < 4; ++c) block.px[(y * 4 + x) * 4 + c] = s[c];
        }
      }
      std::uint8_t* o = out.data() + (static_cast<std::size_t>(by) * bw + bx) * size;
      if (format == BlockFormat::Bc3) {
        block.alpha(o);
        block.colour(o + 8);
      } else {
        block.colour(o);
      }
    }
  return out;
}

}  // namespace valo
