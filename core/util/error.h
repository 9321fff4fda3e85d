// Errors that cross a module boundary: returned, never thrown.
// Each names where the problem is (file, and a field or line), what is wrong,
// and what the user can do about it — the message a learner sees.
#pragma once
#include <optional>
#include <string>
#include <utility>

namespace pl {

struct Error {
    std::string where;  // "lessons/03/lesson.json: camera.fovY" or "shaders/lit.vert:12"
    std::string what;   // what is wrong
    std::string hint;   // what to do about it (may be empty)

    std::string message() const {
        std::string text = where.empty() ? what : where + ": " + what;
        if (!hint.empty()) text += " (" + hint + ")";
        return text;
    }
};

// A value or the Error that prevented it.
template <class T>
class Expected {
public:
    Expected(T value) : value_(std::move(value)) {}
    Expected(Error error) : error_(std::move(error)) {}

    bool ok() const { return value_.has_value(); }
    explicit operator bool() const { return ok(); }
    T& value() { return *value_; }
    const T& value() const { return *value_; }
    T* operator->() { return &*value_; }
    const T* operator->() const { return &*value_; }
    T& operator*() { return *value_; }
    const T& operator*() const { return *value_; }
    const Error& error() const { return error_; }

private:
    std::optional<T> value_;
    Error error_;
};

// For operations that return nothing but may fail.
struct Status {
    std::optional<Error> error;
    static Status success() { return {}; }
    Status() = default;
    Status(Error e) : error(std::move(e)) {}
    bool ok() const { return !error.has_value(); }
    explicit operator bool() const { return ok(); }
};

}  // namespace pl
