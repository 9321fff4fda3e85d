// Test support for tests/shader_builtins_*_test.cpp: values of any shape held
// as component lanes, and one call of the built-in table.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <vector>

#include "shader/builtins/builtin_functions.h"

namespace pl::shader::testing_support {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// A value of one shape; every lane starts as NaN garbage (all bits set), which
// no active lane may depend on.
struct Value {
    ValueShape shape;
    std::vector<ComponentLanes> components;
    explicit Value(ValueShape s) : shape(s), components(s.components()) {
        for (auto& c : components) std::memset(&c, 0xff, sizeof c);
    }
    BuiltinArgument arg() { return {shape, components.data()}; }
    float& f(int component, int lane) { return components[component].f[lane]; }
    double& d(int component, int lane) { return components[component].d[lane]; }
    int32_t& i(int component, int lane) { return components[component].i[lane]; }
    uint32_t& u(int component, int lane) { return components[component].u[lane]; }
};

inline ValueShape shapeOf(BasicType type, int rows = 1, int columns = 1) {
    return ValueShape{type, uint8_t(columns), uint8_t(rows)};
}

// A float vector: perLane[lane] = its components in that lane; lanes not given stay NaN.
inline Value floatVec(int rows, std::initializer_list<std::vector<float>> perLane) {
    Value v(shapeOf(BasicType::Float, rows));
    int lane = 0;
    for (const auto& comps : perLane) {
        for (int k = 0; k < rows; ++k) v.f(k, lane) = comps[k];
        ++lane;
    }
    return v;
}
// A float scalar: one value per lane.
inline Value floats(std::initializer_list<float> perLane) {
    Value v(shapeOf(BasicType::Float));
    int lane = 0;
    for (float x : perLane) v.f(0, lane++) = x;
    return v;
}
// A float scalar with the same value in every lane (a uniform).
inline Value uniformFloat(float x) {
    Value v(shapeOf(BasicType::Float));
    for (int lane = 0; lane < kLanes; ++lane) v.f(0, lane) = x;
    return v;
}
inline Value doubles(std::initializer_list<double> perLane) {
    Value v(shapeOf(BasicType::Double));
    int lane = 0;
    for (double x : perLane) v.d(0, lane++) = x;
    return v;
}
inline Value ints(std::initializer_list<int32_t> perLane) {
    Value v(shapeOf(BasicType::Int));
    int lane = 0;
    for (int32_t x : perLane) v.i(0, lane++) = x;
    return v;
}
inline Value uints(std::initializer_list<uint32_t> perLane) {
    Value v(shapeOf(BasicType::Uint));
    int lane = 0;
    for (uint32_t x : perLane) v.u(0, lane++) = x;
    return v;
}
inline Value bools(std::initializer_list<bool> perLane) {
    Value v(shapeOf(BasicType::Bool));
    int lane = 0;
    for (bool x : perLane) v.u(0, lane++) = x;
    return v;
}

inline IntLanes allActive() {
    IntLanes a;
    for (int i = 0; i < kLanes; ++i) a[i] = -1;
    return a;
}

// Evaluates op; the result has `shape`. Fails the test if the table refuses it.
inline Value call(glslang::TOperator op, std::vector<Value*> args, ValueShape shape) {
    std::vector<BuiltinArgument> a;
    for (Value* v : args) a.push_back(v->arg());
    Value result(shape);
    EXPECT_TRUE(evaluateBuiltin(op, a.data(), int(a.size()), result.arg(), allActive()))
        << "operator " << int(op) << " refused";
    return result;
}
inline Value call(glslang::TOperator op, std::vector<Value*> args) { return call(op, args, args[0]->shape); }

inline uint32_t bitsOf(float x) {
    uint32_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}
// Exact equality that also holds for −0 vs +0 being different and NaN = NaN.
#define EXPECT_SAME_FLOAT(expected, actual)                                                              \
    do {                                                                                                 \
        float e_ = (expected), a_ = (actual);                                                            \
        if (std::isnan(e_)) EXPECT_TRUE(std::isnan(a_)) << "expected NaN, got " << a_;                   \
        else EXPECT_EQ(::pl::shader::testing_support::bitsOf(e_), ::pl::shader::testing_support::bitsOf(a_)) \
            << "expected " << e_ << ", got " << a_;                                                      \
    } while (0)

}  // namespace pl::shader::testing_support
