#include "render_settings.h"

namespace pl {

namespace {
template <class E, size_t N>
std::optional<E> parseName(const std::string& text, const char* const (&names)[N]) {
    for (size_t i = 0; i < N; ++i)
        if (text == names[i]) return static_cast<E>(i);
    return std::nullopt;
}
const char* const kVaryingNames[] = {"posWorld", "normalWorld", "color", "uv", "shadedColor"};
const char* const kQualifierNames[] = {"smooth", "noperspective", "flat"};
const char* const kBrdfNames[] = {"lambert", "phong", "blinn-phong", "blinn-phong-notes"};
const char* const kShadingRateNames[] = {"per-fragment", "per-vertex"};
const char* const kCullNames[] = {"none", "back", "front"};
}  // namespace

const char* varyingName(Varying v) { return kVaryingNames[int(v)]; }
const char* qualifierName(Qualifier q) { return kQualifierNames[int(q)]; }
const char* brdfName(Brdf b) { return kBrdfNames[int(b)]; }
const char* shadingRateName(ShadingRate s) { return kShadingRateNames[int(s)]; }
const char* cullModeName(CullMode c) { return kCullNames[int(c)]; }

std::optional<Qualifier> parseQualifier(const std::string& t) { return parseName<Qualifier>(t, kQualifierNames); }
std::optional<Brdf> parseBrdf(const std::string& t) { return parseName<Brdf>(t, kBrdfNames); }
std::optional<ShadingRate> parseShadingRate(const std::string& t) {
    return parseName<ShadingRate>(t, kShadingRateNames);
}
std::optional<CullMode> parseCullMode(const std::string& t) { return parseName<CullMode>(t, kCullNames); }

}  // namespace pl
