// The mip chain (GL 4.6 §8.14.3): level l is max(1, ⌊w/2^l⌋) × max(1, ⌊h/2^l⌋),
// down to 1×1, built once by the program and used by both engines as it is.
// Each texel of level l+1 is the box-filtered mean of the 2×2 texels of level l
// it covers (clamped at an odd edge), averaged in linear light when the texture
// is sRGB (decoded and re-encoded with the exact sRGB curves), then rounded to
// the nearest 8-bit code. Any filter would do for agreement, since both engines
// read the same bytes; this one is the one GL's glGenerateMipmap suggests.
#pragma once
#include <vector>

#include "texture/texture.h"

namespace pl {

std::vector<TextureImage> buildMipChain(TextureImage level0, bool srgb);

}  // namespace pl
