#pragma once

// Progress of a long command on stderr. --progress auto (the default): one line
// rewritten in place, shown only when stderr is a terminal; --progress always: also
// into a file or pipe (a batch log), as plain lines; --progress never or --quiet: none.
// Header-only so that the unit tests check the formatting without the command-line
// program.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace deltaseek::cli {

// --progress: auto (on a terminal only), always, never.
enum class ProgressMode { kAuto, kAlways, kNever };

// The mode of this run, set by --progress (one command per run; the program resets it
// to kAuto before parsing).
inline ProgressMode& progress_mode() {
    static ProgressMode mode = ProgressMode::kAuto;
    return mode;
}

// Whether to show progress: no --quiet, and a terminal to draw on unless `mode` is
// kAlways.
inline bool progress_wanted(bool quiet, bool stderr_is_terminal,
                            ProgressMode mode = progress_mode()) {
    if (quiet || mode == ProgressMode::kNever) return false;
    return mode == ProgressMode::kAlways || stderr_is_terminal;
}

inline bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

// A duration for a person: "<1 s", "42 s", "3 min 05 s", "2 h 07 min".
inline std::string format_duration(double seconds) {
    if (!(seconds >= 1.0)) return "<1 s";
    const auto whole = static_cast<long long>(std::ceil(std::min(seconds, 3.6e8)));
    char buffer[48];
    if (whole < 60) {
        std::snprintf(buffer, sizeof buffer, "%lld s", whole);
    } else if (whole < 3600) {
        std::snprintf(buffer, sizeof buffer, "%lld min %02lld s", whole / 60, whole % 60);
    } else {
        std::snprintf(buffer, sizeof buffer, "%lld h %02lld min", whole / 3600,
                      (whole % 3600) / 60);
    }
    return buffer;
}

// "sweep wrist: 42% (504 of 1200), about 3 s left". The estimate is linear in the
// work done; before 1 % of the work and 0.5 s it reads "estimating time left".
inline std::string format_progress(const std::string& label, std::int64_t done,
                                   std::int64_t total, double elapsed_seconds) {
    done = std::clamp<std::int64_t>(done, 0, std::max<std::int64_t>(total, 0));
    const int percent =
        total > 0 ? static_cast<int>(static_cast<double>(done) * 100.0 / total) : 100;
    std::string line = label + ": " + std::to_string(percent) + "% (" +
                       std::to_string(done) + " of " + std::to_string(total) + ")";
    if (done >= total) return line + ", done";
    if (done <= 0 || done * 100 < total || elapsed_seconds < 0.5) {
        return line + ", estimating time left";
    }
    const double left =
        elapsed_seconds * static_cast<double>(total - done) / static_cast<double>(done);
    return line + ", about " + format_duration(left) + " left";
}

// One progress line on stderr, redrawn at most ten times a second and erased when
// done (or destroyed), so the command's own output starts on a clean line. Not on a
// terminal (`rewrite` false, --progress always) the lines are appended instead, one
// per stage and at most one per kPlainInterval of counted work, plus "done". Does
// nothing when disabled.
class ProgressLine {
  public:
    static constexpr std::chrono::seconds kPlainInterval{10};

    explicit ProgressLine(bool enabled, bool rewrite = stderr_is_terminal(),
                          std::FILE* stream = stderr)
        : enabled_(enabled),
          rewrite_(rewrite),
          stream_(stream),
          begin_(std::chrono::steady_clock::now()) {}
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;
    ~ProgressLine() { clear(); }

    bool enabled() const { return enabled_; }

    // A new piece of work: its own label, and the estimate starts again. The same
    // label again changes nothing.
    void start(std::string label) {
        if (label == label_) return;
        label_ = std::move(label);
        begin_ = std::chrono::steady_clock::now();
        last_draw_ = {};
    }

    void update(std::int64_t done, std::int64_t total) {
        if (!enabled_) return;
        const auto now = std::chrono::steady_clock::now();
        const auto interval =
            rewrite_ ? std::chrono::steady_clock::duration(std::chrono::milliseconds(100))
                     : std::chrono::steady_clock::duration(kPlainInterval);
        if (done < total && last_draw_ != std::chrono::steady_clock::time_point{} &&
            now - last_draw_ < interval)
            return;
        last_draw_ = now;
        draw(format_progress(label_, done, total,
                             std::chrono::duration<double>(now - begin_).count()));
    }

    // A stage without a count ("study: occupancy grid"), with the time so far.
    void note(const std::string& text, double elapsed_seconds) {
        if (!enabled_) return;
        draw(text + " (" + format_duration(elapsed_seconds) + " so far)");
    }

    void clear() {
        if (!enabled_ || !drawn_) return;
        if (rewrite_) std::fputs("\r\033[K", stream_);
        std::fflush(stream_);
        drawn_ = false;
    }

  private:
    void draw(const std::string& line) {
        if (rewrite_) {
            std::fprintf(stream_, "\r%s\033[K", line.c_str());
        } else if (line != last_line_) {
            std::fprintf(stream_, "%s\n", line.c_str());
            last_line_ = line;
        }
        std::fflush(stream_);
        drawn_ = true;
    }

    bool enabled_;
    bool rewrite_;
    std::FILE* stream_;
    std::string last_line_;
    bool drawn_ = false;
    std::string label_;
    std::chrono::steady_clock::time_point begin_;
    std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace deltaseek::cli
