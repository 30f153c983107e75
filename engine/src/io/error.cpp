#include "deltaseek/error.h"

namespace deltaseek {

std::string cut_value(std::string_view value) {
    if (value.size() <= kMaxQuotedValue) return std::string(value);
    return std::string(value.substr(0, kMaxQuotedValue)) + "... (" +
           std::to_string(value.size()) + " characters)";
}

std::string quote_value(std::string_view value) {
    if (value.size() <= kMaxQuotedValue) return "'" + std::string(value) + "'";
    return "'" + std::string(value.substr(0, kMaxQuotedValue)) + "...' (" +
           std::to_string(value.size()) + " characters)";
}

namespace {

// A message longer than this is cut in the middle (a last guard: the values it quotes
// are cut by quote_value already).
constexpr std::size_t kMaxMessage = 2000;

std::string bounded(const std::string& message) {
    if (message.size() <= kMaxMessage) return message;
    return message.substr(0, kMaxMessage / 2) + "... (" +
           std::to_string(message.size() - kMaxMessage) + " characters cut) ..." +
           message.substr(message.size() - kMaxMessage / 2);
}

std::string located(const std::string& file, int line, const std::string& message) {
    std::string where;
    // No path is longer than PATH_MAX: a longer "file" is a value, cut like one.
    if (file.empty()) {
        where = "<input>";
    } else if (file.size() > 4096) {
        where = cut_value(file);
    } else {
        where = file;
    }
    if (line > 0) where.append(":").append(std::to_string(line));
    return where.append(": ").append(bounded(message));
}

std::string named(const std::string& argument, std::int64_t index,
                  const std::string& message) {
    std::string where = bounded(argument);
    if (index >= 0) where.append("[").append(std::to_string(index)).append("]");
    return where.append(": ").append(bounded(message));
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
