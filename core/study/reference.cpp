#include "study/reference.h"

#include <algorithm>
#include <cmath>

namespace pl::study {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

Ray pixelRay(const Camera& camera, int width, int height, int i, int j) {
    glm::dvec3 eye(camera.eyeWorld), target(camera.targetWorld), up(camera.upWorld);
    // The camera's frame: forward, right, up (the GL view space's −z, +x, +y).
    glm::dvec3 f = glm::normalize(target - eye);
    glm::dvec3 s = glm::normalize(glm::cross(f, up));
    glm::dvec3 u = glm::cross(s, f);
    // The pixel centre in NDC, then on the image plane at distance 1.
    double xNdc = 2.0 * (i + 0.5) / width - 1.0;
    double yNdc = 2.0 * (j + 0.5) / height - 1.0;
    double halfHeight = std::tan(0.5 * double(camera.fovYRadians));
    double aspect = double(width) / double(height);
    return Ray{eye, f + (xNdc * halfHeight * aspect) * s + (yNdc * halfHeight) * u};
}

PlanePatch planePatchFromMesh(const Mesh& mesh) {
    glm::dmat4 worldFromObject(mesh.worldFromObject);
    auto world = [&](int k) { return glm::dvec3(worldFromObject * glm::dvec4(glm::dvec3(mesh.posObject[k]), 1.0)); };
    // makePlane(size, 1): vertex 0 = (s, t) = (0, 0), 1 = (1, 0), 2 = (0, 1) (the row above).
    const int side = 2;
    PlanePatch p;
    p.corner = world(0);
    p.edgeS = world(1) - p.corner;
    p.edgeT = world(side) - p.corner;
    p.uvCorner = glm::dvec2(mesh.uv[0]);
    p.uvEdgeS = glm::dvec2(mesh.uv[1]) - p.uvCorner;
    p.uvEdgeT = glm::dvec2(mesh.uv[side]) - p.uvCorner;
    return p;
}

std::optional<PlaneHit> intersectPlane(const Ray& ray, const PlanePatch& p) {
    // Columns a = edgeS, b = edgeT, c = −d; right-hand side r = origin − corner.
    glm::dvec3 a = p.edgeS, b = p.edgeT, c = -ray.direction, r = ray.origin - p.corner;
    double det = glm::dot(a, glm::cross(b, c));
    if (det == 0.0 || !std::isfinite(det)) return std::nullopt;
    double s = glm::dot(r, glm::cross(b, c)) / det;
    double t = glm::dot(a, glm::cross(r, c)) / det;
    double lambda = glm::dot(a, glm::cross(b, r)) / det;
    if (!(lambda > 0.0) || s < 0.0 || s > 1.0 || t < 0.0 || t > 1.0) return std::nullopt;
    return PlaneHit{lambda, s, t, p.uvCorner + s * p.uvEdgeS + t * p.uvEdgeT};
}

std::optional<SphereHit> intersectSphere(const Ray& ray, const glm::dvec3& centre, double radius) {
    // |o + λd − C|² = r²  ⇔  (d·d) λ² + 2 (d·m) λ + (m·m − r²) = 0,  m = o − C.
    glm::dvec3 m = ray.origin - centre;
    double A = glm::dot(ray.direction, ray.direction);
    double B = glm::dot(ray.direction, m);
    double C = glm::dot(m, m) - radius * radius;
    double disc = B * B - A * C;
    if (!(disc >= 0.0)) return std::nullopt;
    // The nearer root without cancellation: q = −(B + sign(B)·√disc), λ = C/q or q/A.
    double q = -(B + std::copysign(std::sqrt(disc), B));
    double l0 = q / A, l1 = q != 0.0 ? C / q : l0;
    double lambda = std::min(l0, l1) > 0.0 ? std::min(l0, l1) : std::max(l0, l1);
    if (!(lambda > 0.0)) return std::nullopt;
    glm::dvec3 X = ray.origin + lambda * ray.direction;
    return SphereHit{lambda, X, (X - centre) / radius};
}

glm::dvec3 shadeExact(const Scene& scene, const Material& material, Brdf brdf, const glm::dvec3& X,
                      const glm::dvec3& n) {
    glm::dvec3 radiance(scene.ambient);
    glm::dvec3 v = glm::normalize(glm::dvec3(scene.camera.eyeWorld) - X);
    for (const Light& light : scene.lights) {
        glm::dvec3 toLight = glm::dvec3(light.positionWorld) - X;
        double distance2 = glm::dot(toLight, toLight);
        glm::dvec3 l = toLight / std::sqrt(distance2);
        double nDotL = glm::dot(n, l), nDotV = glm::dot(n, v);
        if (!(nDotL > 0.0 && nDotV > 0.0)) continue;
        glm::dvec3 phi = glm::dvec3(light.color) * double(light.intensity);
        glm::dvec3 beta = phi / (4.0 * kPi * distance2);
        double cosine = 0.0, k = 4.0 * double(material.alpha);
        glm::dvec3 h = glm::normalize(l + v);
        switch (brdf) {
            case Brdf::Phong: cosine = glm::dot(2.0 * nDotL * n - l, v); k = double(material.alpha); break;
            case Brdf::BlinnPhong: cosine = glm::dot(n, h); break;
            case Brdf::BlinnPhongNotes: cosine = glm::dot(h, v); break;
            case Brdf::Lambert: break;
        }
        double lobe = brdf == Brdf::Lambert ? 0.0 : (k == 0.0 ? 1.0 : (cosine > 0.0 ? std::pow(cosine, k) : 0.0));
        radiance += beta * (glm::dvec3(material.Cd) * (double(material.rho) / kPi) + glm::dvec3(material.Cs) * lobe) * nDotL;
    }
    return radiance;
}

namespace {
bool visible(const Camera& camera, double depth) {
    return depth >= double(camera.zNear) && depth <= double(camera.zFar);
}
ReferenceImage emptyImage(int width, int height) {
    ReferenceImage image;
    image.width = width;
    image.height = height;
    image.covered.assign(size_t(width) * height, 0);
    image.value.assign(size_t(width) * height, glm::dvec3(0.0));
    return image;
}
}  // namespace

ReferenceImage planeUvReference(const Scene& scene, int width, int height) {
    ReferenceImage image = emptyImage(width, height);
    PlanePatch patch = planePatchFromMesh(scene.meshes.at(0));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            auto hit = intersectPlane(pixelRay(scene.camera, width, height, x, y), patch);
            if (!hit || !visible(scene.camera, hit->depth)) continue;
            image.covered[size_t(y) * width + x] = 1;
            image.value[size_t(y) * width + x] = glm::dvec3(hit->uv, 0.0);
        }
    return image;
}

ReferenceImage sphereColourReference(const Scene& scene, Brdf brdf, int width, int height) {
    ReferenceImage image = emptyImage(width, height);
    const Mesh& mesh = scene.meshes.at(0);
    glm::dmat4 worldFromObject(mesh.worldFromObject);
    glm::dvec3 centre(worldFromObject * glm::dvec4(0, 0, 0, 1));
    double radius = glm::length(glm::dvec3(worldFromObject * glm::dvec4(glm::dvec3(mesh.posObject.at(0)), 1.0)) - centre);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            auto hit = intersectSphere(pixelRay(scene.camera, width, height, x, y), centre, radius);
            if (!hit || !visible(scene.camera, hit->depth)) continue;
            image.covered[size_t(y) * width + x] = 1;
            image.value[size_t(y) * width + x] = shadeExact(scene, mesh.material, brdf, hit->posWorld, hit->normal);
        }
    return image;
}

}  // namespace pl::study
