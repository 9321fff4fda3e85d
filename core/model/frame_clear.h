// glClear of one tile of the model's frame (colour, depth 2^24 − 1, no
// coverage; GL 4.6 §17.4.3), written by the tile's own job (model_engine.cpp's
// runRasterStage) while it is about to be drawn into: the frame's buffers come
// uninitialised, so this is the only write of a pixel no triangle reaches.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#include "framebuffer_formats.h"
#include "model/tiles.h"
#include "trace/trace.h"

namespace pl {

// Clear `rect` of the frame to `clear` (rgba8), depth 2^24 − 1 and coverage 0,
// by ordinary stores, which leave the tile in the cache for the triangles about
// to read and write it. Streaming stores for the tiles no triangle touches were
// tried and measured slower on this project's 2-core machine (pipelens_benchmarks
// model/gltf-Fox/1920x1080, mostly untouched tiles, alternated: 5.1–5.2 ms
// streamed against 4.6–4.7 ms, TwoSidedPlane 6.5–6.8 against 5.7–5.9).
inline void clearTile(Frame& frame, const PixelRect& rect, const std::array<uint8_t, 4>& clear) {
    const size_t tileWidth = size_t(rect.xMax - rect.xMin + 1);
    const uint8_t* firstRow = &frame.rgba8[(size_t(rect.yMin) * frame.width + rect.xMin) * 4];
    for (int y = rect.yMin; y <= rect.yMax; ++y) {
        const size_t rowStart = size_t(y) * frame.width + rect.xMin;
        uint8_t* row = &frame.rgba8[rowStart * 4];
        // The first row pixel by pixel, the others copied from it whole.
        if (y == rect.yMin)
            for (size_t x = 0; x < tileWidth; ++x) std::memcpy(row + 4 * x, clear.data(), 4);
        else
            std::memcpy(row, firstRow, 4 * tileWidth);
        std::fill_n(&frame.depth24[rowStart], tileWidth, kDepth24Max);
        std::memset(&frame.coverage[rowStart], 0, tileWidth);
    }
}

}  // namespace pl
