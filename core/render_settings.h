// How a frame is drawn: the GL state both engines share (viewport, depth range,
// culling, provoking vertex, interpolation qualifiers) and the model-only method
// settings that speed/accuracy studies vary. Methods are parameters, not forks.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace pl {

// GLSL interpolation qualifiers (GL 4.6 §14.6.1, eq. 14.9 and 14.10; §13.6 for flat).
enum class Qualifier : uint8_t { Smooth, NoPerspective, Flat };

// The outputs of the vertex shader besides gl_Position, in shader order. The
// names are the GLSL names in shaders/lit.vert.
enum class Varying : uint8_t { PosWorld, NormalWorld, Color, Uv, ShadedColor };
constexpr int kVaryingCount = 5;
constexpr std::array<int, kVaryingCount> kVaryingComponents{3, 3, 4, 2, 3};
constexpr std::array<int, kVaryingCount> kVaryingOffset{0, 3, 6, 10, 12};
constexpr int kVaryingFloats = 15;
const char* varyingName(Varying v);
const char* qualifierName(Qualifier q);
std::optional<Qualifier> parseQualifier(const std::string& text);

// The BRDF of the fragment shader. BlinnPhongNotes is the course notes' literal
// (h·v)^(4α); BlinnPhong is the usual (n·h)^(4α).
enum class Brdf : uint8_t { Lambert, Phong, BlinnPhong, BlinnPhongNotes };
const char* brdfName(Brdf b);
std::optional<Brdf> parseBrdf(const std::string& text);

// Per-fragment: the shading equation in the fragment shader. PerVertex (Gouraud):
// in the vertex shader, the colour interpolated.
enum class ShadingRate : uint8_t { PerFragment, PerVertex };
const char* shadingRateName(ShadingRate s);
std::optional<ShadingRate> parseShadingRate(const std::string& text);

enum class CullMode : uint8_t { None, Back, Front };
const char* cullModeName(CullMode c);
std::optional<CullMode> parseCullMode(const std::string& text);

// GL 4.6 §13.6, Table 13.2: which vertex a flat varying comes from.
enum class ProvokingVertex : uint8_t { Last, First };

// How a smooth varying is carried across a triangle (model only; GL always does
// eq. 14.9 per fragment). REFERENCE.md, "Perspective correction":
//   PerspectiveCorrect: eq. 14.9 at every fragment (one divide per pixel);
//   Affine:             eq. 14.10 for smooth varyings too (no divide: wrong under perspective);
//   SpanSubdivided:     eq. 14.9 at span anchors, the pixel centres of x0 = ⌊x/N⌋·N and
//                       x0 + N on the fragment's row, linear in between (Quake's trade-off).
enum class InterpolationMethod : uint8_t { PerspectiveCorrect, Affine, SpanSubdivided };
// The arithmetic of stages 4–5 (barycentrics and interpolation): double, or float
// as a GPU would. Coverage is integer either way.
enum class Precision : uint8_t { Double, Float };

inline const char* interpolationMethodName(InterpolationMethod m) {
    switch (m) {
        case InterpolationMethod::PerspectiveCorrect: return "perspective";
        case InterpolationMethod::Affine: return "affine";
        case InterpolationMethod::SpanSubdivided: return "span";
    }
    return "?";
}
inline const char* precisionName(Precision p) { return p == Precision::Float ? "float" : "double"; }

// The range of RenderSettings::exposure (the CLI, lessons and the GUI check it).
constexpr float kMinExposure = 1e-6f;
constexpr float kMaxExposure = 1e6f;

struct RenderSettings {
    int width = 640;
    int height = 480;
    Brdf brdf = Brdf::BlinnPhong;
    ShadingRate shadingRate = ShadingRate::PerFragment;
    std::array<Qualifier, kVaryingCount> qualifiers{Qualifier::Smooth, Qualifier::Smooth, Qualifier::Smooth,
                                                    Qualifier::Smooth, Qualifier::Smooth};
    CullMode cull = CullMode::None;
    ProvokingVertex provoking = ProvokingVertex::Last;
    bool depthTest = true;
    float depthRangeNear = 0.0f;  // glDepthRange(n, f), §13.8
    float depthRangeFar = 1.0f;
    // The last step of the fragment shader's colour: fragColor.rgb = exposure · L_o
    // (the scene's radiance mapped to the screen; lessons and built-ins keep 1,
    // a glTF file with candela lights starts from Scene::exposure). 1e-6 … 1e6.
    float exposure = 1.0f;

    // Stage 7, output: encode rgb to sRGB on the way into the colour buffer
    // (GL_FRAMEBUFFER_SRGB with a GL_SRGB8_ALPHA8 buffer; GL 4.6 §17.3.7). On
    // for glTF files, off for built-in scenes and lessons unless they ask.
    bool srgbOutput = false;

    // Model-engine worker threads; 0 = one per core. Output never depends on it.
    int threads = 0;

    // Model-only methods, for the speed/accuracy study (core/study). The defaults
    // are what llvmpipe does, which the agreement tests hold the model to.
    InterpolationMethod interpolation = InterpolationMethod::PerspectiveCorrect;
    int spanLength = 16;                 // N of SpanSubdivided, in pixels (≥ 1)
    Precision precision = Precision::Double;
    int subpixelBits = 8;                // coverage grid 1/2^bits px (GL_SUBPIXEL_BITS; 4..16)

    Qualifier qualifier(Varying v) const { return qualifiers[static_cast<int>(v)]; }
    void setAllQualifiers(Qualifier q) { qualifiers.fill(q); }
};

}  // namespace pl
