// Exact references for the speed/accuracy study, independent of the pipeline
// under test: they use only the scene's definition (camera, surface, material,
// lights) and double precision, never a matrix, a stage or a shader of pipelens.
//
// A pixel centre (i + ½, j + ½) in window coordinates (origin bottom-left, GL 4.6
// ch. 14) is seen along the ray  X(λ) = eye + λ·d  with
//     d = f + (x_ndc · tan(fovY/2) · aspect) · s + (y_ndc · tan(fovY/2)) · u,
//     x_ndc = 2(i + ½)/W − 1,  y_ndc = 2(j + ½)/H − 1,
// f, s, u the camera's forward, right and up unit vectors (f = (target − eye)/|…|,
// s = f × up/|…|, u = s × f). d·f = 1, so λ is the view depth −z_view of the hit;
// the hit is visible when zNear ≤ λ ≤ zFar.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "render_settings.h"
#include "scene/scene.h"

namespace pl::study {

struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction;  // d·f = 1: the ray parameter is the view depth
};

// The ray through the centre of pixel (i, j) of a width × height frame.
Ray pixelRay(const Camera& camera, int width, int height, int i, int j);

// A flat parallelogram with an affine texture coordinate: the surface of
// makePlane(size, 1, uvScale) placed by its mesh transform.
//   X(s, t) = corner + s·edgeS + t·edgeT,  uv(s, t) = uvCorner + s·uvEdgeS + t·uvEdgeT,  s, t ∈ [0, 1].
struct PlanePatch {
    glm::dvec3 corner{0.0}, edgeS{1.0, 0.0, 0.0}, edgeT{0.0, 0.0, 1.0};
    glm::dvec2 uvCorner{0.0}, uvEdgeS{1.0, 0.0}, uvEdgeT{0.0, 1.0};
};
// From a one-cell plane mesh: vertices 0 (s = t = 0), 1 (s = 1) and 2 (t = 1),
// taken through worldFromObject in double.
PlanePatch planePatchFromMesh(const Mesh& mesh);

struct PlaneHit {
    double depth;  // λ
    double s, t;
    glm::dvec2 uv;
};
// Ray–plane intersection by Cramer's rule on  s·edgeS + t·edgeT − λ·d = origin − corner.
// Empty when the ray is parallel to the plane or misses the parallelogram or
// the hit lies behind the eye.
std::optional<PlaneHit> intersectPlane(const Ray& ray, const PlanePatch& patch);

struct SphereHit {
    double depth;          // λ of the nearer root
    glm::dvec3 posWorld;   // X
    glm::dvec3 normal;     // (X − centre) / radius, exactly unit
};
// |origin + λ d − centre|² = r²: the nearer root with λ > 0.
std::optional<SphereHit> intersectSphere(const Ray& ray, const glm::dvec3& centre, double radius);

// The shading equation of DESIGN.md in double at a point with unit normal n,
// seen from `eye`, albedo C_d (white vertex colour, no checker):
//   L_o = A + Σ β (C_d ρ/π (n·l) + C_s cos^k (n·l)),  β = φ / (4π |Y − X|²),
// both terms 0 where n·l ≤ 0 or n·v ≤ 0; cos and k by BRDF (Phong r·v, α;
// Blinn-Phong n·h, 4α; the notes' h·v, 4α; Lambert none). Unclamped.
glm::dvec3 shadeExact(const Scene& scene, const Material& material, Brdf brdf, const glm::dvec3& X,
                      const glm::dvec3& n);

// Whole-frame references (row 0 at the bottom, as Frame).
struct ReferenceImage {
    int width = 0, height = 0;
    std::vector<uint8_t> covered;    // 1 where the pixel's ray hits the surface within [zNear, zFar]
    std::vector<glm::dvec3> value;   // plane: (u, v, 0); sphere: L_o (unclamped)
    bool coveredAt(int x, int y) const { return covered[size_t(y) * width + x] != 0; }
    const glm::dvec3& at(int x, int y) const { return value[size_t(y) * width + x]; }
};
// scene.meshes[0] must be a one-cell plane (makePlane(size, 1, uvScale)).
ReferenceImage planeUvReference(const Scene& scene, int width, int height);
// scene.meshes[0] must be a UV sphere; its centre and radius are taken from the
// mesh (centre = worldFromObject · 0, radius = distance to vertex 0, the pole).
ReferenceImage sphereColourReference(const Scene& scene, Brdf brdf, int width, int height);

}  // namespace pl::study
