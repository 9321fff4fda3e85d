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

// Two engines' histories side by side: {"model":…, "gl":…, "difference":…}
// where "difference" has the same shape with gl − model at every number that
// both have, and "max_abs_difference" the largest of them.
nlohmann::json compareJson(const nlohmann::json& model, const nlohmann::json& gl);

}  // namespace pl
