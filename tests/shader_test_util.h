// Helpers for the interpreter's tests: compile a pair, run eight fragments
// with chosen varyings, read a colour output lane by lane.
#pragma once
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "shader/interpreter.h"

namespace shadertest {

using pl::FloatLanes;
using pl::IntLanes;
using pl::kLanes;
using pl::shader::GlslInterpreter;
using pl::shader::SourcePiece;

inline const char* kPassVertex = R"(#version 130
in vec4 p;
void main() { gl_Position = p; }
)";

inline std::unique_ptr<GlslInterpreter> build(const std::string& fragment, const std::string& vertex = kPassVertex,
                                              std::string* error = nullptr) {
    auto made = GlslInterpreter::create({{"test.vert", vertex}}, {{"test.frag", fragment}});
    if (!made) {
        if (error) *error = made.error().message();
        else ADD_FAILURE() << made.error().message();
        return nullptr;
    }
    return std::move(*made);
}

// Eight fragments in two quads at (0,0) and (2,0); `slots[k][lane]` is varying slot k.
struct Fragments {
    std::vector<FloatLanes> slots;
    pl::ShaderFragmentInput in;
    pl::ShaderFragmentOutput out;
    explicit Fragments(int slotCount) : slots(size_t(std::max(slotCount, 1))) {
        for (int l = 0; l < kLanes; ++l) {
            in.x[l] = (l & 1) + (l / 4) * 2;
            in.y[l] = (l / 2) & 1;
            in.covered[l] = -1;
            in.frontFacing[l] = -1;
            in.fragCoordZ[l] = 0.5f;
            in.fragCoordW[l] = 1.0f;
        }
        for (FloatLanes& s : slots) s = FloatLanes{};
        in.varyings = slots.data();
    }
    void setInt(int slot, int lane, int32_t v) { std::memcpy(&slots[size_t(slot)][lane], &v, 4); }
    void run(GlslInterpreter& shader) { shader.runFragments(in, out); }
    float color(int c, int lane, int location = 0) const { return out.color[size_t(location)][size_t(c)][lane]; }
    int32_t colorBits(int c, int lane, int location = 0) const {
        int32_t v;
        float f = color(c, lane, location);
        std::memcpy(&v, &f, 4);
        return v;
    }
};

}  // namespace shadertest
