// Internal to core/gl: the OSMesa calls, kept in gl_context_osmesa.cpp because
// <GL/osmesa.h> pulls in <GL/gl.h>, whose declarations clash with glad's.
#pragma once
#include <string>

#include "gl/gl_context.h"

namespace pl::osmesa {

struct Context;  // an OSMesa context and the small colour buffer it is bound to

// A GL 4.5 context (core profile, or compatibility for piglit's shader tests
// that use gl_Vertex, gl_FragColor …), or nullptr with `error` filled.
Context* create(std::string& error, bool compatibility = false);
void destroy(Context* context);
bool makeCurrent(Context* context);
GlProcLoader procLoader();  // OSMesaGetProcAddress

}  // namespace pl::osmesa
