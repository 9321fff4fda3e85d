// glClear of one tile of the model's frame (colour, depth 2^24 − 1, no
// coverage; GL 4.6 §17.4.3), written by the tile's own job (model_engine.cpp's
// runRasterStage) while it is about to be drawn into: the frame's buffers come
// uninitialised, so this is the only write of a pixel no triangle reaches.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "framebuffer_formats.h"
#include "model/tiles.h"
#include "trace/trace.h"

namespace pl {

// n copies of the 4-byte `value` from dst (4-byte aligned) with streaming stores:
// the cache lines are written whole without being read first, and are not kept
// in the cache. For memory nothing reads again in this frame (a tile no triangle
// touches): an ordinary store first reads each line it writes (1920×1080: 18 MB
// cleared a frame, about half the bytes of it reads nobody wanted). storeFence()
// orders the stores before anything later.
inline void streamFill32(uint8_t* dst, size_t n, uint32_t value) {
#if defined(__AVX__)
    if (n >= 8) {
        // An ordinary (unaligned) store for the first and the last 32 bytes, so
        // the streamed ones between start on a 32-byte boundary; they overlap
        // it with the same value.
        const __m256i v = _mm256_set1_epi32(int32_t(value));
        uint8_t* const end = dst + 4 * n;
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst), v);
        uint8_t* p = dst + (32 - (reinterpret_cast<uintptr_t>(dst) & 31));
        for (; p + 32 <= end; p += 32) _mm256_stream_si256(reinterpret_cast<__m256i*>(p), v);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(end - 32), v);
        return;
    }
#endif
    for (size_t i = 0; i < n; ++i) std::memcpy(dst + 4 * i, &value, 4);
}
inline void streamFill8(uint8_t* dst, size_t n, uint8_t value) {
#if defined(__AVX__)
    if (n >= 32) {  // as streamFill32
        const __m256i v = _mm256_set1_epi8(char(value));
        uint8_t* const end = dst + n;
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst), v);
        uint8_t* p = dst + (32 - (reinterpret_cast<uintptr_t>(dst) & 31));
        for (; p + 32 <= end; p += 32) _mm256_stream_si256(reinterpret_cast<__m256i*>(p), v);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(end - 32), v);
        return;
    }
#endif
    std::memset(dst, value, n);
}
inline void storeFence() {
#if defined(__AVX__)
    _mm_sfence();
#endif
}

// Clear `rect` of the frame to `clear` (rgba8), depth 2^24 − 1 and coverage 0.
// `untouched`: no triangle will draw in it, so the clear is the tile's final
// value and goes out by streaming stores; otherwise by ordinary ones, which leave
// the tile in the cache for the triangles about to read and write it.
inline void clearTile(Frame& frame, const PixelRect& rect, const std::array<uint8_t, 4>& clear, bool untouched) {
    const size_t tileWidth = size_t(rect.xMax - rect.xMin + 1);
    uint32_t clearCode;
    std::memcpy(&clearCode, clear.data(), 4);
    const uint8_t* firstRow = &frame.rgba8[(size_t(rect.yMin) * frame.width + rect.xMin) * 4];
    for (int y = rect.yMin; y <= rect.yMax; ++y) {
        const size_t rowStart = size_t(y) * frame.width + rect.xMin;
        uint8_t* row = &frame.rgba8[rowStart * 4];
        if (untouched) {
            streamFill32(row, tileWidth, clearCode);
            streamFill32(reinterpret_cast<uint8_t*>(&frame.depth24[rowStart]), tileWidth, kDepth24Max);
            streamFill8(&frame.coverage[rowStart], tileWidth, 0);
            continue;
        }
        // The first row pixel by pixel, the others copied from it whole.
        if (y == rect.yMin)
            for (size_t x = 0; x < tileWidth; ++x) std::memcpy(row + 4 * x, clear.data(), 4);
        else
            std::memcpy(row, firstRow, 4 * tileWidth);
        std::fill_n(&frame.depth24[rowStart], tileWidth, kDepth24Max);
        std::memset(&frame.coverage[rowStart], 0, tileWidth);
    }
    if (untouched) storeFence();
}

}  // namespace pl
