// GL engine tests: the real shaders on OSMesa llvmpipe, held to numbers worked
// by hand or computed independently here in double. Every test skips cleanly
// where no GL context can be made.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "data_paths.h"
#include "gl/gl_engine.h"
#include "gl/gl_raw_draw.h"
#include "uniforms.h"

namespace pl {
namespace {

constexpr double kPi = 3.14159265358979323846;

// One engine for the whole file: context creation and shader builds are slow.
GlEngine* engine() {
    static Expected<std::unique_ptr<GlEngine>> e = GlEngine::createHeadless(shaderDir());
    return e ? e->get() : nullptr;
}

#define REQUIRE_GL()                                                              \
    if (!engine()) GTEST_SKIP() << "no GL context: "                              \
                                << GlEngine::createHeadless(shaderDir()).error().message()

// A camera at (0, 0, 5) looking at the origin with a 90° vertical field of
// view: for a square frame, a point (x, y, 0) lands at NDC (x/5, y/5), so at
// window ((x/5 + 1)·w/2, (y/5 + 1)·h/2).
Camera squareCamera() {
    Camera c;
    c.eyeWorld = {0.0f, 0.0f, 5.0f};
    c.targetWorld = {0.0f, 0.0f, 0.0f};
    c.upWorld = {0.0f, 1.0f, 0.0f};
    c.fovYRadians = float(kPi / 2.0);
    c.zNear = 1.0f;
    c.zFar = 10.0f;
    return c;
}

Mesh triangleMesh(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    Mesh m;
    m.name = "triangle";
    m.posObject = {a, b, c};
    m.normalObject.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
    m.color.assign(3, glm::vec4(1.0f));
    m.uv = {{0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 1.0f}};
    m.indices = {0, 1, 2};
    return m;
}

// A square of side 2·half in the plane z = zPlane, facing +z, two triangles.
Mesh quadMesh(float half, float zPlane) {
    Mesh m;
    m.name = "quad";
    m.posObject = {{-half, -half, zPlane}, {half, -half, zPlane}, {half, half, zPlane}, {-half, half, zPlane}};
    m.normalObject.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
    m.color.assign(4, glm::vec4(1.0f));
    m.uv = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

RenderSettings squareSettings(int size) {
    RenderSettings s;
    s.width = s.height = size;
    return s;
}

std::string readText(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(GlEngine, HeadlessContextIsLlvmpipeGl45Core) {
    REQUIRE_GL();
    EXPECT_NE(engine()->rendererName().find("llvmpipe"), std::string::npos) << engine()->rendererName();
    EXPECT_NE(engine()->versionName().find("4.5"), std::string::npos) << engine()->versionName();
}

// A syntax error planted on a known line of lit.frag must come back as an
// Error whose `where` is "shaders/lit.frag:<that line>" — the #line mapping.
TEST(GlEngine, CompileErrorNamesFileAndLine) {
    REQUIRE_GL();
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("pipelens_gl_test_" + std::to_string(::getpid())) / "shaders";
    fs::create_directories(dir);
    for (const char* name : {"probe.glsl", "shading.glsl", "lit.vert", "lit.frag"})
        fs::copy_file(fs::path(shaderDir()) / name, dir / name, fs::copy_options::overwrite_existing);

    // A line of each file that every variant compiles.
    const std::pair<const char*, const char*> cases[] = {{"lit.frag", "fragColor ="},
                                                         {"shading.glsl", "vec3 radiance = ambient"}};
    for (const auto& [file, marker] : cases) {
        std::istringstream in(readText(fs::path(shaderDir()) / file));
        std::string line, broken;
        int lineNumber = 0, target = 0;
        while (std::getline(in, line)) {
            ++lineNumber;
            if (!target && line.find(marker) != std::string::npos) {
                target = lineNumber;
                line += " @@@ syntax error;";
            }
            broken += line + "\n";
        }
        ASSERT_GT(target, 0);
        std::ofstream(dir / file) << broken;

        Expected<std::unique_ptr<GlEngine>> e = GlEngine::createHeadless(dir.string());
        ASSERT_TRUE(e) << e.error().message();
        Scene scene;
        scene.camera = squareCamera();
        scene.meshes.push_back(quadMesh(1.0f, 0.0f));
        Expected<RenderResult> r = (*e)->render(scene, squareSettings(8), TraceRequest::off());
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().where, std::string("shaders/") + file + ":" + std::to_string(target))
            << r.error().message();
        EXPECT_NE(r.error().what.find("error"), std::string::npos) << r.error().what;
        fs::copy_file(fs::path(shaderDir()) / file, dir / file, fs::copy_options::overwrite_existing);
    }
    fs::remove_all(dir.parent_path());
}

// One triangle, worked by hand. World (−4,−4), (4.1,−4), (−4,4.1) at z = 0
// land at window x, y = 32 + 6.4·world (squareCamera, 64×64): (6.4, 6.4),
// (58.24, 6.4), (6.4, 58.24). A pixel centre (i+½, j+½) is inside iff
// i+½ > 6.4, j+½ > 6.4 and (i+½)+(j+½) < 64.64, i.e. i, j ≥ 6 and i+j ≤ 63:
// with a = i−6, b = j−6, a+b ≤ 51 → 52·53/2 = 1378 pixels, none near an edge.
TEST(GlEngine, OneTriangleCoverageColourAndDepth) {
    REQUIRE_GL();
    Scene scene;
    scene.camera = squareCamera();
    scene.ambient = {0.2f, 0.4f, 0.6f};  // no lights: L_o = A
    scene.clearColor = {0.0f, 0.0f, 0.0f, 1.0f};
    scene.meshes.push_back(triangleMesh({-4.0f, -4.0f, 0.0f}, {4.1f, -4.0f, 0.0f}, {-4.0f, 4.1f, 0.0f}));
    Expected<RenderResult> r = engine()->render(scene, squareSettings(64), TraceRequest::off());
    ASSERT_TRUE(r) << r.error().message();
    const Frame& f = r->frame;

    int covered = 0;
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
            const bool inside = i >= 6 && j >= 6 && i + j <= 63;
            EXPECT_EQ(f.coverage[size_t(j) * 64 + i], inside ? 1 : 0) << i << "," << j;
            covered += f.coverage[size_t(j) * 64 + i];
        }
    EXPECT_EQ(covered, 1378);
    EXPECT_EQ(r->trace.counts.fragmentsPassedDepth, 1378u);
    EXPECT_EQ(r->trace.counts.trianglesSubmitted, 1u);

    // Colour A = (0.2, 0.4, 0.6) → round(255·c) = (51, 102, 153); alpha 1 → 255.
    const uint8_t* in = f.pixel(20, 20);
    EXPECT_EQ(in[0], 51);
    EXPECT_EQ(in[1], 102);
    EXPECT_EQ(in[2], 153);
    EXPECT_EQ(in[3], 255);
    const uint8_t* out = f.pixel(60, 60);
    EXPECT_EQ(out[0], 0);
    EXPECT_EQ(out[3], 255);

    // Depth of z_view = −5 with n = 1, f = 10 (glm::perspectiveRH_NO):
    // z_ndc = (f+n)/(f−n) − 2fn/((f−n)·5) = 11/9 − 20/45 = 7/9; z_w = (z_ndc+1)/2 = 8/9.
    const double zWindow = 8.0 / 9.0;
    const double expected = zWindow * 16777215.0;
    EXPECT_NEAR(double(f.depth24[size_t(20) * 64 + 20]), expected, 2.0);
    EXPECT_EQ(f.depth24[size_t(60) * 64 + 60], 0xFFFFFFu);  // cleared to 1.0
}

// llvmpipe's draw alone (bench --perf's second GL peer) draws the frame render()
// draws: same program, state and buffers, so the same colour and depth24 bits.
// The scene: two overlapping quads (the depth test decides), lit, at an odd size.
TEST(GlEngine, PreparedDrawDrawsWhatRenderDraws) {
    REQUIRE_GL();
    Scene scene;
    scene.camera = squareCamera();
    scene.ambient = {0.1f, 0.1f, 0.1f};
    scene.clearColor = {0.25f, 0.0f, 0.5f, 1.0f};
    Light light;
    light.positionWorld = {1.0f, 2.0f, 4.0f};
    light.intensity = 30.0f;
    scene.lights.push_back(light);
    scene.meshes.push_back(quadMesh(2.0f, 0.0f));
    scene.meshes.push_back(quadMesh(1.0f, 0.5f));
    scene.meshes.back().worldFromObject = glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(0.0f, 1.0f, 0.0f));
    RenderSettings settings = squareSettings(67);
    Expected<RenderResult> rendered = engine()->render(scene, settings, TraceRequest::off());
    ASSERT_TRUE(rendered) << rendered.error().message();
    Expected<std::unique_ptr<GlEngine::PreparedDraw>> prepared = engine()->prepareDraw(scene, settings);
    ASSERT_TRUE(prepared) << prepared.error().message();
    Frame drawn;
    // Twice: the second draw must clear what the first left.
    for (int pass = 0; pass < 2; ++pass) {
        Status s = (*prepared)->draw(pass == 1 ? &drawn : nullptr);
        ASSERT_TRUE(s) << s.error->message();
    }
    ASSERT_EQ(drawn.width, 67);
    EXPECT_EQ(drawn.rgba8, rendered->frame.rgba8);
    EXPECT_EQ(drawn.depth24, rendered->frame.depth24);
    // Both quads are drawn: the near one's depth is below the far one's somewhere.
    const auto [nearest, farthest] = std::minmax_element(drawn.depth24.begin(), drawn.depth24.end());
    EXPECT_LT(*nearest, *farthest);
}

// Transform feedback gives gl_Position = clipFromView · viewFromWorld ·
// worldFromObject · p; here computed in double from the camera's matrices.
TEST(GlEngine, TransformFeedbackPositionsMatchTheMatrices) {
    REQUIRE_GL();
    Scene scene;
    scene.camera = squareCamera();
    scene.camera.eyeWorld = {1.5f, 2.0f, 6.0f};
    Mesh m = quadMesh(1.3f, -0.5f);
    m.posObject.push_back({0.25f, -0.75f, 2.0f});  // a vertex no triangle uses
    m.normalObject.push_back({1.0f, 0.0f, 0.0f});
    m.color.push_back({0.1f, 0.2f, 0.3f, 0.4f});
    m.uv.push_back({0.5f, 0.25f});
    m.worldFromObject = glm::rotate(glm::translate(glm::mat4(1.0f), {0.3f, -0.2f, 0.1f}), 0.7f,
                                    glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
    scene.meshes.push_back(m);
    scene.meshes.push_back(triangleMesh({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));

    const RenderSettings settings = squareSettings(96);
    Expected<RenderResult> r = engine()->render(scene, settings, TraceRequest::frame());
    ASSERT_TRUE(r) << r.error().message();
    const Trace& t = r->trace;
    EXPECT_EQ(t.engine, "gl");
    ASSERT_EQ(t.vertexCount(), 8u);
    ASSERT_EQ(t.meshVertexBase, (std::vector<uint32_t>{0, 5}));

    const glm::dmat4 clipFromWorld =
        glm::dmat4(scene.camera.clipFromView(1.0f)) * glm::dmat4(scene.camera.viewFromWorld());
    for (size_t i = 0; i < t.vertexCount(); ++i) {
        const VertexRecord v = t.vertex(i);
        const Mesh& mesh = scene.meshes[v.mesh];
        const glm::dvec4 world = glm::dmat4(mesh.worldFromObject) * glm::dvec4(glm::dvec3(mesh.posObject[v.index]), 1.0);
        const glm::dvec4 clip = clipFromWorld * world;
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(v.posClip[c], clip[c], 1e-5 * (1.0 + std::abs(clip[c]))) << v.mesh << ":" << v.index;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(v.posWorld[c], world[c], 1e-5) << v.mesh << ":" << v.index;
        // §13.8: window = (ndc + 1)·size/2, depth (ndc + 1)/2 for the default range.
        EXPECT_NEAR(v.posWindow.x, (clip.x / clip.w + 1.0) * 48.0, 1e-3);
        EXPECT_NEAR(v.posWindow.y, (clip.y / clip.w + 1.0) * 48.0, 1e-3);
        EXPECT_NEAR(v.posWindow.z, (clip.z / clip.w + 1.0) * 0.5, 1e-5);
        // The colour varying passes through unchanged.
        for (int c = 0; c < 4; ++c)
            EXPECT_EQ(v.varyings[kVaryingOffset[int(Varying::Color)] + c], mesh.color[v.index][c]);
    }
}

// A big quad facing a light, probed at one pixel: the interpolated position
// lies where the pixel's ray meets the plane, and each light's β is
// φ / (4π |Y − X|²), here in double from the light and the probed X.
TEST(GlEngine, ProbeRecordsVaryingsAndLightTerms) {
    REQUIRE_GL();
    Scene scene;
    scene.camera = squareCamera();
    scene.ambient = {0.01f, 0.02f, 0.03f};
    scene.meshes.push_back(quadMesh(4.0f, 0.0f));
    scene.meshes[0].material.Cd = {0.9f, 0.5f, 0.2f};
    scene.meshes[0].material.rho = 0.8f;
    Light a, b;
    a.positionWorld = {0.5f, 0.3f, 2.0f};
    a.color = {1.0f, 0.9f, 0.8f};
    a.intensity = 20.0f;
    b.positionWorld = {-1.0f, 1.5f, 1.0f};
    b.color = {0.2f, 0.4f, 1.0f};
    b.intensity = 7.0f;
    scene.lights = {a, b};

    RenderSettings settings = squareSettings(64);
    settings.brdf = Brdf::Lambert;
    const int px = 37, py = 29;
    Expected<RenderResult> r = engine()->render(scene, settings, TraceRequest::pixel(px, py));
    ASSERT_TRUE(r) << r.error().message();
    const Trace& t = r->trace;
    ASSERT_EQ(t.fragments.size(), 1u);
    const FragmentRecord& f = t.fragments[0];
    EXPECT_EQ(f.x, px);
    EXPECT_EQ(f.y, py);
    // gl_FragCoord.xy is the pixel centre (§15.2.2).
    EXPECT_EQ(f.fragCoord.x, px + 0.5f);
    EXPECT_EQ(f.fragCoord.y, py + 0.5f);

    // The pixel centre's ray from the eye meets z = 0 at world
    // (xw/32 − 1)·5, (yw/32 − 1)·5 (see squareCamera).
    const double Xx = ((px + 0.5) / 32.0 - 1.0) * 5.0, Xy = ((py + 0.5) / 32.0 - 1.0) * 5.0;
    const float* posWorld = &f.varyings[kVaryingOffset[int(Varying::PosWorld)]];
    EXPECT_NEAR(posWorld[0], Xx, 1e-4);
    EXPECT_NEAR(posWorld[1], Xy, 1e-4);
    EXPECT_NEAR(posWorld[2], 0.0, 1e-6);
    EXPECT_NEAR(f.shading.positionWorld.x, Xx, 1e-4);
    EXPECT_NEAR(f.shading.normal.z, 1.0, 1e-6);
    EXPECT_NEAR(f.shading.albedo.x, 0.9, 1e-6);

    ASSERT_EQ(f.shading.lightCount, 2u);
    glm::dvec3 expectedColor(scene.ambient);
    for (uint32_t i = 0; i < 2; ++i) {
        const LightTermRecord& lt = t.lightTerms[f.shading.lightBegin + i];
        const Light& light = scene.lights[i];
        const glm::dvec3 X(posWorld[0], posWorld[1], posWorld[2]);
        const glm::dvec3 toLight = glm::dvec3(light.positionWorld) - X;
        const double d2 = glm::dot(toLight, toLight);
        const glm::dvec3 phi = glm::dvec3(light.color) * double(light.intensity);
        const glm::dvec3 beta = phi / (4.0 * kPi * d2);  // β = φ / (4π d²)
        const glm::dvec3 l = toLight / std::sqrt(d2);
        const double nDotL = l.z;  // n = (0, 0, 1)
        EXPECT_NEAR(lt.distance, std::sqrt(d2), 1e-5);
        EXPECT_NEAR(lt.nDotL, nDotL, 1e-5);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(lt.phi[c], phi[c], 1e-5);
            EXPECT_NEAR(lt.beta[c], beta[c], 1e-5 * beta[c]) << "light " << i << " channel " << c;
            EXPECT_NEAR(lt.l[c], l[c], 1e-5);
            // Lambert: diffuse = β · C_d · ρ/π · (n·l), no specular.
            const double diffuse = beta[c] * scene.meshes[0].material.Cd[c] * 0.8 / kPi * nDotL;
            EXPECT_NEAR(lt.diffuse[c], diffuse, 1e-5 * (1.0 + diffuse));
            EXPECT_EQ(lt.specular[c], 0.0f);
            expectedColor[c] += diffuse;
        }
    }
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.shading.color[c], expectedColor[c], 1e-5);
    // The probe's unorm conversion and depth agree with the framebuffer.
    for (int c = 0; c < 4; ++c) EXPECT_EQ(f.rgba8[c], r->frame.pixel(px, py)[c]) << c;
    EXPECT_EQ(f.depth24, r->frame.depth24[size_t(py) * 64 + px]);
    EXPECT_EQ(f.depthTest, DepthResult::Passed);
    EXPECT_EQ(f.depth24Before, 0xFFFFFFu);

    // Its primitive, and barycentrics that rebuild the interpolated position.
    ASSERT_LT(f.primitive, t.primitiveCount());
    const PrimitiveRecord p = t.primitive(f.primitive);
    EXPECT_EQ(p.mesh, 0u);
    EXPECT_TRUE(p.frontFacing);
    EXPECT_GT(p.fragmentCount, 0u);
    EXPECT_NEAR(f.baryScreen.x + f.baryScreen.y + f.baryScreen.z, 1.0, 1e-6);
    glm::dvec3 rebuilt(0.0);
    for (int k = 0; k < 3; ++k) rebuilt += double(f.baryPerspective[k]) * glm::dvec3(t.vertex(p.vertexRecords[k]).posWorld);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(rebuilt[c], posWorld[c], 1e-5);
    // Across the whole frame, every fragment shaded is one the quad produced.
    EXPECT_EQ(t.counts.fragmentsShaded, t.counts.fragmentsPassedDepth);
}

// Overdraw at one pixel: a near quad drawn first, a far one second. The probe
// sees both fragments; the replayed GL_LESS test passes the first, fails the
// second against the first's depth; the framebuffer keeps the first.
TEST(GlEngine, ProbeSeesDepthTestLosersInDrawOrder) {
    REQUIRE_GL();
    Scene scene;
    scene.camera = squareCamera();
    scene.ambient = {0.5f, 0.5f, 0.5f};
    Mesh near = quadMesh(1.0f, 1.0f);
    Mesh far = quadMesh(3.0f, -1.0f);
    near.material.Cd = far.material.Cd = glm::vec3(0.0f);
    scene.meshes = {near, far};
    Expected<RenderResult> r = engine()->render(scene, squareSettings(32), TraceRequest::pixel(16, 16));
    ASSERT_TRUE(r) << r.error().message();
    const Trace& t = r->trace;
    ASSERT_EQ(t.fragments.size(), 2u);
    EXPECT_EQ(t.primitive(t.fragments[0].primitive).mesh, 0u);
    EXPECT_EQ(t.primitive(t.fragments[1].primitive).mesh, 1u);
    EXPECT_EQ(t.fragments[0].depthTest, DepthResult::Passed);
    EXPECT_EQ(t.fragments[1].depthTest, DepthResult::Failed);
    EXPECT_EQ(t.fragments[1].depth24Before, t.fragments[0].depth24);
    EXPECT_GT(t.fragments[1].depth24, t.fragments[0].depth24);
    EXPECT_EQ(r->frame.depth24[16 * 32 + 16], t.fragments[0].depth24);
    // No note of a disagreement between the replay and the framebuffer.
    for (const std::string& note : t.notes) EXPECT_EQ(note.find("wrong"), std::string::npos) << note;
}

// piglit's generated interpolation tests: eye-space vertices (−1,−1,−1),
// (0,2,−2), (3,−3,−3) coloured R, G, B under glFrustum(−1,1,−1,1, n, 3):
//   clip = (n·x, n·y, −(f+n)/(f−n)·z − 2fn/(f−n), −z),  w = 1, 2, 3.
// n = 1 draws the whole triangle; n = 1.75 puts the first vertex in front of
// the near plane, so GL must clip (§13.7) and, for noperspective, keep the
// interpolation linear in screen space (§13.7.1) — which llvmpipe does not
// (see below: measured and reported, not asserted). At a pixel centre with
// window-space barycentrics (a, b, c) of the unclipped triangle:
//   noperspective = (a, b, c)                           (eq. 14.10)
//   smooth        = (a/1, b/2, c/3) / (a/1 + b/2 + c/3) (eq. 14.9)
//   flat          = blue, the last vertex (§13.6)
// Probed at the pixels nearest the interior points of the i/6 barycentric
// grid and on an 8-pixel lattice (those in the frame, inside the triangle and
// beyond the near plane); expected values at the pixel centre
// itself, in double.
TEST(GlEngine, InterpolationQualifiersOnPiglitGeometry) {
    if (!engine()) GTEST_SKIP() << "no GL context";
    Expected<std::unique_ptr<GlRawDrawer>> drawer = GlRawDrawer::createHeadless();
    ASSERT_TRUE(drawer) << drawer.error().message();
    const int size = 128;
    const glm::dvec3 eye[3] = {{-1, -1, -1}, {0, 2, -2}, {3, -3, -3}};
    for (double n : {1.0, 1.75}) {
        const double f = 3.0;
        glm::dvec4 clip[3];
        glm::dvec2 window[3];
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3& e = eye[k];
            clip[k] = {n * e.x, n * e.y, -(f + n) / (f - n) * e.z - 2.0 * f * n / (f - n), -e.z};
            window[k] = (glm::dvec2(clip[k]) / clip[k].w + 1.0) * (size / 2.0);  // §13.8
        }
        for (Qualifier q : {Qualifier::NoPerspective, Qualifier::Smooth, Qualifier::Flat}) {
            RawTriangles tris;
            for (int k = 0; k < 3; ++k) tris.posClip.push_back(glm::vec4(clip[k]));
            tris.color = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
            tris.colorQualifier = q;
            RawDrawOptions options;
            options.width = options.height = size;
            Expected<RawImage> image = (*drawer)->draw(tris, options);
            ASSERT_TRUE(image) << image.error().message();

            // Probe pixels: those nearest the i/6 grid points, and every 8th
            // pixel in x and y (the grid alone leaves few beyond the near plane).
            std::vector<glm::ivec2> pixels;
            for (int i = 1; i < 6; ++i)
                for (int j = 1; i + j < 6; ++j) {
                    const glm::dvec2 point =
                        (double(i) * window[0] + double(j) * window[1] + double(6 - i - j) * window[2]) / 6.0;
                    pixels.push_back({int(std::floor(point.x)), int(std::floor(point.y))});
                }
            for (int y = 4; y < size; y += 8)
                for (int x = 4; x < size; x += 8) pixels.push_back({x, y});
            int probes = 0, nanProbes = 0, wrongProbes = 0;
            for (const glm::ivec2 pixel : pixels) {
                    const int x = pixel.x, y = pixel.y;
                    if (x < 0 || y < 0 || x >= size || y >= size) continue;  // outside the frame
                    const glm::dvec2 centre(x + 0.5, y + 0.5);
                    // Window-space barycentrics of the centre (ratios of signed areas).
                    auto area = [](glm::dvec2 p, glm::dvec2 q2, glm::dvec2 r2) {
                        return (q2.x - p.x) * (r2.y - p.y) - (r2.x - p.x) * (q2.y - p.y);
                    };
                    const double total = area(window[0], window[1], window[2]);
                    const glm::dvec3 bary(area(centre, window[1], window[2]) / total,
                                          area(window[0], centre, window[2]) / total,
                                          area(window[0], window[1], centre) / total);
                    // Well inside the triangle: not within 1/100 of an edge.
                    if (std::min({bary.x, bary.y, bary.z}) < 0.01) continue;
                    const glm::dvec3 overW(bary.x / clip[0].w, bary.y / clip[1].w, bary.z / clip[2].w);
                    const glm::dvec3 perspective = overW / (overW.x + overW.y + overW.z);
                    // Skip points the near plane cut away (eye depth −z < n, with margin).
                    const double depth = -(perspective.x * eye[0].z + perspective.y * eye[1].z +
                                           perspective.z * eye[2].z);
                    if (depth < n + 0.05) continue;
                    const glm::dvec3 expected = q == Qualifier::NoPerspective ? bary
                                                : q == Qualifier::Smooth      ? perspective
                                                                              : glm::dvec3(0, 0, 1);
                    ASSERT_EQ(image->fragmentCount(x, y), 1) << "n " << n << " (" << x << "," << y << ")";
                    const float* texel = image->texel32f(x, y);
                    if (n != 1.0 && q == Qualifier::NoPerspective) {
                        // Measured on Mesa 22.3.6 llvmpipe: after near clipping,
                        // noperspective is NOT linear in screen space (§13.7.1):
                        // NaN over part of the triangle and off by up to ~0.18
                        // elsewhere, while smooth and flat stay right to 1e-5.
                        // Counted and reported, not asserted: the model follows
                        // the spec here, and the two engines will differ.
                        if (std::isnan(texel[0])) ++nanProbes;
                        else if (std::abs(texel[0] - expected[0]) > 1e-5) ++wrongProbes;
                        ++probes;
                        continue;
                    }
                    for (int c = 0; c < 3; ++c)
                        EXPECT_NEAR(texel[c], expected[c], 1e-5)
                            << qualifierName(q) << ", n " << n << ", at (" << x << "," << y << ") channel " << c;
                    ++probes;
                }
            EXPECT_GE(probes, 20) << qualifierName(q) << ", n " << n;
            if (nanProbes || wrongProbes)
                std::cout << "[ llvmpipe ] noperspective after near clipping: of " << probes << " probes "
                          << nanProbes << " read NaN and " << wrongProbes << " are off by more than 1e-5 "
                          << "(spec: §13.7.1)\n";
        }
    }
}

// §13.6 Table 13.2: flat takes the last vertex by default, the first with
// GL_FIRST_VERTEX_CONVENTION.
TEST(GlEngine, FlatTakesTheProvokingVertex) {
    if (!engine()) GTEST_SKIP() << "no GL context";
    Expected<std::unique_ptr<GlRawDrawer>> drawer = GlRawDrawer::createHeadless();
    ASSERT_TRUE(drawer) << drawer.error().message();
    RawTriangles tris;
    tris.posClip = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {0, 1, 0, 1}};
    tris.color = {{0.25f, 0, 0, 1}, {0, 0.5f, 0, 1}, {0, 0, 0.75f, 1}};
    tris.colorQualifier = Qualifier::Flat;
    RawDrawOptions options;
    options.width = options.height = 16;
    for (ProvokingVertex pv : {ProvokingVertex::Last, ProvokingVertex::First}) {
        options.provoking = pv;
        Expected<RawImage> image = (*drawer)->draw(tris, options);
        ASSERT_TRUE(image) << image.error().message();
        const glm::vec4 expected = pv == ProvokingVertex::Last ? tris.color[2] : tris.color[0];
        for (int c = 0; c < 4; ++c) EXPECT_EQ(image->texel32f(8, 6)[c], expected[c]);
    }
}

}  // namespace
}  // namespace pl
