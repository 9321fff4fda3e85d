// The trace as JSON: what `pipelens inspect --json` prints and the front end's
// text dump shows. Field names follow the contract (snake_case).
#pragma once
#include <nlohmann/json.hpp>

#include "engine.h"
#include "scene/scene.h"

namespace pl {

// The whole history of pixel (x, y) — GL window coordinates — in one engine's
// result: the final colour and every fragment that reached the pixel.
nlohmann::json pixelHistoryJson(const Scene& scene, const RenderResult& result, int x, int y);

// Bumped whenever a field of the inspect JSON changes meaning or shape.
// 2: settings, covered, agree/disagreements, integer differences, fragments paired by triangle.
constexpr int kInspectFormatVersion = 2;

// The settings a frame was drawn with, so a saved record can be reproduced.
nlohmann::json settingsJson(const RenderSettings& settings);

// Two engines' histories side by side: {"model":…, "gl":…, "difference":…}.
// Fragments are paired by source triangle in draw order; "difference" holds,
// for each pair, every field of both records: gl − model for numbers (integers
// as integers), {"model":…, "gl":…} for anything else that differs, null where
// equal. "agree" is false whenever the pixel's coverage, a fragment's depth
// verdict, depth24 or rgba8, or the framebuffer's colour or depth differ, with
// each reason in "disagreements"; "max_abs_difference" is over float fields
// and "max_integer_difference" per integer field.
nlohmann::json compareJson(const nlohmann::json& model, const nlohmann::json& gl);

}  // namespace pl
