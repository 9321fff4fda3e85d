// probe.glsl — the fragment probe: for one picked pixel, every fragment that
// reaches it writes what the fragment shader received and computed into a
// buffer the GL engine reads back (core/gl/gl_probe.cpp), in a pass of its own
// after the frame is drawn without it. Without PROBE every
// hook below is an empty macro, so the shaders compile exactly as if it were
// not there.
//
// The hooks, in the order lit.vert / lit.frag / shading.glsl call them:
//   PROBE_VERTEX()        vertex stage: barycentric helper outputs
//   PROBE_BEGIN()         fragment stage: at the pixel claim a slot (gl_FragCoord, ids,
//                         varyings); in a count draw count the fragment and return
// With PROBE_COUNT_ONLY instead of PROBE, PROBE_BEGIN() ends every fragment: the
// engine counts the frame's fragments with an occlusion query over that program.
//   PROBE_SURFACE(X, n, v, albedo)
//   PROBE_LIGHT(i, Y, phi, l, dist, b, nDotL, h, r, cosine, diffuse, specular, spot, window)
//   PROBE_OUTPUT(emissive, exposure)
//   PROBE_END(color)      the final colour, before conversion to unorm
//
// Layout: std430 with every value in a vec4 slot, so that no vec3 alignment
// rule (std430 §7.6.2.2: a vec3 aligns to 16 bytes) can shift a field between
// GLSL and the C++ mirror in gl_probe.cpp.

#ifdef PROBE

#ifdef STAGE_VERTEX
// Barycentrics the engine cannot read from GL directly: each corner of a
// triangle outputs one unit vector, so interpolation hands the fragment the
// weights of its three vertices — linearly in window space (eq. 14.10) and
// perspective-correct (eq. 14.9). The probe pass draws de-indexed triangles
// (vertex 3k+j is corner j of triangle k), so gl_VertexID % 3 is the corner.
noperspective out vec3 probeBaryScreen;
smooth out vec3 probeBaryPerspective;
void probeVertex() {
    int corner = gl_VertexID % 3;
    vec3 unit = vec3(corner == 0, corner == 1, corner == 2);
    probeBaryScreen = unit;
    probeBaryPerspective = unit;
}
#define PROBE_VERTEX() probeVertex()
#define PROBE_BEGIN()
#define PROBE_SURFACE(X, n, v, albedo)
#define PROBE_OUTPUT(emissive, exposure)
#define PROBE_END(color)
#endif  // STAGE_VERTEX

#ifdef STAGE_FRAGMENT
noperspective in vec3 probeBaryScreen;
smooth in vec3 probeBaryPerspective;

const int PROBE_MAX_LIGHTS = 8;  // = MAX_LIGHTS in shading.glsl

struct ProbeLight {
    vec4 Y;         // light position
    vec4 phi;       // φ
    vec4 l;         // unit vector towards the light
    vec4 beta;      // β = φ / (4π d²)
    vec4 h;
    vec4 r;
    vec4 scalars;   // (d, n·l, specular cosine, 0)
    vec4 diffuse;
    vec4 specular;
    vec4 factors;   // (spot factor, range window, lightType, 0)
};

struct ProbeFragment {
    vec4 fragCoord;      // gl_FragCoord
    ivec4 ids;           // (gl_PrimitiveID, gl_FrontFacing, mesh, surface recorded)
    ivec4 counts;        // (lightCount, 0, 0, 0)
    vec4 varyings[5];    // posWorld, normalWorld, color, uv, shadedColor as received
    vec4 baryScreen;
    vec4 baryPerspective;
    vec4 surface[5];     // X, n, v, albedo, ambient
    vec4 color;          // final colour
    ProbeLight lights[PROBE_MAX_LIGHTS];
    vec4 emission;       // (emissive, exposure)
};

layout(std430, binding = 0) buffer ProbeFragments {
    uvec4 header;  // x: fragments that reached the pixel (may exceed the capacity)
    ProbeFragment fragments[PROBE_CAPACITY];
} probe;

// Fragments each primitive at the pixel produced over the whole frame, counted
// by the engine's count draws (gl_engine.cpp): each such triangle drawn alone,
// with probeCounting on. With side effects in the shader every rasterized
// fragment runs it (no early depth test unless the shader asks for one), so
// this counts what the rasterizer produced.
layout(std430, binding = 1) buffer ProbePrimitiveCounts {
    uint fragmentsPerPrimitive[];
} probeCounts;

uniform ivec2 probePixel;        // GL window coordinates
uniform int probeMesh;           // index of the mesh being drawn
uniform uint probePrimitiveBase; // the counter of the draw's first triangle
uniform bool probeCounting;      // a count draw: count the fragment and end (the pixel's pass: record)

int probeSlot = -1;  // this invocation's slot, −1 when not at the probed pixel

void probeBegin(vec3 posWorld_, vec3 normalWorld_, vec4 color_, vec2 uv_, vec3 shadedColor_) {
    if (probeCounting) {
        atomicAdd(probeCounts.fragmentsPerPrimitive[probePrimitiveBase + uint(gl_PrimitiveID)], 1u);
        return;
    }
    // gl_FragCoord.xy is the pixel centre (i + 0.5, j + 0.5), §15.2.2.
    if (ivec2(gl_FragCoord.xy) != probePixel) return;
    // Fragments of one pixel may run in any order: an atomic counter gives
    // each a slot, and the engine sorts them back into draw order.
    uint slot = atomicAdd(probe.header.x, 1u);
    if (slot >= uint(PROBE_CAPACITY)) return;
    probeSlot = int(slot);
    probe.fragments[slot].fragCoord = gl_FragCoord;
    probe.fragments[slot].ids = ivec4(gl_PrimitiveID, gl_FrontFacing ? 1 : 0, probeMesh, 0);
    probe.fragments[slot].counts = ivec4(0);
    probe.fragments[slot].varyings[0] = vec4(posWorld_, 0.0);
    probe.fragments[slot].varyings[1] = vec4(normalWorld_, 0.0);
    probe.fragments[slot].varyings[2] = color_;
    probe.fragments[slot].varyings[3] = vec4(uv_, 0.0, 0.0);
    probe.fragments[slot].varyings[4] = vec4(shadedColor_, 0.0);
    probe.fragments[slot].baryScreen = vec4(probeBaryScreen, 0.0);
    probe.fragments[slot].baryPerspective = vec4(probeBaryPerspective, 0.0);
}

// lightCount_ and ambient_ are passed in: shading.glsl, which declares the
// uniforms, comes after this file.
void probeSurface(vec3 X, vec3 n, vec3 v, vec3 albedo, int lightCount_, vec3 ambient_) {
    if (probeSlot < 0) return;
    probe.fragments[probeSlot].ids.w = 1;
    probe.fragments[probeSlot].counts.x = lightCount_;
    probe.fragments[probeSlot].surface[0] = vec4(X, 0.0);
    probe.fragments[probeSlot].surface[1] = vec4(n, 0.0);
    probe.fragments[probeSlot].surface[2] = vec4(v, 0.0);
    probe.fragments[probeSlot].surface[3] = vec4(albedo, 0.0);
    probe.fragments[probeSlot].surface[4] = vec4(ambient_, 0.0);
}

void probeLight(int i, vec3 Y, vec3 phi, vec3 l, float dist, vec3 b, float nDotL, vec3 h, vec3 r,
                float cosine, vec3 diffuse, vec3 specular, float spot, float window, int type) {
    if (probeSlot < 0 || i >= PROBE_MAX_LIGHTS) return;
    probe.fragments[probeSlot].lights[i].Y = vec4(Y, 0.0);
    probe.fragments[probeSlot].lights[i].phi = vec4(phi, 0.0);
    probe.fragments[probeSlot].lights[i].l = vec4(l, 0.0);
    probe.fragments[probeSlot].lights[i].beta = vec4(b, 0.0);
    probe.fragments[probeSlot].lights[i].h = vec4(h, 0.0);
    probe.fragments[probeSlot].lights[i].r = vec4(r, 0.0);
    probe.fragments[probeSlot].lights[i].scalars = vec4(dist, nDotL, cosine, 0.0);
    probe.fragments[probeSlot].lights[i].diffuse = vec4(diffuse, 0.0);
    probe.fragments[probeSlot].lights[i].specular = vec4(specular, 0.0);
    probe.fragments[probeSlot].lights[i].factors = vec4(spot, window, float(type), 0.0);
}

void probeOutput(vec3 emissive_, float exposure_) {
    if (probeSlot < 0) return;
    probe.fragments[probeSlot].emission = vec4(emissive_, exposure_);
}

void probeEnd(vec4 color_) {
    if (probeSlot < 0) return;
    probe.fragments[probeSlot].color = color_;
}

// The pixel's pass draws the frame's triangles again with nothing written but
// these buffers, scissored to the probed pixel's 2×2 quad (gl_engine.cpp): the
// whole quad shades, so the pixel's derivatives (texture()'s λ) come from the
// same neighbours as in the frame's draw. The count draws end after counting.

#define PROBE_VERTEX()
#define PROBE_BEGIN()                                                   \
    probeBegin(posWorld, normalWorld, color, uv, shadedColor);          \
    if (probeCounting) return
#define PROBE_SURFACE(X, n, v, albedo) probeSurface(X, n, v, albedo, lightCount, ambient)
#define PROBE_LIGHT(i, Y, phi, l, dist, b, nDotL, h, r, cosine, diffuse, specular, spot, window) \
    probeLight(i, Y, phi, l, dist, b, nDotL, h, r, cosine, diffuse, specular, spot, window, lightType[i])
#define PROBE_OUTPUT(emissive, exposure) probeOutput(emissive, exposure)
#define PROBE_END(color) probeEnd(color)
#endif  // STAGE_FRAGMENT

#elif defined(PROBE_COUNT_ONLY)  // the engine's fragment count: every fragment ends at once

#define PROBE_VERTEX()
#ifdef STAGE_FRAGMENT
#define PROBE_BEGIN() return
#else
#define PROBE_BEGIN()
#endif
#define PROBE_SURFACE(X, n, v, albedo)
#define PROBE_OUTPUT(emissive, exposure)
#define PROBE_END(color)

#else  // no probe: every hook compiles to nothing

#define PROBE_VERTEX()
#define PROBE_BEGIN()
#define PROBE_SURFACE(X, n, v, albedo)
#define PROBE_OUTPUT(emissive, exposure)
#define PROBE_END(color)

#endif  // PROBE
