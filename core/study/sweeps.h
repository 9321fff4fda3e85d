// Sweeps where a method degrades rather than fails (issue 5): the error against
// the one parameter that drives it, as a SweepResult the bench charts.
//   z-fighting   two parallel squares a gap g apart at distance d, 24-bit depth:
//                the fraction of pixels where the back one wins, against the near
//                plane n (log); tilted, so the onset is a slope rather than a step. Predicted onset: the n where the two depths are one
//                depth step apart (zFightingOnset, ≈ d²/(2^24·g)).
//   shininess    the sphere scene at α = 0 … 10^4 per fragment: the largest colour
//                error over the highlight's pixels against the exact reference in
//                double, and a count of NaN/Inf values in the picked highlight's trace.
//   gouraud      one big triangle, a highlight moved from a vertex to the centroid by
//                moving the light: per-vertex against per-fragment colour at the
//                highlight's pixel. Zero on the vertex (Gouraud shades there exactly),
//                then it grows: the highlight between vertices is what Gouraud misses.
// Small frames and bounded counts: all three together take well under a second.
#pragma once
#include <vector>

#include "scene/scene.h"
#include "study/study.h"

namespace pl::study {

// z_w(λ) = (f+n)/(2(f−n)) − f n/((f−n) λ) + ½ for a point at view depth λ (GL 4.6
// §13.8 with glDepthRange(0, 1)). Two surfaces at d and d + g differ by
// 2^bits · f n g / ((f − n) d (d + g)) steps; one step at
//   n* = f d (d+g) / (2^bits f g + d (d+g))  ≈ d² / (2^bits g)  for f ≫ n, g ≪ d.
// Below n* the two depths round to the same value and the depth test (LESS)
// keeps whichever was drawn first.
double windowDepth(double viewDepth, double zNear, double zFar);
double zFightingOnset(double distance, double gap, double zFar, int depthBits = 24);

// The z-fighting scene: eye at the origin looking down −z (view = world), 90° field
// of view, a red square at d + g drawn first, a green one at d drawn second (both
// tilted by a slope of 0.3 so that depth varies over the frame; d and g hold at
// the frame's centre), covering the frame, lit by one light at the eye.
Scene zFightingScene(double distance, double gap, double zNear, double zFar);
// Fraction of a 64×64 frame's pixels where the back (red) square shows.
Expected<double> backSurfaceFraction(double distance, double gap, double zNear, double zFar);

// The Gouraud scene: one triangle in the plane z = −1 facing the eye at the origin
// (90°, 64×64, so window x = 32 + 32·x), its vertices at the pixel centres
// A (8.5, 8.5), B (56.5, 8.5), C (8.5, 56.5); C_d 0.2, C_s 0.5, α 100, no ambient.
// The light, φ = 4π, sits at height 1 above the plane where its mirror image in the
// plane puts the highlight (n = h) at `highlight` (world x, y on the plane):
//   Y = (2 x, 2 y, 0),  so β = 1/(1 + x² + y²) and n·l = 1/√(1 + x² + y²) there.
Scene gouraudScene(double highlightX, double highlightY);
struct GouraudProbe {
    int pixelX = 0, pixelY = 0;  // the pixel whose centre is the highlight
    int perFragment[3]{}, perVertex[3]{};
    double error = 0;            // largest channel |per-vertex − per-fragment|, 1/255 steps
};
// The highlight k pixels along the diagonal from A towards the centroid (24.5, 24.5),
// k = 0 … 16, so it always sits on a pixel centre.
Expected<GouraudProbe> gouraudAtDiagonalStep(int k);

// The three sweeps, each with its predicted or limiting values in `notes`;
// `markers` hold vertical lines (the predicted z-fighting onset).
Expected<SweepResult> zFightingSweep();
Expected<SweepResult> shininessSweep(const StudyOptions& options);  // uses options.threads only
Expected<SweepResult> gouraudHighlightSweep();
Expected<std::vector<SweepResult>> runDegradationSweeps(const StudyOptions& options);

}  // namespace pl::study
