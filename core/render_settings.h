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

    // Model-engine worker threads; 0 = one per core. Output never depends on it.
    int threads = 0;

    Qualifier qualifier(Varying v) const { return qualifiers[static_cast<int>(v)]; }
    void setAllQualifiers(Qualifier q) { qualifiers.fill(q); }
};

}  // namespace pl
