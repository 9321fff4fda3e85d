#include "texture/mipmap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pl {

namespace {

// The sRGB transfer functions, exact (IEC 61966-2-1), in double.
double linearFromSrgb(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double srgbFromLinear(double l) { return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055; }

TextureImage halve(const TextureImage& src, bool srgb, const std::array<double, 256>& toLinear) {
    TextureImage dst;
    dst.width = std::max(1, src.width / 2);
    dst.height = std::max(1, src.height / 2);
    dst.rgba8.resize(size_t(dst.width) * size_t(dst.height) * 4);
    for (int y = 0; y < dst.height; ++y)
        for (int x = 0; x < dst.width; ++x) {
            const int x0 = std::min(2 * x, src.width - 1), x1 = std::min(2 * x + 1, src.width - 1);
            const int y0 = std::min(2 * y, src.height - 1), y1 = std::min(2 * y + 1, src.height - 1);
            const uint8_t* t[4] = {src.texel(x0, y0), src.texel(x1, y0), src.texel(x0, y1), src.texel(x1, y1)};
            uint8_t* out = &dst.rgba8[(size_t(y) * size_t(dst.width) + size_t(x)) * 4];
            for (int c = 0; c < 4; ++c) {
                double sum = 0.0;
                const bool curve = srgb && c < 3;  // alpha is linear in an sRGB texture
                for (const uint8_t* texel : t) sum += curve ? toLinear[texel[c]] : texel[c] / 255.0;
                double mean = sum / 4.0;
                double code = (curve ? srgbFromLinear(mean) : mean) * 255.0;
                out[c] = uint8_t(std::clamp(std::lround(code), 0L, 255L));
            }
        }
    return dst;
}

}  // namespace

std::vector<TextureImage> buildMipChain(TextureImage level0, bool srgb) {
    std::array<double, 256> toLinear{};
    for (int i = 0; i < 256; ++i) toLinear[size_t(i)] = linearFromSrgb(i / 255.0);
    std::vector<TextureImage> levels;
    levels.push_back(std::move(level0));
    while (levels.back().width > 1 || levels.back().height > 1) levels.push_back(halve(levels.back(), srgb, toLinear));
    return levels;
}

}  // namespace pl
