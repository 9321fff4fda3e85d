// The interpreter's front end and outside view: compile errors with the
// right piece and line, the compatibility profile of GLSL 1.10 (gl_Vertex,
// gl_FragColor, gl_ModelViewProjectionMatrix, gl_Color…), reflection names,
// default-initialised uniforms, and the recording of one lane.
#include "shader_test_util.h"

using namespace shadertest;
using namespace pl::shader;

TEST(ShaderFront, CompileErrorNamesThePieceAndLine) {
    // Line 3 of the second piece ("user.frag"); the pieces are joined with #line.
    auto made = GlslInterpreter::create({{"test.vert", kPassVertex}},
                                        {{"<defines>", "#version 130\n"},
                                         {"user.frag", "out vec4 c;\nvoid main() {\n    c = vec4(undeclared);\n}\n"}});
    ASSERT_FALSE(made);
    EXPECT_EQ(made.error().where, "user.frag:3");
    EXPECT_NE(made.error().what.find("undeclared"), std::string::npos) << made.error().what;
}

TEST(ShaderFront, LinkErrorIsReported) {
    auto made = GlslInterpreter::create({{"a.vert", "#version 130\nvoid main() { gl_Position = vec4(0.0); }\n"}},
                                        {{"a.frag", "#version 130\nout vec4 c;\nvoid f();\nvoid main() { f(); c = vec4(1.0); }\n"}});
    ASSERT_FALSE(made);
    EXPECT_NE(made.error().what.find("link"), std::string::npos) << made.error().message();
}

TEST(ShaderFront, Glsl110CompatibilityBuiltIns) {
    // piglit's glsl-1.10 tests: gl_Vertex is attribute 0, the matrices are
    // uniforms (identity until set), gl_FrontColor reaches gl_Color.
    auto s = build("void main() { gl_FragColor = gl_Color * 2.0; }\n",
                   "void main() {\n"
                   "    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n"
                   "    gl_FrontColor = vec4(gl_Vertex.x, 0.25, 0.5, 1.0);\n"
                   "}\n");
    ASSERT_TRUE(s);
    EXPECT_EQ(s->attributeLocation("gl_Vertex"), 0);
    ASSERT_EQ(s->varyingLayout().slots.size(), 1u);
    EXPECT_EQ(s->varyingLayout().slots[0].name, "gl_Color");
    pl::ShaderVertexInput in;
    in.attributes[0] = {0.5f, -0.5f, 0.0f, 1.0f};
    pl::ShaderVertexOutput out;
    s->runVertices(&in, 1, &out);
    EXPECT_EQ(out.position, glm::vec4(0.5f, -0.5f, 0.0f, 1.0f));  // identity matrix
    ASSERT_EQ(out.varyings.size(), 4u);
    EXPECT_EQ(out.varyings[0], 0.5f);
    EXPECT_EQ(out.varyings[1], 0.25f);
    float scale[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
    ASSERT_TRUE(s->setUniform("gl_ModelViewProjectionMatrix", scale, 16));
    s->runVertices(&in, 1, &out);
    EXPECT_EQ(out.position, glm::vec4(1.0f, -1.0f, 0.0f, 1.0f));

    Fragments f(4);
    for (int l = 0; l < kLanes; ++l) f.slots[1][l] = 0.25f + float(l);
    f.run(*s);
    EXPECT_EQ(s->colorOutputsWritten(), 1u);
    for (int l = 0; l < kLanes; ++l) EXPECT_EQ(f.color(1, l), 2.0f * (0.25f + float(l)));
}

TEST(ShaderFront, ReflectionNamesAsGlGivesThem) {
    auto made = GlslInterpreter::create({{"r.vert", R"(#version 330
struct S { float a; vec2 b[2]; };
uniform S s;
uniform float arr[3];
uniform mat3 m;
layout(location = 3) in vec4 pos;
in vec2 extra;
flat out int id;
noperspective out float t;
void main() { gl_Position = pos + vec4(extra, s.a + s.b[1].y + arr[2] + m[1][1], 0.0); id = 1; t = 0.5; }
)"}},
                                        {{"r.frag", R"(#version 330
flat in int id;
noperspective in float t;
layout(location = 1) out vec4 second;
void main() { second = vec4(float(id), t, 0.0, 1.0); }
)"}});
    ASSERT_TRUE(made) << made.error().message();
    GlslInterpreter& r = **made;
    std::vector<std::string> names;
    for (const ReflectedVariable& u : r.uniforms()) names.push_back(u.name);
    std::vector<std::string> expected{"s.a", "s.b[0]", "s.b[1]", "arr[0]", "arr[1]", "arr[2]", "m"};
    EXPECT_EQ(names, expected);
    EXPECT_EQ(r.attributeLocation("pos"), 3);
    EXPECT_EQ(r.attributeLocation("extra"), 0);  // the lowest free location
    EXPECT_TRUE(r.bindAttributeLocation("extra", 5));
    EXPECT_EQ(r.attributeLocation("extra"), 5);
    EXPECT_EQ(r.attributesRead(), (1u << 3) | (1u << 5));
    const pl::VaryingLayout& v = r.varyingLayout();
    ASSERT_EQ(v.slots.size(), 2u);
    EXPECT_EQ(v.slots[0].qualifier, pl::Qualifier::Flat);
    EXPECT_TRUE(v.slots[0].isInteger);
    EXPECT_EQ(v.slots[1].qualifier, pl::Qualifier::NoPerspective);
    EXPECT_EQ(r.colorOutputsWritten(), 1u << 1);
    EXPECT_FALSE(r.setUniform("nope", (const float*)nullptr, 0));
}

TEST(ShaderFront, DefaultInitialisedUniforms) {
    auto s = build(R"(#version 130
uniform float x = 1.5;
uniform vec2 v = vec2(3.0, 4.0);
out vec4 c;
void main() { c = vec4(x, v, 0.0); }
)");
    ASSERT_TRUE(s);
    Fragments f(0);
    f.run(*s);
    EXPECT_EQ(f.color(0, 0), 1.5f);
    EXPECT_EQ(f.color(1, 0), 3.0f);
    EXPECT_EQ(f.color(2, 0), 4.0f);
    float seven = 7.0f;
    s->setUniform("x", &seven, 1);
    f.run(*s);
    EXPECT_EQ(f.color(0, 0), 7.0f);
}

TEST(ShaderFront, RecordingOneLaneWithLinesAndLoopIterations) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    float sum = a;
    for (int i = 0; i < 3; ++i) {
        sum = sum * 2.0;
    }
    if (a > 4.0) sum = -1.0;
    c = vec4(sum);
}
)");
    ASSERT_TRUE(s);
    Fragments f(1);
    for (int l = 0; l < kLanes; ++l) f.slots[0][l] = float(l);
    ShaderRecord record;
    s->runFragmentsRecorded(f.in, f.out, 3, record);  // lane 3: a = 3
    // By hand: sum = 3 (line 5); i = 0, 1, 2 with sum = 6, 12, 24 (line 7) and
    // i++ (line 6); a > 4 is false in lane 3, so line 9 records nothing; c (line 10).
    std::vector<std::string> sums;
    std::vector<double> sumValues;
    std::vector<std::vector<int>> iterations;
    for (const ShaderValueRecord& r : record.values)
        if (r.name == "sum") {
            sumValues.push_back(r.values.at(0));
            iterations.push_back(r.loopIterations);
            EXPECT_EQ(r.type, "float");
            EXPECT_TRUE(r.line == 5 || r.line == 7) << r.line;
        }
    EXPECT_EQ(sumValues, (std::vector<double>{3, 6, 12, 24}));
    EXPECT_EQ(iterations, (std::vector<std::vector<int>>{{}, {0}, {1}, {2}}));
    const ShaderValueRecord& last = record.values.back();
    EXPECT_EQ(last.name, "c");
    EXPECT_EQ(last.type, "vec4");
    EXPECT_EQ(last.line, 10);
    EXPECT_EQ(last.values, (std::vector<double>{24, 24, 24, 24}));

    ShaderRecord lane6;
    s->runFragmentsRecorded(f.in, f.out, 6, lane6);  // a = 6 > 4: line 9 assigns −1
    EXPECT_EQ(lane6.values.back().values[0], -1.0);
    bool sawLine9 = false;
    for (const ShaderValueRecord& r : lane6.values) sawLine9 |= r.line == 9 && r.values[0] == -1.0;
    EXPECT_TRUE(sawLine9);
    // Unrecorded runs give the same colours.
    Fragments g(1);
    g.slots = f.slots;
    g.in.varyings = g.slots.data();
    g.run(*s);
    for (int l = 0; l < kLanes; ++l) EXPECT_EQ(g.color(0, l), f.color(0, l));
}

// Issue 14 item 2 (the line view): a struct member assigned is recorded as
// "s.a" (a member of a whole variable only), each record names its enclosing
// loops by their statement's line, and a discard the lane executes is a record
// of its own at the discard's line. By hand for lane 2 (a = 2): s.a = 2 on
// line 7; s.b = (i, j) on line 10, inside the loops of lines 8 and 9, four
// times; a < 3, so the discard on line 12 runs.
TEST(ShaderFront, RecordingStructMembersLoopSitesAndDiscard) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
struct S { float a; vec2 b; };
void main() {
    S s;
    s.a = a;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            s.b = vec2(float(i), float(j));
    c = vec4(s.a, s.b, 1.0);
    if (a < 3.0) discard;
}
)");
    ASSERT_TRUE(s);
    Fragments f(1);
    for (int l = 0; l < kLanes; ++l) f.slots[0][l] = float(l);
    ShaderRecord record;
    s->runFragmentsRecorded(f.in, f.out, 2, record);
    std::vector<std::vector<double>> b;
    bool sawA = false, sawDiscard = false;
    for (const ShaderValueRecord& r : record.values) {
        if (r.name == "s.a") {
            sawA = true;
            EXPECT_EQ(r.line, 7);
            EXPECT_EQ(r.type, "float");
            EXPECT_EQ(r.values, std::vector<double>{2.0});
        }
        if (r.name == "s.b") {
            EXPECT_EQ(r.line, 10);
            EXPECT_EQ(r.type, "vec2");
            EXPECT_EQ(r.loopLines, (std::vector<int>{8, 9}));
            EXPECT_EQ(r.loopPieces.size(), 2u);
            b.push_back(r.values);
        }
        if (r.name == kDiscardRecordName) {
            sawDiscard = true;
            EXPECT_EQ(r.line, 12);
            EXPECT_EQ(r.values, std::vector<double>{1.0});
        }
    }
    EXPECT_TRUE(sawA);
    EXPECT_TRUE(sawDiscard);
    EXPECT_EQ(b, (std::vector<std::vector<double>>{{0, 0}, {0, 1}, {1, 0}, {1, 1}}));
    EXPECT_TRUE(f.out.discarded[2] != 0);
    ShaderRecord lane5;  // a = 5: no discard, so no such record
    s->runFragmentsRecorded(f.in, f.out, 5, lane5);
    for (const ShaderValueRecord& r : lane5.values) EXPECT_NE(r.name, kDiscardRecordName);
}

// A vertex shader's outputs fed to the fragment shader as drawWithShaders
// would for a flat varying: every lane gets the provoking vertex's slots.
static void feedFlat(const pl::ShaderVertexOutput& v, Fragments& f) {
    for (size_t k = 0; k < v.varyings.size(); ++k)
        for (int l = 0; l < kLanes; ++l) f.slots[k][l] = v.varyings[k];
}

TEST(ShaderFront, DoubleVaryingsTravelAsTheirBits) {
    // 1 + 2^-40 is a double but no float (24-bit significand): sent through a
    // float it would arrive as 1 and d.y − 1 would be 0. GLSL 4.00 §4.3.4:
    // double inputs of a fragment shader are flat.
    auto s = build(R"(#version 400
flat in dvec3 d;
flat in double e[2];
out vec4 c;
void main() { c = vec4(float((d.y - 1.0LF) * 1099511627776.0LF), float(d.x), float(e[1]), float(d.z + e[0])); }
)",
                   R"(#version 400
in vec4 p;
flat out dvec3 d;
flat out double e[2];
void main() { gl_Position = p; d = dvec3(-0.1LF, 1.0LF + 1.0LF / 1099511627776.0LF, 3.0LF); e[0] = 4.0LF; e[1] = 0.5LF; }
)");
    ASSERT_TRUE(s);
    const pl::VaryingLayout& layout = s->varyingLayout();
    ASSERT_EQ(layout.slots.size(), 3u);
    EXPECT_EQ(layout.slots[0].components, 6);  // three doubles, two 32-bit slots each
    EXPECT_TRUE(layout.slots[0].isInteger);    // copied, never interpolated
    EXPECT_EQ(layout.slots[1].name, "e[0]");
    EXPECT_EQ(layout.floatCount, 10);
    pl::ShaderVertexInput in;
    pl::ShaderVertexOutput out;
    s->runVertices(&in, 1, &out);
    ASSERT_EQ(out.varyings.size(), 10u);
    // −0.1 is 0xBFB999999999999A (IEEE 754 binary64), low word first.
    uint32_t words[2];
    std::memcpy(words, &out.varyings[0], 8);
    EXPECT_EQ(words[0], 0x9999999Au);
    EXPECT_EQ(words[1], 0xBFB99999u);
    Fragments f(layout.floatCount);
    feedFlat(out, f);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        EXPECT_EQ(f.color(0, l), 1.0f);
        EXPECT_EQ(f.color(1, l), -0.1f);  // float(−0.1 as a double) rounds to the float nearest 0.1, negated
        EXPECT_EQ(f.color(2, l), 0.5f);
        EXPECT_EQ(f.color(3, l), 7.0f);
    }
}

TEST(ShaderFront, VaryingsMatchByLocationWhenNamesDiffer) {
    // GL 4.6 §7.4.1: with layout(location) on both sides the interface matches
    // by location (piglit's SSO tests use it inside one linked program).
    auto s = build(R"(#version 410
layout(location = 2) in vec2 there;
layout(location = 0) in float first;
out vec4 c;
void main() { c = vec4(there, first, 1.0); }
)",
                   R"(#version 410
in vec4 p;
layout(location = 0) out float one;
layout(location = 2) out vec2 here;
void main() { gl_Position = p; one = 0.75; here = vec2(0.25, 0.5); }
)");
    ASSERT_TRUE(s);
    pl::ShaderVertexInput in;
    pl::ShaderVertexOutput out;
    s->runVertices(&in, 1, &out);
    ASSERT_EQ(out.varyings.size(), 3u);  // fragment inputs in declaration order: there.xy, first
    EXPECT_EQ(out.varyings[0], 0.25f);
    EXPECT_EQ(out.varyings[1], 0.5f);
    EXPECT_EQ(out.varyings[2], 0.75f);
}

TEST(ShaderFront, ArraysOfArraysByTheExtensionBelow430) {
    // glslang knows arrays of arrays only from #version 430; a 4.00 shader that
    // enables GL_ARB_arrays_of_arrays is compiled as 4.30 (glsl_front_end.cpp).
    auto s = build(R"(#version 400
#extension GL_ARB_arrays_of_arrays: require
flat in int k;
out vec4 c;
void main() {
    float a[2][3] = float[2][3](float[3](1.0, 2.0, 3.0), float[3](4.0, 5.0, 6.0));
    c = vec4(a[1][k], a[0][2], 0.0, 1.0);
}
)",
                   "#version 400\nin vec4 p;\nflat out int k;\nvoid main() { gl_Position = p; k = 1; }\n");
    ASSERT_TRUE(s);
    Fragments f(s->varyingLayout().floatCount);
    for (int l = 0; l < kLanes; ++l) f.setInt(0, l, l % 3);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        EXPECT_EQ(f.color(0, l), 4.0f + float(l % 3));
        EXPECT_EQ(f.color(1, l), 3.0f);
    }
    // Without the extension a 4.00 shader keeps glslang's error, as GL gives one.
    std::string error;
    EXPECT_FALSE(build("#version 400\nout vec4 c;\nvoid main() { float a[2][2]; a[0][0] = 1.0; c = vec4(a[0][0]); }\n",
                       kPassVertex, &error));
    EXPECT_NE(error.find("arrays of arrays"), std::string::npos) << error;
}

TEST(ShaderFront, ColorQualifierRuleOnlyForStaticallyUsedColours) {
    // GLSL 1.30 §4.3.7: gl_Color redeclared `smooth` needs the gl_FrontColor the
    // vertex shader writes redeclared `smooth` too — no qualifier is not the
    // same — but only for variables statically used in the program.
    const std::string writesFront = "#version 130\nvoid main() { gl_Position = vec4(0); gl_FrontColor = vec4(1); }\n";
    const std::string smoothFront =
        "#version 130\nsmooth out vec4 gl_FrontColor;\nvoid main() { gl_Position = vec4(0); gl_FrontColor = vec4(1); }\n";
    const std::string readsSmooth = "#version 130\nsmooth in vec4 gl_Color;\nout vec4 c;\nvoid main() { c = gl_Color; }\n";
    const std::string unusedFlat = "#version 130\nflat in vec4 gl_Color;\nout vec4 c;\nvoid main() { c = vec4(0); }\n";
    std::string error;
    EXPECT_FALSE(build(readsSmooth, writesFront, &error));
    EXPECT_NE(error.find("gl_FrontColor is unqualified but gl_Color is smooth"), std::string::npos) << error;
    EXPECT_TRUE(build(readsSmooth, smoothFront));
    // gl_Color not used: no requirement, whatever the qualifiers say.
    EXPECT_TRUE(build(unusedFlat, smoothFront));
    // A smooth in a comment is no redeclaration.
    EXPECT_FALSE(build(readsSmooth, "#version 130\n// smooth out vec4 gl_FrontColor;\n" + writesFront.substr(13), &error));
}
