// "Predict, then reveal" (issue 14, item 4) as data: a lesson asks the learner
// to guess a quantity of the picked fragment ("predict" in lesson.json, the
// check quantity vocabulary of lessons/README.md); the inspector hides that
// quantity until a guess is typed or "reveal" is pressed, then says how far off
// the guess was. No ImGui here: the GUI draws this state, the tests drive it.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lesson/lesson.h"
#include "util/error.h"

namespace pl {

// lesson.json "predict": [{"quantity": "fragment.…", "prompt": "…", "tolerance": r}, …].
// `where` is "…/lesson.json: predict"; errors name predict[i].field.
Expected<std::vector<LessonPrediction>> predictionsFrom(const nlohmann::json& j, const std::string& where);

// A typed guess: one number per component, separated by spaces or commas,
// brackets allowed ("0.25", "(0.1, 0.2, 0.7)"). An Error says what is wrong.
Expected<std::vector<double>> parseGuess(const std::string& text, size_t components);

// How far off a guess is, per component: |guess − actual| and that over |actual|
// (relative is absent where actual is 0: then only the absolute error speaks).
struct GuessScore {
    std::vector<double> absolute;
    std::vector<std::optional<double>> relative;
    double maxAbsolute = 0.0;
    std::optional<double> maxRelative;
    bool close = false;  // every component within the tolerance (relative, or absolute where actual is 0)
    std::string text;    // "off by 0.012 (4.8%): close" — what the app says
};
GuessScore scoreGuess(const std::vector<double>& guess, const std::vector<double>& actual, double tolerance);

// The inspector rows (InspectorRow::key, the inspect JSON's paths) that show a
// quantity: hidden while the learner predicts it. Empty for a quantity the
// inspector does not show.
std::vector<std::string> inspectorKeysOf(const std::string& quantity);
// Whether a row key shows the quantity (its key, GL's "gl."-prefixed twin, or a
// varying under another qualifier "under.Q.varyings.N.value").
bool keyShowsQuantity(const std::string& key, const std::string& quantity);

// The learner's progress on one lesson's predictions at one picked pixel.
// A new pick starts afresh: a guess is about one fragment.
class PredictSession {
public:
    struct Entry {
        LessonPrediction prediction;
        std::string input;                       // what the learner typed
        std::optional<std::vector<double>> guess;
        bool revealed = false;                   // "reveal" pressed, or a guess scored
        std::optional<GuessScore> score;
        std::string error;                       // the last guess could not be read / no value here
    };
    void setPredictions(const std::vector<LessonPrediction>& predictions);
    // A different pixel (or none): every entry back to hidden, guesses cleared
    // (returns true then).
    bool setPick(std::optional<std::pair<int, int>> pick);
    const std::vector<Entry>& entries() const { return entries_; }
    // The learner's guess for entry i against the actual value (measured by the
    // caller, e.g. fragmentQuantityAt on the trace the inspector shows). A guess
    // that does not parse keeps the entry hidden and sets its error.
    void submit(size_t i, const std::string& text, const Expected<std::vector<double>>& actual);
    void reveal(size_t i);
    bool hidden(size_t i) const { return i < entries_.size() && !entries_[i].revealed; }
    // Whether an inspector row must be hidden now (some hidden entry's quantity shows in it).
    bool hidesKey(const std::string& key) const;

private:
    std::vector<Entry> entries_;
    std::optional<std::pair<int, int>> pick_;
};

}  // namespace pl
