#pragma once
// The compatibility profile's built-in state uniforms as a context starts them
// (gl_LightSource[i], gl_FrontMaterial, gl_Fog, gl_Point, gl_DepthRange …),
// for the interpreter to start its uniforms from what GL's shaders read.
#include <string>
#include <vector>

namespace pl::shader {

// The initial components of the built-in uniform leaf `name` (as reflection
// names it: "gl_LightSource[3].diffuse", "gl_DepthRange.far"), or empty when it
// starts as zeros (or is not a state variable). Matrices are not here: they
// start as identities.
std::vector<double> initialStateValue(const std::string& name);

}  // namespace pl::shader
