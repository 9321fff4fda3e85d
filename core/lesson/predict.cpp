// Predict, then reveal: the lesson's "predict" list, guesses read and scored,
// and which inspector rows stay hidden (predict.h).
#include "lesson/predict.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "lesson/lesson_check.h"
#include "util/safe_text.h"

namespace pl {

using nlohmann::json;

Expected<std::vector<LessonPrediction>> predictionsFrom(const json& j, const std::string& where) {
    auto err = [&](const std::string& field, const std::string& what, const std::string& hint = "") {
        return Error{where + field, what, hint};
    };
    if (!j.is_array()) return err("", "must be an array of {quantity, prompt}");
    std::vector<LessonPrediction> out;
    for (size_t i = 0; i < j.size(); ++i) {
        const std::string f = "[" + std::to_string(i) + "]";
        const json& p = j[i];
        if (!p.is_object()) return err(f, "must be an object {quantity, prompt, tolerance}");
        for (auto it = p.begin(); it != p.end(); ++it)
            if (it.key() != "quantity" && it.key() != "prompt" && it.key() != "tolerance")
                return err(f + "." + escapeForMessage(it.key()), "unknown field", "known fields: quantity, prompt, tolerance");
        LessonPrediction lp;
        if (!p.contains("quantity") || !p["quantity"].is_string()) return err(f + ".quantity", "missing or not a string");
        lp.quantity = p["quantity"];
        auto spec = parseQuantity(lp.quantity);
        // The inspector shows one fragment: only its quantities can be predicted there.
        if (!spec || spec->scope != QuantitySpec::Scope::Fragment || inspectorKeysOf(lp.quantity).empty())
            return err(f + ".quantity", "'" + escapeForMessage(lp.quantity) + "' is not a quantity of the picked fragment",
                       "fragment.light[i].beta|phi|l|h|diffuse|specular|position|distance|nDotL|specularCosine, "
                       "fragment.color|albedo|normal|view|position|ambient|rgba8|depth24|fragCoord|baryScreen|"
                       "baryPerspective|varying.<name>, with .x/.y/.z/.w for one component");
        if (!p.contains("prompt") || !p["prompt"].is_string() || p["prompt"].get<std::string>().empty())
            return err(f + ".prompt", "missing or not a non-empty string", "the question the learner is asked");
        lp.prompt = escapeForMessage(p["prompt"].get<std::string>());
        if (p.contains("tolerance")) {
            if (!p["tolerance"].is_number() || !(p["tolerance"].get<double>() > 0.0))
                return err(f + ".tolerance", "must be a number > 0", "the relative error a close guess may have, e.g. 0.05");
            lp.tolerance = p["tolerance"];
        }
        out.push_back(std::move(lp));
    }
    return out;
}

Expected<std::vector<double>> parseGuess(const std::string& text, size_t components) {
    std::vector<double> values;
    std::string token;
    auto flush = [&]() -> Status {
        if (token.empty()) return {};
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end != token.c_str() + token.size() || !std::isfinite(v))
            return Error{"guess", "'" + escapeForMessage(token) + "' is not a number", "type e.g. 0.25 or 0.1, 0.2, 0.3"};
        values.push_back(v);
        token.clear();
        return {};
    };
    for (char c : text) {
        if (c == ' ' || c == ',' || c == '\t' || c == '(' || c == ')' || c == '[' || c == ']') {
            if (Status s = flush(); !s) return *s.error;
        } else {
            token += c;
        }
    }
    if (Status s = flush(); !s) return *s.error;
    if (values.empty()) return Error{"guess", "nothing typed", "type a number"};
    if (values.size() != components)
        return Error{"guess", "has " + std::to_string(values.size()) + " number(s), the quantity has " +
                                  std::to_string(components), components == 1 ? "type one number" : "one number per component"};
    return values;
}

GuessScore scoreGuess(const std::vector<double>& guess, const std::vector<double>& actual, double tolerance) {
    GuessScore s;
    s.close = guess.size() == actual.size();
    for (size_t k = 0; k < guess.size() && k < actual.size(); ++k) {
        const double a = std::abs(guess[k] - actual[k]);
        s.absolute.push_back(a);
        s.maxAbsolute = std::max(s.maxAbsolute, a);
        std::optional<double> r;
        if (actual[k] != 0.0) r = a / std::abs(actual[k]);
        s.relative.push_back(r);
        if (r) s.maxRelative = std::max(s.maxRelative.value_or(0.0), *r);
        // Against 0 there is no relative error: the tolerance is then taken as absolute.
        s.close = s.close && (r ? *r <= tolerance : a <= tolerance);
    }
    char buf[160];
    if (s.maxRelative)
        std::snprintf(buf, sizeof buf, "off by %.4g (%.3g%%): %s", s.maxAbsolute, 100.0 * *s.maxRelative,
                      s.close ? "close" : "not close");
    else
        std::snprintf(buf, sizeof buf, "off by %.4g: %s", s.maxAbsolute, s.close ? "close" : "not close");
    s.text = buf;
    return s;
}

std::vector<std::string> inspectorKeysOf(const std::string& quantity) {
    auto spec = parseQuantity(quantity);
    if (!spec || spec->scope != QuantitySpec::Scope::Fragment) return {};
    const std::string& f = spec->field;
    if (f.rfind("light.", 0) == 0) {
        const std::string n = f.substr(6);
        // The inspector's names for the light fields (inspector_view.cpp, trace_json).
        const std::string key = n == "nDotL" ? "n_dot_l" : n == "specularCosine" ? "specular_cosine" : n == "r" ? "" : n;
        if (key.empty()) return {};
        return {"shading.lights[" + std::to_string(spec->light) + "]." + key};
    }
    if (f.rfind("varying.", 0) == 0) return {"varyings." + f.substr(8) + ".value"};
    if (f == "color") return {"shading.color"};
    if (f == "albedo") return {"shading.albedo"};
    if (f == "normal") return {"shading.normal"};
    if (f == "view") return {"shading.view"};
    if (f == "position") return {"shading.position"};
    if (f == "ambient") return {"shading.ambient"};
    if (f == "rgba8") return {"rgba8"};
    if (f == "depth24") return {"depth24"};
    if (f == "fragCoord") return {"window", "inv_w"};
    if (f == "baryScreen") return {"barycentric.screen"};
    if (f == "baryPerspective") return {"barycentric.perspective"};
    return {};
}

bool keyShowsQuantity(const std::string& key, const std::string& quantity) {
    if (key.empty()) return false;
    for (const std::string& k : inspectorKeysOf(quantity)) {
        if (key == k || key == "gl." + k) return true;
        // A varying's value under the other qualifiers gives the answer away too.
        if (k.rfind("varyings.", 0) == 0 && key.rfind("under.", 0) == 0 && key.size() > k.size() &&
            key.compare(key.size() - k.size(), k.size(), k) == 0)
            return true;
    }
    return false;
}

void PredictSession::setPredictions(const std::vector<LessonPrediction>& predictions) {
    entries_.clear();
    for (const LessonPrediction& p : predictions) entries_.push_back(Entry{p, "", std::nullopt, false, std::nullopt, ""});
}

bool PredictSession::setPick(std::optional<std::pair<int, int>> pick) {
    if (pick == pick_) return false;
    pick_ = pick;
    for (Entry& e : entries_) e = Entry{e.prediction, "", std::nullopt, false, std::nullopt, ""};
    return true;
}

void PredictSession::submit(size_t i, const std::string& text, const Expected<std::vector<double>>& actual) {
    if (i >= entries_.size()) return;
    Entry& e = entries_[i];
    e.input = text;
    if (!actual) {
        e.error = actual.error().message();
        return;
    }
    auto guess = parseGuess(text, actual->size());
    if (!guess) {
        e.error = guess.error().message();
        return;
    }
    e.error.clear();
    e.guess = *guess;
    e.score = scoreGuess(*guess, *actual, e.prediction.tolerance);
    e.revealed = true;
}

void PredictSession::reveal(size_t i) {
    if (i < entries_.size()) entries_[i].revealed = true;
}

bool PredictSession::hidesKey(const std::string& key) const {
    for (const Entry& e : entries_)
        if (!e.revealed && keyShowsQuantity(key, e.prediction.quantity)) return true;
    return false;
}

}  // namespace pl
