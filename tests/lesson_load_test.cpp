// Lessons as data, without GL: malformed lessons fail with file + field + reason;
// parameters are checked and leave things unchanged on error; the equations a
// lesson text may quote give the numbers the code computes; the glTF lessons load.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "data_paths.h"
#include "lesson/lesson.h"
#include "lesson/lesson_check.h"
#include "model/model_engine.h"
#include "model/shading.h"
#include "uniforms.h"

using namespace pl;
namespace fs = std::filesystem;

namespace {

const std::string kBad = std::string(PIPELENS_TEST_DATA) + "/lessons/bad";

std::vector<std::string> badCases() {
    std::vector<std::string> out;
    for (const fs::directory_entry& e : fs::directory_iterator(kBad)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

class BadLesson : public ::testing::TestWithParam<std::string> {};

TEST_P(BadLesson, FailsNamingFileAndField) {
    const std::string folder = kBad + "/" + GetParam();
    std::ifstream in(folder + "/expect.txt");
    std::string field;
    std::getline(in, field);
    ASSERT_FALSE(field.empty());
    auto lesson = loadLesson(folder, lessonDir());
    ASSERT_FALSE(lesson.ok()) << GetParam() << " loaded, but should fail at " << field;
    const std::string message = lesson.error().message();
    EXPECT_NE(message.find(GetParam()), std::string::npos) << "names the lesson's folder: " << message;
    bool namesFile = message.find("lesson.json") != std::string::npos || message.find("lesson.md") != std::string::npos;
    EXPECT_TRUE(namesFile) << message;
    EXPECT_NE(message.find(field), std::string::npos) << "should name '" << field << "': " << message;
}

INSTANTIATE_TEST_SUITE_P(Data, BadLesson, ::testing::ValuesIn(badCases()));

TEST(LessonLoad, UnknownIdListsTheLessons) {
    auto lesson = loadLesson("99-nothing", lessonDir());
    ASSERT_FALSE(lesson.ok());
    EXPECT_NE(lesson.error().message().find("05-point-lights"), std::string::npos) << lesson.error().message();
}

TEST(LessonLoad, IdFolderAndFileAllWork) {
    auto byId = loadLesson("05-point-lights", lessonDir());
    ASSERT_TRUE(byId.ok()) << byId.error().message();
    auto byFolder = loadLesson(lessonDir() + "/05-point-lights", lessonDir());
    ASSERT_TRUE(byFolder.ok()) << byFolder.error().message();
    auto byFile = loadLesson(lessonDir() + "/05-point-lights/lesson.json", lessonDir());
    ASSERT_TRUE(byFile.ok()) << byFile.error().message();
    EXPECT_EQ(byFolder->id, "05-point-lights");
    EXPECT_EQ(byFile->id, "05-point-lights");
    ASSERT_TRUE(byId->pick.has_value());
    EXPECT_EQ(byId->pick->first, 380);
    EXPECT_EQ(byId->scene.lights.size(), 2u);
}

TEST(LessonLoad, ListHasEveryLessonById) {
    std::vector<LessonInfo> lessons = listLessons(lessonDir());
    ASSERT_GE(lessons.size(), 10u);
    EXPECT_EQ(lessons.front().id, "01-vertex-shader");
    for (size_t i = 1; i < lessons.size(); ++i) EXPECT_LT(lessons[i - 1].id, lessons[i].id);
}

// The two glTF lessons: the Khronos samples load with their meshes intact.
TEST(LessonGltf, LambertLoadsBoxGltf) {
    auto lesson = loadLesson("06-lambert", lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    ASSERT_EQ(lesson->scene.meshes.size(), 1u);
    EXPECT_EQ(lesson->scene.meshes[0].vertexCount(), 24u);   // 4 per face, flat normals
    EXPECT_EQ(lesson->scene.meshes[0].triangleCount(), 12u);
    EXPECT_NE(lesson->scene.source.find("Box.gltf"), std::string::npos) << lesson->scene.source;
    // The lesson's material and single light replace the file's.
    EXPECT_FLOAT_EQ(lesson->scene.meshes[0].material.Cd.g, 0.2f);
    EXPECT_EQ(lesson->scene.lights.size(), 1u);
    EXPECT_EQ(lesson->settings.brdf, Brdf::Lambert);
}

TEST(LessonGltf, QualifiersLoadsBoxVertexColors) {
    auto lesson = loadLesson("08-interpolation-qualifiers", lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    ASSERT_EQ(lesson->scene.meshes.size(), 1u);
    const Mesh& m = lesson->scene.meshes[0];
    EXPECT_EQ(m.vertexCount(), 24u);
    ASSERT_EQ(m.color.size(), m.posObject.size());
    // BoxVertexColors: COLOR_0 equals POSITION.
    for (size_t i = 0; i < m.vertexCount(); ++i)
        for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(m.color[i][k], m.posObject[i][k]);
}

// ---- Parameters ----------------------------------------------------------

TEST(LessonParameters, ApplyChangesOnlyWhatItNames) {
    auto lesson = loadLesson("05-point-lights", lessonDir());
    ASSERT_TRUE(lesson.ok());
    Scene s = lesson->scene;
    RenderSettings r = lesson->settings;
    ASSERT_TRUE(applyParameter(s, r, "lights[0].intensity", 1100).ok());
    EXPECT_FLOAT_EQ(s.lights[0].intensity, 1100.0f);
    EXPECT_FLOAT_EQ(s.lights[1].intensity, lesson->scene.lights[1].intensity);
    ASSERT_TRUE(applyParameter(s, r, "settings.qualifiers.uv", "noperspective").ok());
    EXPECT_EQ(r.qualifier(Varying::Uv), Qualifier::NoPerspective);
    EXPECT_EQ(r.qualifier(Varying::Color), Qualifier::Smooth);
    ASSERT_TRUE(applyParameter(s, r, "camera.fovYDegrees", 90).ok());
    EXPECT_NEAR(s.camera.fovYRadians, 3.14159265 / 2, 1e-6);
    EXPECT_EQ(parameterValue(s, r, "settings.brdf"), "blinn-phong");
    // The exposure: 1 in every lesson unless it says otherwise, a float path.
    EXPECT_EQ(lesson->settings.exposure, 1.0f);
    ASSERT_TRUE(applyParameter(s, r, "settings.exposure", 0.25).ok());
    EXPECT_EQ(r.exposure, 0.25f);
    EXPECT_EQ(parameterValue(s, r, "settings.exposure"), 0.25);
}

TEST(LessonParameters, BadValuesChangeNothing) {
    auto lesson = loadLesson("05-point-lights", lessonDir());
    ASSERT_TRUE(lesson.ok());
    Scene s = lesson->scene;
    RenderSettings r = lesson->settings;
    struct Bad { const char* path; nlohmann::json value; const char* says; };
    const Bad bad[] = {
        {"lights[0].intensity", -1, "lights[0].intensity"},
        {"lights[0].intensity", "bright", "must be a number"},
        {"lights[0].position", nlohmann::json::array({1, 2}), "three numbers"},
        {"lights[5].intensity", 10, "light(s)"},
        {"settings.brdf", "cook-torrance", "not one of"},
        {"settings.qualifiers.uvw", "flat", "unknown parameter path"},
        {"material.alpha", -3, "material.alpha"},
        {"scene.segments", 32, "no procedural uv-sphere"},  // the built-in sphere is not a lesson's procedural one
        {"camera.near", 20, "less than camera.far"},
        {"settings.exposure", 0, "settings.exposure"},
        {"settings.exposure", "bright", "must be a number"},
    };
    for (const Bad& b : bad) {
        Status st = applyParameter(s, r, b.path, b.value);
        ASSERT_FALSE(st.ok()) << b.path << " = " << b.value.dump();
        EXPECT_NE(st.error->message().find(b.says), std::string::npos) << st.error->message();
    }
    // Nothing changed.
    EXPECT_EQ(s.lights[0].intensity, lesson->scene.lights[0].intensity);
    EXPECT_EQ(s.camera.zNear, lesson->scene.camera.zNear);
    EXPECT_EQ(r.brdf, lesson->settings.brdf);
    EXPECT_EQ(r.exposure, lesson->settings.exposure);
}

TEST(LessonParameters, TheLessonsRangeIsEnforced) {
    auto lesson = loadLesson("05-point-lights", lessonDir());
    ASSERT_TRUE(lesson.ok());
    Scene s = lesson->scene;
    RenderSettings r = lesson->settings;
    EXPECT_TRUE(applyLessonParameter(*lesson, s, r, "lights[0].intensity", 3000).ok());
    Status over = applyLessonParameter(*lesson, s, r, "lights[0].intensity", 3001);
    ASSERT_FALSE(over.ok());
    EXPECT_NE(over.error->message().find("from 0 to 3000"), std::string::npos) << over.error->message();
    EXPECT_FLOAT_EQ(s.lights[0].intensity, 3000.0f);
    EXPECT_FALSE(applyLessonParameter(*lesson, s, r, "material.alpha", 8).ok()) << "not one of its parameters";
    // A task's set is all or nothing.
    nlohmann::json set = {{"lights[0].intensity", 10}, {"ambient", {2, 0, 0}}};
    EXPECT_FALSE(applyTaskSet(*lesson, s, r, set).ok());
    EXPECT_FLOAT_EQ(s.lights[0].intensity, 3000.0f);
}

TEST(LessonParameters, SegmentsRebuildTheProceduralSphere) {
    auto lesson = loadLesson("10-per-vertex-shading", lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    Scene s = lesson->scene;
    RenderSettings r = lesson->settings;
    EXPECT_EQ(parameterValue(s, r, "scene.segments"), 16);
    ASSERT_TRUE(applyParameter(s, r, "scene.segments", 64).ok());
    EXPECT_EQ(parameterValue(s, r, "scene.segments"), 64);
    EXPECT_EQ(s.meshes[0].vertexCount(), size_t(65 * 33));
    // Radius and material survive.
    EXPECT_NEAR(glm::length(s.meshes[0].posObject[0]), 1.0f, 1e-6);
    EXPECT_EQ(s.meshes[0].material.alpha, lesson->scene.meshes[0].material.alpha);
}

// ---- Checks --------------------------------------------------------------

TEST(LessonChecks, AWrongExpectationFails) {
    auto lesson = loadLesson("05-point-lights", lessonDir());
    ASSERT_TRUE(lesson.ok());
    Lesson wrong = *lesson;
    // Twice as far does not halve β; it quarters it.
    wrong.tasks[0].check["value"] = 0.5;
    auto outcome = runTaskCheck(wrong, 0);
    ASSERT_TRUE(outcome.ok()) << outcome.error().message();
    EXPECT_FALSE(outcome->passed) << outcome->detail;
    EXPECT_NE(outcome->detail.find("ratio"), std::string::npos) << outcome->detail;
}

TEST(LessonChecks, TwiceAsFarQuartersBeta) {
    auto lesson = loadLesson("05-point-lights", lessonDir());
    ASSERT_TRUE(lesson.ok());
    auto outcome = runTaskCheck(*lesson, 0);
    ASSERT_TRUE(outcome.ok()) << outcome.error().message();
    ASSERT_EQ(outcome->value.size(), 3u);
    // β = φ/(4π d²): d → 2d gives β/4 in every channel.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(outcome->value[k] / outcome->baseline[k], 0.25, 1e-3);
}

TEST(LessonChecks, AMisquotedNumberIsCaught) {
    auto lesson = loadLesson("05-point-lights", lessonDir());
    ASSERT_TRUE(lesson.ok());
    Lesson wrong = *lesson;
    wrong.textMarkdown += "\nβ is 3.0 here <!-- value fragment.light[0].beta.x = 3.0 ± 0.01 -->\n";
    Status s = checkQuotedValues(wrong);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error->message().find("lesson.md:"), std::string::npos) << s.error->message();
}

TEST(LessonChecks, QuantityGrammar) {
    EXPECT_TRUE(parseQuantity("fragment.light[0].beta.x").ok());
    EXPECT_TRUE(parseQuantity("fragment.varying.uv").ok());
    EXPECT_TRUE(parseQuantity("difference.max").ok());
    EXPECT_TRUE(parseQuantity("light[0].covered").ok());
    EXPECT_FALSE(parseQuantity("fragment.light[0].distance.x").ok()) << "a scalar has no components";
    EXPECT_FALSE(parseQuantity("fragment.varying.uv.z").ok()) << "uv has two components";
    EXPECT_FALSE(parseQuantity("frame.median:color").ok());
    // A statistic of a fragment field over the frame is refused by name (a frame
    // trace keeps the picked pixel's full records only), not taken as unknown.
    for (const char* q : {"frame.max:color", "frame.mean:light[0].beta.x"}) {
        auto refused = parseQuantity(q);
        ASSERT_FALSE(refused.ok()) << q;
        EXPECT_NE(refused.error().message().find("frame statistics of fragment fields are not available"),
                  std::string::npos) << refused.error().message();
        EXPECT_NE(refused.error().message().find(q), std::string::npos) << refused.error().message();
    }
    EXPECT_TRUE(parseQuantity("study.segments").ok());
    EXPECT_FALSE(parseQuantity("study.time").ok());
}

TEST(LessonChecks, AStudyQuantityNeedsABudgetAndOnlyItTakesOne) {
    using nlohmann::json;
    EXPECT_TRUE(validateCheck(json{{"quantity", "study.segments"}, {"test", "near"}, {"value", 128}, {"budget", 16}}, "t").ok());
    Status noBudget = validateCheck(json{{"quantity", "study.segments"}, {"test", "near"}, {"value", 128}}, "t");
    ASSERT_FALSE(noBudget.ok());
    EXPECT_NE(noBudget.error->message().find("t.budget"), std::string::npos) << noBudget.error->message();
    EXPECT_FALSE(validateCheck(json{{"quantity", "study.segments"}, {"test", "near"}, {"value", 1}, {"budget", 0}}, "t").ok());
    Status stray = validateCheck(json{{"quantity", "pixel.covered"}, {"test", "near"}, {"value", 1}, {"budget", 4}}, "t");
    ASSERT_FALSE(stray.ok());
    EXPECT_NE(stray.error->message().find("only study"), std::string::npos) << stray.error->message();
}

TEST(LessonChecks, StudySegmentsIsZeroWhenNoMeshMeetsTheBudget) {
    auto lesson = loadLesson("10-per-vertex-shading", lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    // The unorm8 rounding alone is up to half a step from the exact colour, so no
    // tessellation can keep every pixel within 0.1 of a step.
    auto none = measureQuantity("study.segments", lesson->scene, lesson->settings, std::nullopt, nullptr, nullptr, 0.1);
    ASSERT_TRUE(none.ok()) << none.error().message();
    EXPECT_EQ(*none, std::vector<double>{0.0});
    // The study's sphere reference needs a uv-sphere scene; the rasterization lesson is a plane.
    auto other = loadLesson("03-rasterization", lessonDir());
    ASSERT_TRUE(other.ok());
    auto wrong = measureQuantity("study.segments", other->scene, other->settings, std::nullopt, nullptr, nullptr, 16.0);
    ASSERT_FALSE(wrong.ok());
    EXPECT_NE(wrong.error().message().find("uv-sphere"), std::string::npos) << wrong.error().message();
}

// ---- The equations in the lesson texts are the ones the code evaluates -----

// Every tagged equation in every lesson is one of equations(), verbatim (loadLesson
// checks this); each evaluated equation is used by some lesson.
TEST(LessonEquations, EveryLessonQuotesOnlyKnownEquationsVerbatim) {
    std::set<std::string> used;
    for (const std::string& folder : lessonFolders(lessonDir())) {
        auto lesson = loadLesson(folder, lessonDir());
        ASSERT_TRUE(lesson.ok()) << lesson.error().message();
        auto tags = textTags(lesson->textMarkdown, lesson->textFile);
        ASSERT_TRUE(tags.ok());
        for (const TextTag& t : *tags)
            if (t.kind == "eq") used.insert(t.name);
    }
    for (const char* name : {"shading", "beta", "lambert", "cut", "phong", "blinn-phong", "blinn-phong-notes",
                             "complete", "complete-notes", "smooth", "noperspective", "flat", "gouraud", "clip",
                             "ndc", "viewport", "edge", "fill-rule"})
        EXPECT_TRUE(used.count(name)) << "no lesson shows [eq:" << name << "]";
}

// The shading equations, worked by hand in double, against shading.cpp's shadePoint.
TEST(LessonEquations, ShadingEquationsGiveTheCodesNumbers) {
    FrameUniforms frame;
    frame.ambient = glm::vec3(0.03f);
    frame.lightCount = 1;
    frame.lightPositionWorld[0] = glm::vec3(1.0f, 2.0f, 2.0f);  // |Y − X| = 3 from X = 0
    frame.lightPhi[0] = glm::vec3(100.0f);
    Material material;
    material.Cd = glm::vec3(0.8f);
    material.Cs = glm::vec3(0.5f);
    material.rho = 1.0f;
    material.alpha = 8.0f;
    const glm::dvec3 n(0, 0, 1), l = glm::dvec3(1, 2, 2) / 3.0;
    const glm::dvec3 v = glm::normalize(glm::dvec3(-0.3, 0.1, 1.0));
    const double pi = 3.14159265358979;
    const double beta = 100.0 / (4 * pi * 9.0);                        // [eq:beta] φ/(4π d²)
    const double nDotL = glm::dot(n, l);
    const glm::dvec3 h = glm::normalize(l + v);
    const glm::dvec3 r = 2.0 * glm::dot(n, l) * n - l;                  // [eq:phong] r = 2(n·l)n − l
    struct Case { Brdf brdf; double cosine, k; };
    const Case cases[] = {{Brdf::Lambert, 0.0, 0.0},
                          {Brdf::Phong, glm::dot(r, v), 8.0},           // (r·v)^α
                          {Brdf::BlinnPhong, glm::dot(n, h), 32.0},     // (n·h)^(4α)
                          {Brdf::BlinnPhongNotes, glm::dot(h, v), 32.0}};  // (h·v)^(4α)
    for (const Case& c : cases) {
        frame.brdf = c.brdf;
        LightTermRecord term;
        glm::vec3 Lo = shading::shadePoint(frame, material, glm::vec3(0), glm::vec3(n), glm::vec3(v),
                                           material.Cd, &term);
        // [eq:complete] L_o = A + β (l·n) (C_d ρ/π + C_s cos^k)
        double specular = c.brdf == Brdf::Lambert ? 0.0 : 0.5 * std::pow(c.cosine, c.k);
        double expect = 0.03 + beta * nDotL * (0.8 * 1.0 / pi + specular);
        EXPECT_NEAR(Lo.x, expect, 2e-6 * expect) << brdfName(c.brdf);
        EXPECT_NEAR(term.beta.x, beta, 1e-6 * beta);
        EXPECT_NEAR(term.diffuse.x, beta * nDotL * 0.8 / pi, 1e-6);  // [eq:lambert] C_d ρ/π
    }
    // [eq:cut] light behind the surface: only A is left.
    frame.brdf = Brdf::BlinnPhong;
    frame.lightPositionWorld[0] = glm::vec3(1.0f, 2.0f, -2.0f);
    glm::vec3 Lo = shading::shadePoint(frame, material, glm::vec3(0), glm::vec3(n), glm::vec3(v), material.Cd, nullptr);
    EXPECT_FLOAT_EQ(Lo.x, 0.03f);
}

// [eq:smooth], [eq:noperspective], [eq:ndc], [eq:viewport], [eq:fragcoord] against
// the model's trace of one fragment of the checkerboard lesson.
TEST(LessonEquations, InterpolationAndViewportGiveTheTracesNumbers) {
    auto lesson = loadLesson("09-perspective-correct", lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    RenderSettings settings = lesson->settings;
    settings.qualifiers[int(Varying::Color)] = Qualifier::NoPerspective;
    const int x = lesson->pick->first, y = settings.height - 1 - lesson->pick->second;
    auto r = renderModel(lesson->scene, settings, TraceRequest::pixel(x, y));
    ASSERT_TRUE(r.ok()) << r.error().message();
    auto frags = r->trace.fragmentsAt(x, y);
    ASSERT_FALSE(frags.empty());
    const FragmentRecord& f = *frags.back();
    const PrimitiveRecord& p = r->trace.primitive(f.primitive);
    const double a = f.baryScreen[0], b = f.baryScreen[1], c = f.baryScreen[2];
    const double wa = p.v[0].posClip.w, wb = p.v[1].posClip.w, wc = p.v[2].posClip.w;
    const int u = kVaryingOffset[int(Varying::Uv)];
    const double fa = p.v[0].varyings[u], fb = p.v[1].varyings[u], fc = p.v[2].varyings[u];
    double smooth = (a * fa / wa + b * fb / wb + c * fc / wc) / (a / wa + b / wb + c / wc);
    EXPECT_NEAR(f.varyings[u], smooth, 1e-5);
    const int col = kVaryingOffset[int(Varying::Color)];
    double lin = a * p.v[0].varyings[col] + b * p.v[1].varyings[col] + c * p.v[2].varyings[col];
    EXPECT_NEAR(f.varyings[col], lin, 1e-5);
    // gl_FragCoord.w = 1/w_c, interpolated linearly in 1/w.
    EXPECT_NEAR(f.fragCoord.w, a / wa + b / wb + c / wc, 1e-6);
    // The viewport: x_w = (W/2) x_d + W/2 for each vertex.
    for (int k = 0; k < 3; ++k) {
        const ClippedVertex& cv = p.v[k];
        double xd = cv.posClip.x / cv.posClip.w, yd = cv.posClip.y / cv.posClip.w;
        EXPECT_NEAR(cv.posWindow.x, 0.5 * settings.width * xd + 0.5 * settings.width, 1e-3);
        EXPECT_NEAR(cv.posWindow.y, 0.5 * settings.height * yd + 0.5 * settings.height, 1e-3);
    }
}

}  // namespace
