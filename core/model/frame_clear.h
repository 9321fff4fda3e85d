// glClear of one tile of the model's frame (colour, depth 2^24 − 1, no
// coverage; GL 4.6 §17.4.3), written by the tile's own job (model_engine.cpp's
// runRasterStage) while it is about to be drawn into: the frame's buffers come
// uninitialised, so this is the only write of a pixel no triangle reaches.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#ifdef __AVX2__
#include <immintrin.h>
#endif

#include "framebuffer_formats.h"
#include "model/tiles.h"
#include "trace/trace.h"

namespace pl {

// Clear `rect` of the frame to `clear` (rgba8), depth 2^24 − 1 and coverage 0,
// by ordinary stores, which leave the tile in the cache for the triangles about
// to read and write it.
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

// The same for a tile no triangle touches, by streaming stores (a row of a
// whole tile whose blocks are 32-byte aligned; any other row as clearTile):
// nothing reads the tile again in this frame, so its cache lines need not be
// fetched before they are written. pipelens_benchmarks, alternated on one
// binary, 1920×1080: model/gltf-Fox 2.42 and 2.75 ms → 2.02 and 2.00,
// TwoSidedPlane 3.98 and 4.18 → 3.49 and 3.61, BoxTextured 9.58 → 9.28 and 9.24.
// (Session 10 measured them slower, while the two threads' tiles still shared
// cache lines: trace.h's UninitialisedAllocator.) Only whole rows of whole
// lines stream: streaming each row's aligned middle and storing its ends
// ordinarily (a frame width not a multiple of 16) made the model slower than
// ordinary stores everywhere (bench --perf at 1366×768, alternated: Fox m/draw
// 0.87–0.94 → 1.35–1.47, MultiUVTest 0.97–1.05 → 1.19–1.20).
inline void clearUntouchedTile(Frame& frame, const PixelRect& rect, const std::array<uint8_t, 4>& clear) {
#ifdef __AVX2__
    uint32_t colour;
    std::memcpy(&colour, clear.data(), 4);
    const __m256i colourWords = _mm256_set1_epi32(int32_t(colour));
    const __m256i depthWords = _mm256_set1_epi32(int32_t(kDepth24Max));
    const __m256i zero = _mm256_setzero_si256();
    auto aligned = [](const void* p) { return reinterpret_cast<uintptr_t>(p) % 32 == 0; };
    bool streamed = false;
    for (int y = rect.yMin; y <= rect.yMax; ++y) {
        const size_t rowStart = size_t(y) * frame.width + rect.xMin;
        uint8_t* rgba = &frame.rgba8[rowStart * 4];
        uint32_t* depth = &frame.depth24[rowStart];
        uint8_t* coverage = &frame.coverage[rowStart];
        if (rect.xMax - rect.xMin + 1 != kTileSize || !aligned(rgba) || !aligned(depth) || !aligned(coverage)) {
            clearTile(frame, {rect.xMin, y, rect.xMax, y}, clear);
            continue;
        }
        for (int x = 0; x < kTileSize; x += 8) {
            _mm256_stream_si256(reinterpret_cast<__m256i*>(rgba + 4 * x), colourWords);
            _mm256_stream_si256(reinterpret_cast<__m256i*>(depth + x), depthWords);
        }
        for (int x = 0; x < kTileSize; x += 32) _mm256_stream_si256(reinterpret_cast<__m256i*>(coverage + x), zero);
        streamed = true;
    }
    // Streaming stores are weakly ordered: fenced before the job says it is done.
    if (streamed) _mm_sfence();
#else
    clearTile(frame, rect, clear);
#endif
}

}  // namespace pl
