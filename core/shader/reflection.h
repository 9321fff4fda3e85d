// Reflection: what a linked pair exposes to the outside, by GL's names —
// uniforms ("s.a", "arr[2]"), vertex attributes with locations, varyings
// matched vertex → fragment by name (GL 4.6 §11.1.2.1) with the fragment's
// interpolation qualifiers, fragment outputs by location.
#pragma once
#include <string>
#include <vector>

#include <cassert>

#include <glslang/Include/BaseTypes.h>

#include "render_settings.h"
#include "shader/lowering.h"

namespace pl::shader {

// One leaf: a scalar, vector or matrix (an array element and a struct member are leaves of their own).
struct ReflectedVariable {
    std::string name;            // GL's name: "color", "lights[1].position", "gl_FragData[2]"
    ValueShape shape;
    int firstRegister = 0;
    int location = -1;           // explicit layout(location), or −1
    bool locationDeclared = false;  // set by the interpreter for attributes: layout(location) given (GL 4.6 §11.1.1: binding it has no effect)
    Qualifier interpolation = Qualifier::Smooth;
    bool interpolationDeclared = false;  // written out (smooth/flat/noperspective), not the default
    glslang::TBuiltInVariable builtIn = glslang::EbvNone;
    bool staticallyUsed = true, written = true;  // the global's (GlobalSymbol)
};

// Every leaf of a global, in declaration order.
std::vector<ReflectedVariable> leavesOf(const GlobalSymbol& symbol);

}  // namespace pl::shader
