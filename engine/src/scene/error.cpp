#include "deltaseek/error.h"

namespace deltaseek {
namespace {

std::string located(const std::string& file, int line, const std::string& message) {
    std::string where;
    where.append(file.empty() ? "<input>" : file.c_str());
    if (line > 0) where.append(":").append(std::to_string(line));
    return where.append(": ").append(message);
}

std::string named(const std::string& argument, std::int64_t index,
                  const std::string& message) {
    std::string where = argument;
    if (index >= 0) where.append("[").append(std::to_string(index)).append("]");
    return where.append(": ").append(message);
}

}  // namespace

InputError::InputError(std::string file, int line, const std::string& message)
    : std::runtime_error(located(file, line, message)),
      file_(std::move(file)),
      line_(line),
      message_(message) {}

InputError::InputError(std::string file, const std::string& message)
    : InputError(std::move(file), 0, message) {}

ArgumentError::ArgumentError(std::string argument, std::int64_t index,
                             const std::string& message)
    : std::invalid_argument(named(argument, index, message)),
      argument_(std::move(argument)),
      index_(index),
      message_(message) {}

ArgumentError::ArgumentError(std::string argument, const std::string& message)
    : ArgumentError(std::move(argument), -1, message) {}

void check_index(const std::string& argument, std::int64_t value, std::int64_t size) {
    if (value < 0 || value >= size) {
        throw ArgumentError(argument, std::to_string(value) + " is out of range [0, " +
                                          std::to_string(size) + ")");
    }
}

}  // namespace deltaseek
