#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace deltaseek {

// Values longer than this are cut where an error message quotes them.
inline constexpr std::size_t kMaxQuotedValue = 200;

// A value for an error message, in single quotes: 'abc'; one longer than
// kMaxQuotedValue characters is cut, 'abcd...' (6291456 characters), so that a 6 MB
// scalar gives a short line. Every message that echoes a value the user wrote goes
// through this.
std::string quote_value(std::string_view value);
// The same cut without the quotes, for a message that prints a number as written:
// "'seed' = 1e30 is outside ...".
std::string cut_value(std::string_view value);

// Bad input (a YAML or IFC file, a robot description, a command-line value).
// what() reads "FILE:LINE: message" (or "FILE: message" when no line is known),
// ready to print as one line. Lines are 1-based.
class InputError : public std::runtime_error {
  public:
    InputError(std::string file, int line, const std::string& message);
    InputError(std::string file, const std::string& message);

    const std::string& file() const { return file_; }
    int line() const { return line_; }  // 0 when unknown
    const std::string& message() const { return message_; }

  private:
    std::string file_;
    int line_ = 0;
    std::string message_;
};

// A bad argument of a library call, naming the argument and, for an element of an
// array, its index: what() reads "poses[17]: non-finite translation" (or
// "budget: must be > 0"). index() is -1 for a whole argument.
class ArgumentError : public std::invalid_argument {
  public:
    ArgumentError(std::string argument, std::int64_t index, const std::string& message);
    ArgumentError(std::string argument, const std::string& message);

    const std::string& argument() const { return argument_; }
    std::int64_t index() const { return index_; }
    const std::string& message() const { return message_; }

  private:
    std::string argument_;
    std::int64_t index_ = -1;
    std::string message_;
};

// Checks an index argument: throws ArgumentError "ARGUMENT: VALUE is out of range
// [0, SIZE)" (index() -1, the argument is the index) unless 0 <= value < size.
void check_index(const std::string& argument, std::int64_t value, std::int64_t size);

}  // namespace deltaseek
