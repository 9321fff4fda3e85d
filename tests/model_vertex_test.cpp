// Stage 1, the vertex shader: object → world → view → clip, normals by the
// inverse-transpose. Expected values worked by hand from the matrices.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "model/stage1_vertex.h"

using namespace pl;

namespace {
VertexInput input(glm::vec3 p, glm::vec3 n = {0, 0, 1}) { return {p, n, glm::vec4(1.0f), glm::vec2(0.0f)}; }
}  // namespace

TEST(VertexStage, IdentityPassesPositionThrough) {
    FrameUniforms frame;
    MeshUniforms mesh;
    VertexOutput out = runVertexShader(input({0.25f, -0.5f, 0.75f}), frame, mesh, RenderSettings{});
    EXPECT_EQ(out.gl_Position, glm::vec4(0.25f, -0.5f, 0.75f, 1.0f));
    EXPECT_EQ(getVarying<3>(out.varyings, Varying::PosWorld), glm::vec3(0.25f, -0.5f, 0.75f));
}

TEST(VertexStage, PerspectiveProjectionOfAPointInFront) {
    // Eye at (0,0,5) looking at the origin; 90° fov, aspect 1, near 1, far 10.
    // The origin is 5 in front: view z = −5. The GL projection gives
    //   z_clip = −(f+n)/(f−n)·z_v − 2fn/(f−n) = (11/9)·5 − 20/9 = 35/9,  w_clip = −z_v = 5.
    // A point at (1, 2, 0) has x_clip = x_v / tan(45°) = 1, y_clip = 2.
    FrameUniforms frame;
    frame.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.clipFromView = glm::perspective(glm::radians(90.0f), 1.0f, 1.0f, 10.0f);
    MeshUniforms mesh;
    VertexOutput out = runVertexShader(input({1, 2, 0}), frame, mesh, RenderSettings{});
    EXPECT_NEAR(out.gl_Position.x, 1.0f, 1e-6);
    EXPECT_NEAR(out.gl_Position.y, 2.0f, 1e-6);
    EXPECT_NEAR(out.gl_Position.z, 35.0f / 9.0f, 1e-5);
    EXPECT_NEAR(out.gl_Position.w, 5.0f, 1e-6);
    EXPECT_NEAR(out.posView.z, -5.0f, 1e-6);
}

TEST(VertexStage, NormalsUseTheInverseTranspose) {
    // Scale x by 2. The surface x + y = c has normal (1,1,0); its tangent (1,−1,0)
    // becomes (2,−1,0), so the world normal must be ∝ (1,2,0) (perpendicular to it),
    // which is what diag(1/2,1,1)·(1,1,0) gives.
    MeshUniforms mesh;
    mesh.worldFromObject = glm::scale(glm::mat4(1.0f), glm::vec3(2, 1, 1));
    mesh.normalWorldFromObject = glm::transpose(glm::inverse(glm::mat3(mesh.worldFromObject)));
    FrameUniforms frame;
    VertexOutput out = runVertexShader(input({0, 0, 0}, {1, 1, 0}), frame, mesh, RenderSettings{});
    glm::vec3 n = glm::normalize(getVarying<3>(out.varyings, Varying::NormalWorld));
    EXPECT_NEAR(n.x, 1.0f / std::sqrt(5.0f), 1e-6);
    EXPECT_NEAR(n.y, 2.0f / std::sqrt(5.0f), 1e-6);
    EXPECT_NEAR(glm::dot(n, glm::vec3(2, -1, 0)), 0.0f, 1e-6);
}

TEST(VertexStage, ColumnProductMatchesTheMatrixProduct) {
    glm::mat4 m = glm::perspective(0.9f, 1.3f, 0.1f, 50.0f) * glm::lookAt(glm::vec3(1, 2, 3), glm::vec3(0), glm::vec3(0, 1, 0));
    glm::vec4 v(0.3f, -1.7f, 2.2f, 1.0f);
    glm::dvec4 exact = glm::dmat4(m) * glm::dvec4(v);
    glm::vec4 got = mulColumns(m, v);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], exact[i], 1e-5 * std::max(1.0, std::abs(exact[i])));
}

TEST(VertexStage, GouraudShadesAtTheVertex) {
    // A light straight above a vertex at distance 1 with φ = 4π: β = φ/(4π·1²) = 1.
    // Lambert, C_d = 1, ρ = 1: L = A + β·(ρ/π)·(n·l) = 0 + 1/π.
    FrameUniforms frame;
    frame.eyeWorld = {0, 0, 5};
    frame.lightCount = 1;
    frame.lightPositionWorld[0] = {0, 0, 1};
    frame.lightPhi[0] = glm::vec3(4.0f * 3.14159265358979f);
    frame.brdf = Brdf::Lambert;
    frame.ambient = glm::vec3(0.0f);
    MeshUniforms mesh;
    mesh.material.Cd = glm::vec3(1.0f);
    mesh.material.rho = 1.0f;
    RenderSettings settings;
    settings.shadingRate = ShadingRate::PerVertex;
    VertexOutput out = runVertexShader(input({0, 0, 0}), frame, mesh, settings);
    glm::vec3 c = getVarying<3>(out.varyings, Varying::ShadedColor);
    EXPECT_NEAR(c.r, 1.0 / 3.14159265358979, 1e-6);
}
