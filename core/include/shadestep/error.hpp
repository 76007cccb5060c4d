// Bad user input comes back as a value: which file, which place in it, and why.
// Programmer errors (broken invariants) are asserts, never InputError.
//
// The one way to report failure: a function that can fail on input returns Result<T>; one with
// nothing to return (a check, a write) returns Result<bool>, true on success. A reason found deep
// inside, whose file and place only the caller knows, is reason_only("..."); the caller copies its
// reason into an InputError that names them.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace shadestep {

struct InputError {
    std::string file;    // the file as the user named it ("" for in-memory text)
    std::string place;   // a JSON pointer ("/lights/0/position/3"), "line 12", "12:5", or ""
    std::string reason;  // what was expected / what went wrong, one sentence

    // "FILE:PLACE: REASON" (parts left out when empty): the one line the CLI prints.
    std::string message() const {
        std::string out = file;
        if (!place.empty()) out += (out.empty() ? "" : ":") + place;
        if (!out.empty()) out += ": ";
        return out + reason;
    }
};

// An InputError with its reason only (the caller names the file and the place).
inline InputError reason_only(std::string reason) { return InputError{"", "", std::move(reason)}; }

// A value or the InputError that prevented it. Deliberately tiny: no exceptions cross the API.
template <class T>
class Result {
public:
    Result(T value) : v_(std::move(value)) {}            // NOLINT(google-explicit-constructor)
    Result(InputError error) : v_(std::move(error)) {}   // NOLINT(google-explicit-constructor)

    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }
    T& value() & { return std::get<0>(v_); }
    const T& value() const& { return std::get<0>(v_); }
    T&& value() && { return std::get<0>(std::move(v_)); }
    const InputError& error() const { return std::get<1>(v_); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

private:
    std::variant<T, InputError> v_;
};

}  // namespace shadestep
