#pragma once
// Exceptions thrown by the core. Every message names what it is about (file, line, element).
#include <stdexcept>
#include <string>

namespace sdg {

// Base class of every failure the user can act on (bad input, bad parameter).
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Bad input data: a file, a line in it, a frame, a face or a vertex.
class InputError : public Error {
public:
    explicit InputError(const std::string& message) : Error(message) {}
    // "file:line: message" (line 0 = no line).
    InputError(const std::string& file, long line, const std::string& message)
        : Error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message) {}
};

// An invalid parameter value (K, d_min, iterations, ...).
class ParameterError : public Error {
public:
    using Error::Error;
};

// The progress callback asked to stop. Deliberately not an Error, nor a std::exception: a cancel
// is not a failure, and no `catch (const Error&)` or `catch (const std::exception&)` that handles
// a failure (skipping an unreadable file, say) may swallow it on its way to the caller.
class Cancelled {
public:
    const char* what() const noexcept { return "cancelled"; }
};

}  // namespace sdg
