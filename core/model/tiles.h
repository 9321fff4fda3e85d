// The frame's 64×64 tiles, shared by the engine (model_engine.cpp) and shader
// draws (shader_draw.cpp). Stages 4–7 run tile by tile, one tile per job;
// each tile sees its triangles in submission order, so every pixel's depth
// test runs in GL's order whatever the thread count (as llvmpipe does with its
// 64×64 tiles).
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "model/stage4_raster.h"

namespace pl {

constexpr int kTileSize = 64;

// The tile job `job` of `count` runs: even jobs walk the lower half of the
// frame's tiles, odd jobs the upper half, so two threads taking jobs in turn
// work far apart. Neighbouring tiles' rows can share a cache line (a frame
// width that is not a multiple of 16), and two cores writing one line at once
// pass it back and forth; a tile's result never depends on when it runs.
inline int tileOfJob(int job, int count) {
    const int lowerHalf = (count + 1) / 2;
    return job % 2 == 0 ? job / 2 : lowerHalf + job / 2;
}

// A kept triangle's pixel bounds (inclusive; frame sides are at most 8192),
// apart from its record: binning reads 8 bytes a triangle, in order, instead of
// the first cache line of each record (profile, 1M triangles: 87% of the
// binning loop waited on those reads).
struct PixelBounds {
    uint16_t xMin, yMin, xMax, yMax;
};
inline PixelBounds pixelBoundsOf(const TriangleSetup& s) {
    return {uint16_t(s.xMin), uint16_t(s.yMin), uint16_t(s.xMax), uint16_t(s.yMax)};
}

struct TileGrid {
    int width, height, tilesX, tilesY;
    TileGrid(int w, int h) : width(w), height(h), tilesX((w + kTileSize - 1) / kTileSize), tilesY((h + kTileSize - 1) / kTileSize) {}
    int count() const { return tilesX * tilesY; }
    // Tile `tile`'s pixels (tiles in rows, bottom to top), clipped to the frame.
    PixelRect rect(int tile) const {
        const int tx = tile % tilesX, ty = tile / tilesX;
        return {tx * kTileSize, ty * kTileSize, std::min(width, (tx + 1) * kTileSize) - 1,
                std::min(height, (ty + 1) * kTileSize) - 1};
    }
};

// For each tile, the triangles (indices into `bounds`) whose bounds touch it, in
// order, into `bins`: emptied first, their capacity kept (the model engine keeps
// its bins from frame to frame, FrameScratch in model_engine.cpp).
inline void binByTile(const std::vector<PixelBounds>& bounds, const TileGrid& grid,
                      std::vector<std::vector<uint32_t>>& bins) {
    bins.resize(size_t(grid.count()));
    for (std::vector<uint32_t>& bin : bins) bin.clear();
    for (uint32_t i = 0; i < bounds.size(); ++i) {
        const PixelBounds& s = bounds[i];
        for (int ty = s.yMin / kTileSize; ty <= s.yMax / kTileSize; ++ty)
            for (int tx = s.xMin / kTileSize; tx <= s.xMax / kTileSize; ++tx)
                bins[size_t(ty) * grid.tilesX + tx].push_back(i);
    }
}
inline std::vector<std::vector<uint32_t>> binByTile(const std::vector<PixelBounds>& bounds, const TileGrid& grid) {
    std::vector<std::vector<uint32_t>> bins;
    binByTile(bounds, grid, bins);
    return bins;
}

}  // namespace pl
