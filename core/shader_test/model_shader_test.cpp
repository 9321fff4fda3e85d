#include "shader_test/model_shader_test.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include "framebuffer_formats.h"

namespace pl::shadertest {

std::vector<uint32_t> triangleIndices(DrawMode mode, int count) {
    std::vector<uint32_t> indices;
    if (count < 3) return indices;
    switch (mode) {
    case DrawMode::Triangles:
        for (int i = 0; i + 2 < count; i += 3) indices.insert(indices.end(), {uint32_t(i), uint32_t(i + 1), uint32_t(i + 2)});
        break;
    case DrawMode::TriangleStrip:
        for (int i = 0; i + 2 < count; ++i) {
            if (i % 2 == 0) indices.insert(indices.end(), {uint32_t(i), uint32_t(i + 1), uint32_t(i + 2)});
            else indices.insert(indices.end(), {uint32_t(i + 1), uint32_t(i), uint32_t(i + 2)});
        }
        break;
    case DrawMode::TriangleFan:
        for (int i = 0; i + 2 < count; ++i) indices.insert(indices.end(), {0u, uint32_t(i + 1), uint32_t(i + 2)});
        break;
    }
    return indices;
}

ModelShaderTestEngine::ModelShaderTestEngine(ModelShaderSeam seam, EngineCapabilities caps)
    : seam_(std::move(seam)), caps_(std::move(caps)) {}

namespace {

UniformValue matrixValue(const glm::mat4& m) {
    UniformValue v;
    v.base = UniformBase::Float;
    v.columns = v.rows = 4;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) v.floats.push_back(m[c][r]);
    return v;
}

float bitsAsFloat(uint32_t bits) {
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
}

// A vertex with GL's current attribute value (0, 0, 0, 1) in every location.
// A vertex with no array for an attribute: the generic attributes' current
// value (0,0,0,1) and, for gl_Color, the current colour (1,1,1,1) (GL 4.6
// compat §10.2.2 and its table 23.7 of initial state).
ShaderVertexInput defaultVertex(int index, int colorLocation) {
    ShaderVertexInput v;
    v.attributes.fill(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    if (colorLocation >= 0 && colorLocation < kMaxVertexAttributes) v.attributes[colorLocation] = glm::vec4(1.0f);
    v.vertexId = index;
    return v;
}

}  // namespace

ShaderTestEngine::Build ModelShaderTestEngine::begin(const ShaderTest& test) {
    skipReason_.clear();
    test_ = &test;
    depthTest_ = false;
    if (!seam_.linked()) return {BuildOutcome::Skipped, kModelNotLinkedReason};
    if (std::string unmet = unmetRequirement(test.require, caps_); !unmet.empty())
        return {BuildOutcome::Skipped, unmet};
    ShaderPairSource source = pairSource(test);
    ModelCompileResult compiled = seam_.compile(source);
    if (compiled.compileError) return {BuildOutcome::CompileFailed, compiled.compileError->message()};
    if (compiled.linkError) return {BuildOutcome::LinkFailed, compiled.linkError->message()};
    if (!compiled.program) return {BuildOutcome::EngineError, "the interpreter returned no program and no error"};
    program_ = std::move(compiled.program);
    frame_.resize(test.require.width, test.require.height);
    if (source.compatibilityProfile) {
        // The fixed-function matrices start as identities (GL 4.6 compat §12.1.1).
        for (const char* name : {"gl_ModelViewMatrix", "gl_ProjectionMatrix", "gl_ModelViewProjectionMatrix"})
            (void)program_->setUniform(name, matrixValue(glm::mat4(1.0f)));
    }
    return {BuildOutcome::Built, ""};
}

std::string ModelShaderTestEngine::setUniform(const Command& c) {
    if (!c.uniformName.empty() && std::isdigit(static_cast<unsigned char>(c.uniformName[0]))) {
        skipReason_ = "a uniform set by location (" + c.uniformName + ")";
        return "";
    }
    Status s = program_->setUniform(c.uniformName, c.uniform);
    return s ? "" : s.error->message();
}

void ModelShaderTestEngine::clear(bool color, const std::array<float, 4>& rgba, bool depth, double z) {
    if (color) {
        std::array<uint8_t, 4> bytes = unorm8FromColor(glm::vec4(rgba[0], rgba[1], rgba[2], rgba[3]));
        for (size_t i = 0; i < frame_.rgba8.size(); i += 4) std::memcpy(&frame_.rgba8[i], bytes.data(), 4);
    }
    if (depth && test_->require.depthBuffer) {
        float zc = float(z < 0.0 ? 0.0 : z > 1.0 ? 1.0 : z);  // glClearDepth clamps to [0, 1]
        std::fill(frame_.depth24.begin(), frame_.depth24.end(), depth24FromWindowZ(zc));
    }
}

std::string ModelShaderTestEngine::draw(ShaderDrawCall call) {
    RenderSettings settings;
    settings.width = frame_.width;
    settings.height = frame_.height;
    // Without a depth buffer (no "depthbuffer" in [require]) the depth test
    // passes everything, as on a window without one (GL 4.6 §14.9.4).
    settings.depthTest = depthTest_ && test_->require.depthBuffer;
    settings.cull = CullMode::None;
    settings.provoking = ProvokingVertex::Last;
    ShaderDrawState state;
    seam_.draw(call, *program_, state, settings, frame_);
    return "";
}

std::string ModelShaderTestEngine::drawRect(const std::array<float, 4>& r) {
    // piglit_draw_rect: (x, y), (x+w, y), (x, y+h), (x+w, y+h) at z 0, w 1, as
    // a triangle strip; to piglit_vertex if the program has it, else through
    // the fixed-function vertex array (gl_Vertex).
    int location = program_->attributeLocation("piglit_vertex");
    if (location < 0) location = program_->attributeLocation("gl_Vertex");
    const glm::vec4 corners[4] = {{r[0], r[1], 0, 1}, {r[0] + r[2], r[1], 0, 1}, {r[0], r[1] + r[3], 0, 1},
                                  {r[0] + r[2], r[1] + r[3], 0, 1}};
    ShaderDrawCall call;
    for (int i = 0; i < 4; ++i) {
        ShaderVertexInput v = defaultVertex(i, program_->attributeLocation("gl_Color"));
        if (location >= 0 && location < kMaxVertexAttributes) v.attributes[location] = corners[i];
        call.vertices.push_back(v);
    }
    call.indices = triangleIndices(DrawMode::TriangleStrip, 4);
    return draw(std::move(call));
}

std::string ModelShaderTestEngine::drawArrays(DrawMode mode, int first, int count) {
    const VertexData& data = *test_->vertexData;
    ShaderDrawCall call;
    // Each column's attribute location: a number, or the program's attribute.
    std::vector<int> locations;
    for (const VertexColumn& c : data.columns) {
        int location = std::isdigit(static_cast<unsigned char>(c.name[0])) ? std::atoi(c.name.c_str())
                                                                            : program_->attributeLocation(c.name);
        if (location < 0) return "vertex data column '" + c.name + "' is not an active attribute";
        // piglit-vbo.cpp: index + matrix column + array index · columns; a double
        // column of 3 or 4 components takes two locations (GL 4.6 §11.1.1).
        const int perColumn = c.glslBase == UniformBase::Double && c.rows > 2 ? 2 : 1;
        location += (c.matrixColumn + c.arrayIndex * c.cols) * perColumn;
        if (location >= kMaxVertexAttributes)
            return "vertex data column '" + c.name + "' lands at location " + std::to_string(location);
        locations.push_back(location);
    }
    for (int i = first; i < first + count; ++i) {
        ShaderVertexInput v = defaultVertex(i, program_->attributeLocation("gl_Color"));
        const std::vector<double>& row = data.values[size_t(i)];
        size_t k = 0;
        for (size_t col = 0; col < data.columns.size(); ++col) {
            const VertexColumn& c = data.columns[col];
            glm::vec4& a = v.attributes[size_t(locations[col])];
            if (c.glslBase == UniformBase::Double) {
                // Each double's bits in two slots, low word first (shader_executor.h).
                for (int n = 0; n < c.rows; ++n, ++k) {
                    const size_t location = size_t(locations[col] + n / 2);
                    if (location >= size_t(kMaxVertexAttributes)) continue;
                    if (n % 2 == 0) v.attributes[location] = glm::vec4(0.0f);
                    std::memcpy(&v.attributes[location][(n % 2) * 2], &row[k], 8);
                }
                continue;
            }
            if (c.glslBase != UniformBase::Float) a.w = bitsAsFloat(1u);  // an integer attribute's default w is 1
            for (int n = 0; n < c.rows; ++n, ++k) {
                double value = row[k];
                if (c.glslBase == UniformBase::Float) a[n] = float(value);  // glVertexAttribPointer, not normalized
                else if (c.glslBase == UniformBase::Int) a[n] = bitsAsFloat(uint32_t(int32_t(value)));
                else a[n] = bitsAsFloat(uint32_t(value));
            }
        }
        call.vertices.push_back(v);
    }
    call.indices = triangleIndices(mode, count);
    return draw(std::move(call));
}

std::string ModelShaderTestEngine::ortho(double left, double right, double bottom, double top) {
    if (!pairSource(*test_).compatibilityProfile) {
        skipReason_ = "ortho needs the compatibility profile's matrices";
        return "";
    }
    // piglit_gen_ortho_projection: glOrtho(l, r, b, t, −1, 1) on an identity
    // projection, modelview identity (GL 4.6 compat §12.1.1, glOrtho).
    glm::mat4 projection = glm::ortho(float(left), float(right), float(bottom), float(top), -1.0f, 1.0f);
    (void)program_->setUniform("gl_ProjectionMatrix", matrixValue(projection));
    (void)program_->setUniform("gl_ModelViewMatrix", matrixValue(glm::mat4(1.0f)));
    (void)program_->setUniform("gl_ModelViewProjectionMatrix", matrixValue(projection));
    return "";
}

ColorImage ModelShaderTestEngine::readColor() {
    ColorImage image;
    image.width = frame_.width;
    image.height = frame_.height;
    image.rgba8.assign(frame_.rgba8.begin(), frame_.rgba8.end());
    return image;
}

void ModelShaderTestEngine::end() {
    program_.reset();
    test_ = nullptr;
}

}  // namespace pl::shadertest
