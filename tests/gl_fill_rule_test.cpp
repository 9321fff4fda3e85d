// llvmpipe's fill rule, established by experiment: a reference rasterizer
// written here from the rule REFERENCE.md states, held pixel for pixel to what
// OSMesa draws for the same triangles (through GlRawDrawer).
//
// The reference (llvmpipe's lp_setup_tri.c, restated):
//   snap    X = round_half_even((x − 0.5) · 256), Y likewise: 8 subpixel bits,
//           pixel centres (i + ½, j + ½) land on the integers (256·i, 256·j);
//   inside  every edge function E(p) = (x1−x0)(py−y0) − (y1−y0)(px−x0) of the
//           counter-clockwise triangle is > 0, in exact 64-bit integers;
//   ties    a centre with E = 0 is inside only on a LEFT edge or a BOTTOM
//           horizontal edge, in GL window coordinates (y up).
// Shapes borrowed from the conformance suites: piglit's triangle-rasterization
// (fixed triangles shifted by ±1/256 px, random triangles on the subpixel grid)
// and the Khronos CTS fill-rule test (a grid of rotated quads drawn with
// additive 0.5 grey: no pixel above 0.5 means no overlap, none at 0 inside
// means no hole).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl_raw_draw.h"

namespace pl {
namespace {

constexpr int kSubpixel = 256;  // 2^8: GL_SUBPIXEL_BITS = 8 on llvmpipe

GlRawDrawer* drawer() {
    static Expected<std::unique_ptr<GlRawDrawer>> d = GlRawDrawer::createHeadless();
    return d ? d->get() : nullptr;
}

#define REQUIRE_GL() \
    if (!drawer()) GTEST_SKIP() << "no GL context: " << GlRawDrawer::createHeadless().error().message()

using Triangle = std::array<glm::dvec2, 3>;  // window coordinates, y up

enum class TieRule { BottomLeft, TopLeft };

// Coverage of one triangle by the reference rule: 1 per covered pixel.
std::vector<uint8_t> referenceCoverage(const Triangle& t, int width, int height,
                                       TieRule rule = TieRule::BottomLeft) {
    // Snap to the subpixel grid relative to the centre of pixel (0, 0).
    std::array<std::array<int64_t, 2>, 3> v;
    for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 2; ++c) v[k][c] = int64_t(std::nearbyint((t[k][c] - 0.5) * kSubpixel));
    // Twice the signed area (eq. 14.8); zero after snapping draws nothing.
    const int64_t area = (v[1][0] - v[0][0]) * (v[2][1] - v[0][1]) - (v[2][0] - v[0][0]) * (v[1][1] - v[0][1]);
    std::vector<uint8_t> covered(size_t(width) * height, 0);
    if (area == 0) return covered;
    // Make it counter-clockwise, so the inside is left of every edge.
    if (area < 0) std::swap(v[1], v[2]);

    struct Edge { int64_t x0, y0, dx, dy; bool tieInside; };
    std::array<Edge, 3> edges;
    for (int k = 0; k < 3; ++k) {
        const auto& a = v[k];
        const auto& b = v[(k + 1) % 3];
        Edge e{a[0], a[1], b[0] - a[0], b[1] - a[1], false};
        // Walking a CCW triangle's edge with the inside on the left: a left
        // edge runs down (dy < 0); a bottom edge runs right (dy = 0, dx > 0),
        // a top edge left (dy = 0, dx < 0).
        const bool left = e.dy < 0;
        const bool bottom = e.dy == 0 && e.dx > 0;
        const bool top = e.dy == 0 && e.dx < 0;
        e.tieInside = left || (rule == TieRule::BottomLeft ? bottom : top);
        edges[k] = e;
    }
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const int64_t px = int64_t(i) * kSubpixel, py = int64_t(j) * kSubpixel;
            bool inside = true;
            for (const Edge& e : edges) {
                const int64_t E = e.dx * (py - e.y0) - e.dy * (px - e.x0);
                if (E < 0 || (E == 0 && !e.tieInside)) inside = false;
            }
            covered[size_t(j) * width + i] = inside ? 1 : 0;
        }
    return covered;
}

// The fragment count per pixel that OSMesa produces for the triangle.
std::vector<uint8_t> glCoverage(const Triangle& t, int width, int height) {
    RawTriangles tris;
    for (const glm::dvec2& p : t) tris.posClip.push_back(windowToClip(p.x, p.y, width, height));
    RawDrawOptions options;
    options.width = width;
    options.height = height;
    options.target = RawTarget::Rgba8;
    Expected<RawImage> image = drawer()->draw(tris, options);
    EXPECT_TRUE(image) << image.error().message();
    return image ? image->fragments : std::vector<uint8_t>();
}

// Points on the 1/256 grid are exact in float through windowToClip and the
// viewport transform for a power-of-two frame, so GL sees exactly `t`.
double onGrid(double x) { return std::nearbyint(x * kSubpixel) / kSubpixel; }

Triangle reversed(const Triangle& t) { return {t[0], t[2], t[1]}; }

int mismatchedPixels(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    if (a.size() != b.size()) return int(std::max(a.size(), b.size()));
    int n = 0;
    for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

// piglit style: four triangles whose edges run through pixel centres or
// corners, each shifted by {−1, 0, +1}/256 px in x and y, in both windings.
TEST(GlFillRule, FixedTrianglesShiftedBySubpixels) {
    REQUIRE_GL();
    const int size = 32;
    const Triangle base[4] = {
        {{{2.5, 2.5}, {20.5, 2.5}, {2.5, 20.5}}},     // bottom and left edges on centres, diagonal too
        {{{20.5, 2.5}, {20.5, 20.5}, {2.5, 20.5}}},   // right and top edges on centres
        {{{4.0, 4.0}, {28.0, 10.0}, {10.0, 28.0}}},   // vertices on pixel corners
        {{{1.5, 1.5}, {30.5, 5.5}, {3.5, 4.5}}},      // a sliver
    };
    int cases = 0, matched = 0;
    for (const Triangle& t : base)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                for (bool flip : {false, true}) {
                    Triangle s = t;
                    for (glm::dvec2& p : s) p += glm::dvec2(dx, dy) / double(kSubpixel);
                    if (flip) s = reversed(s);
                    const int bad = mismatchedPixels(glCoverage(s, size, size), referenceCoverage(s, size, size));
                    EXPECT_EQ(bad, 0) << "triangle (" << s[0].x << "," << s[0].y << ") (" << s[1].x << ","
                                      << s[1].y << ") (" << s[2].x << "," << s[2].y << ")";
                    ++cases;
                    matched += bad == 0;
                }
    EXPECT_EQ(cases, 72);  // 4 triangles × 9 shifts × 2 windings
    std::cout << "[ fill rule ] fixed: " << matched << "/" << cases << " match the bottom-left reference\n";
}

// Random triangles, both windings: vertices anywhere on the 1/256 grid (ties
// are rare), and vertices on pixel centres (ties on most edges — the cases
// that tell the tie rules apart).
TEST(GlFillRule, RandomTrianglesMatchBottomLeftRule) {
    REQUIRE_GL();
    const int size = 64;
    std::mt19937 rng(20261214);  // fixed seed: the same triangles every run
    std::uniform_int_distribution<int> subpixel(0, size * kSubpixel);
    std::uniform_int_distribution<int> pixel(0, size - 1);
    int cases = 0, matched = 0, matchedTopLeft = 0, centreCases = 0, centreMatchedTopLeft = 0;
    for (int n = 0; n < 240; ++n) {
        const bool onCentres = n >= 120;
        Triangle t;
        for (glm::dvec2& p : t)
            p = onCentres ? glm::dvec2(pixel(rng) + 0.5, pixel(rng) + 0.5)
                          : glm::dvec2(subpixel(rng), subpixel(rng)) / double(kSubpixel);
        for (bool flip : {false, true}) {
            const Triangle s = flip ? reversed(t) : t;
            const std::vector<uint8_t> gl = glCoverage(s, size, size);
            const int bad = mismatchedPixels(gl, referenceCoverage(s, size, size));
            EXPECT_EQ(bad, 0) << "triangle " << n << (flip ? " reversed" : "") << ": (" << s[0].x << "," << s[0].y
                              << ") (" << s[1].x << "," << s[1].y << ") (" << s[2].x << "," << s[2].y << ")";
            const bool topLeftOk = mismatchedPixels(gl, referenceCoverage(s, size, size, TieRule::TopLeft)) == 0;
            ++cases;
            matched += bad == 0;
            matchedTopLeft += topLeftOk;
            if (onCentres) {
                ++centreCases;
                centreMatchedTopLeft += topLeftOk;
            }
        }
    }
    EXPECT_EQ(matched, cases);
    // The experiment can tell the rules apart: on centre-aligned vertices a
    // top-left rule gets some triangles wrong.
    EXPECT_LT(centreMatchedTopLeft, centreCases);
    std::cout << "[ fill rule ] random: " << matched << "/" << cases << " match bottom-left, " << matchedTopLeft
              << "/" << cases << " would match top-left (" << centreMatchedTopLeft << "/" << centreCases
              << " of the centre-aligned ones)\n";
}

// CTS style: a 4×4 grid of quads, rotated, each quad two triangles sharing
// the grid's vertices, drawn with additive blending of 0.5 grey into an
// RGBA32F target. Shared edges must give every pixel exactly one fragment: no
// pixel above 0.5 (overlap), none inside the grid at 0 (hole) — and the
// coverage must be the reference's union.
TEST(GlFillRule, RotatedQuadGridHasNoOverlapAndNoHole) {
    REQUIRE_GL();
    const int size = 128;
    const int cells = 4;
    const double pi = 3.14159265358979323846;
    for (double degrees : {0.0, 10.0, 22.5, 33.0, 45.0, 71.0}) {
        const double angle = degrees * pi / 180.0;
        const glm::dvec2 centre(64.0, 64.0);
        const double half = 40.0;
        // Grid vertices rotated about the centre and put on the 1/256 grid,
        // once each, so neighbouring quads share them exactly.
        std::vector<glm::dvec2> grid;
        for (int j = 0; j <= cells; ++j)
            for (int i = 0; i <= cells; ++i) {
                const glm::dvec2 p(-half + 2.0 * half * i / cells, -half + 2.0 * half * j / cells);
                const glm::dvec2 r(p.x * std::cos(angle) - p.y * std::sin(angle),
                                   p.x * std::sin(angle) + p.y * std::cos(angle));
                grid.push_back({onGrid(centre.x + r.x), onGrid(centre.y + r.y)});
            }
        auto at = [&](int i, int j) { return grid[size_t(j) * (cells + 1) + i]; };

        RawTriangles tris;
        std::vector<uint8_t> reference(size_t(size) * size, 0);
        for (int j = 0; j < cells; ++j)
            for (int i = 0; i < cells; ++i) {
                const Triangle halves[2] = {{at(i, j), at(i + 1, j), at(i + 1, j + 1)},
                                            {at(i, j), at(i + 1, j + 1), at(i, j + 1)}};
                for (const Triangle& t : halves) {
                    for (const glm::dvec2& p : t) tris.posClip.push_back(windowToClip(p.x, p.y, size, size));
                    const std::vector<uint8_t> c = referenceCoverage(t, size, size);
                    for (size_t k = 0; k < c.size(); ++k) reference[k] += c[k];
                }
            }
        tris.color.assign(tris.posClip.size(), glm::vec4(0.5f, 0.5f, 0.5f, 0.5f));
        RawDrawOptions options;
        options.width = options.height = size;
        options.target = RawTarget::Rgba32F;
        options.additiveBlend = true;
        Expected<RawImage> image = drawer()->draw(tris, options);
        ASSERT_TRUE(image) << image.error().message();

        // The grid's outline: the rotated square through its four corners.
        const glm::dvec2 corners[4] = {at(0, 0), at(cells, 0), at(cells, cells), at(0, cells)};
        int overlaps = 0, holes = 0, mismatches = 0, inside = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const float grey = image->texel32f(x, y)[0];
                if (grey > 0.5f) ++overlaps;
                // Strictly inside (more than 1/1000 px from the outline).
                const glm::dvec2 c(x + 0.5, y + 0.5);
                bool strictlyInside = true;
                for (int k = 0; k < 4; ++k) {
                    const glm::dvec2 a = corners[k], b = corners[(k + 1) % 4];
                    const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
                    if (cross / glm::length(b - a) <= 1e-3) strictlyInside = false;
                }
                if (strictlyInside) {
                    ++inside;
                    if (grey != 0.5f) ++holes;
                }
                if (image->fragmentCount(x, y) != reference[size_t(y) * size + x]) ++mismatches;
                EXPECT_LE(reference[size_t(y) * size + x], 1);  // the reference itself has no overlap
            }
        EXPECT_GT(inside, 4000) << degrees << "°";
        EXPECT_EQ(overlaps, 0) << degrees << "°";
        EXPECT_EQ(holes, 0) << degrees << "°";
        EXPECT_EQ(mismatches, 0) << degrees << "°";
    }
}

}  // namespace
}  // namespace pl
