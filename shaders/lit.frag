// lit.frag — the fragment shader (core/model/stage6_fragment.cpp is its CPU twin).
// Per-fragment shading with the BRDF chosen by the uniform brdf; with GOURAUD
// the colour was computed per vertex and arrives interpolated in shadedColor.
// Prepended as for lit.vert; probe.glsl's hooks record values only when PROBE is
// defined (a pixel is probed) and are empty macros otherwise.

QUALIFIER_posWorld in vec3 posWorld;
QUALIFIER_normalWorld in vec3 normalWorld;
QUALIFIER_color in vec4 color;
QUALIFIER_uv in vec2 uv;
QUALIFIER_shadedColor in vec3 shadedColor;

layout(location = 0) out vec4 fragColor;

// glTF's baseColorTexture (core/texture; the model samples it with
// core/texture/sampler.cpp): C_d is multiplied by its rgb at uv. The texture is
// sRGB (GL_SRGB8_ALPHA8), so texture() returns linear values. Sampled only when
// bound; the condition is uniform, so the quad's derivatives are all there.
uniform bool hasBaseColorTexture;
layout(binding = 0) uniform sampler2D baseColorTexture;

// glTF's emission (emissiveFactor · KHR_materials_emissive_strength), added to
// L_o; then the exposure maps L_o to the screen, the colour's last step here.
uniform vec3 emissive;
uniform float exposure;
// glTF's material alpha (core/scene/scene.h, Material): the glTF 2.0 §3.9.4
// modes, the Material::AlphaMode values. doubleSided: a back face is lit with
// its normal flipped (§3.9.5).
const int ALPHA_OPAQUE = 0;
const int ALPHA_MASK = 1;
const int ALPHA_BLEND = 2;
uniform int alphaMode;
uniform float alphaCutoff;
uniform float baseAlpha;  // baseColorFactor.a
uniform bool doubleSided;

void main() {
    PROBE_BEGIN();
    // alpha = baseColorFactor.a · vertex colour a (· texture a, below).
    float alphaValue = baseAlpha * color.a;
#ifdef GOURAUD
    vec3 radiance = shadedColor;
#else
    vec3 v0 = eyeWorld - posWorld;
    vec3 normal = doubleSided && !gl_FrontFacing ? -normalWorld : normalWorld;
    vec3 n = safeNormalize(normal, safeNormalize(v0, vec3(0.0, 0.0, 1.0)));
    vec3 v = safeNormalize(v0, n);
    vec3 albedo = albedoAt(uv, color.rgb);
    if (hasBaseColorTexture) {
        vec4 texel = texture(baseColorTexture, uv);
        albedo *= texel.rgb;
        alphaValue *= texel.a;
    }
    PROBE_SURFACE(posWorld, n, v, albedo);
    vec3 radiance = shadePoint(posWorld, n, v, albedo);
#endif
    radiance += emissive;
    PROBE_OUTPUT(emissive, exposure);
    // The exposure maps L_o to the screen: the colour's last step here.
    vec3 exposed = radiance * exposure;
    // The probe sees the alpha before the mask test, so a discarded fragment
    // is still recorded (its alpha says why).
    PROBE_END(vec4(exposed, alphaValue));
    // MASK: the fragment is discarded and never reaches the depth test (§15.2).
    if (alphaMode == ALPHA_MASK && alphaValue < alphaCutoff) discard;
    // Only BLEND carries alpha to the output stage's blending; the rest write 1.
    fragColor = vec4(exposed, alphaMode == ALPHA_BLEND ? alphaValue : 1.0);
}
