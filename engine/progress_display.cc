#include "engine/progress_display.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace grounded {

namespace {
constexpr std::string_view kClearLine = "\r\033[K";  // to column 0, erase to the end of the line
constexpr std::string_view kSeparator = " | ";
constexpr std::string_view kCut = "...";
constexpr std::string_view kScheduler = "grounded";  // the scheduler's own source
}  // namespace

ProgressDisplay::Mode ProgressDisplay::mode_for_stderr(bool quiet) {
  if (quiet) return Mode::Off;
  return isatty(STDERR_FILENO) && !std::getenv("CI") ? Mode::Terminal : Mode::Lines;
}

ProgressDisplay::ProgressDisplay(Options options) : options_(std::move(options)) {}

ProgressDisplay::~ProgressDisplay() { finish(); }

ProgressDisplay::Clock::time_point ProgressDisplay::now() const {
  return options_.now ? options_.now() : Clock::now();
}

int ProgressDisplay::width() const {
  if (options_.width > 0) return options_.width;
  winsize w{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return 80;
}

void ProgressDisplay::write(std::string_view text) {
  if (options_.write) {
    options_.write(text);
    return;
  }
  std::fwrite(text.data(), 1, text.size(), stderr);
  std::fflush(stderr);
}

ProgressDisplay::Slot& ProgressDisplay::slot(std::string_view source) {
  for (auto& s : slots_)
    if (s.source == source) return s;
  slots_.push_back({std::string(source), {}, {}, {}});
  return slots_.back();
}

void ProgressDisplay::clear_line() {
  if (!drawn_) return;
  write(kClearLine);
  drawn_ = false;
}

void ProgressDisplay::note(std::string_view source, std::string_view text) {
  if (options_.mode == Mode::Off) return;
  print_line(source, text);
}

void ProgressDisplay::warn(std::string_view source, std::string_view text) {
  print_line(source, "warning: " + std::string(text));
}

void ProgressDisplay::print_line(std::string_view source, std::string_view text) {
  const std::lock_guard lock(mutex_);
  clear_line();
  write("[" + std::string(source) + "] " + std::string(text) + "\n");
  if (options_.mode == Mode::Terminal) draw(true);
}

void ProgressDisplay::status(std::string_view source, std::string_view text) {
  if (options_.mode == Mode::Off) return;
  const std::lock_guard lock(mutex_);
  if (finished_) return;
  slot(source).text = text;
  if (options_.mode == Mode::Terminal) draw(false);
  else print_lines(false);
}

// The statuses on one line, "[grounded] node: a | node: b | the scheduler's", the nodes' first
// (they say how far the run is), cut to the width less one column (a line that fills the last
// column wraps on some terminals).
void ProgressDisplay::draw(bool force) {
  if (asking_ || finished_) return;
  const auto t = now();
  if (!force && drawn_ && t - last_draw_ < options_.redraw) return;
  std::string line;
  for (const bool scheduler : {false, true})
    for (const auto& s : slots_) {
      if (s.text.empty() || (s.source == kScheduler) != scheduler) continue;
      line += line.empty() ? "[grounded] " : std::string(kSeparator);
      if (!scheduler) line += s.source + ": ";
      line += s.text;
    }
  if (line.empty()) {
    clear_line();
    return;
  }
  const std::size_t room = std::size_t(std::max(width() - 1, int(kCut.size()) + 1));
  if (line.size() > room) line = line.substr(0, room - kCut.size()) + std::string(kCut);
  write(std::string(kClearLine) + line);
  drawn_ = true;
  last_draw_ = t;
}

void ProgressDisplay::print_lines(bool all) {
  const auto t = now();
  for (auto& s : slots_) {
    if (s.text.empty() || s.text == s.printed) continue;
    const bool due = s.printed.empty() || t - s.printed_at >= options_.line_interval;
    if (!all && !due) continue;
    write("[" + s.source + "] " + s.text + "\n");
    s.printed = s.text;
    s.printed_at = t;
  }
}

void ProgressDisplay::begin_question(std::string_view text) {
  const std::lock_guard lock(mutex_);
  if (options_.mode == Mode::Terminal) clear_line();
  asking_ = true;
  write(text);
}

void ProgressDisplay::end_question() {
  const std::lock_guard lock(mutex_);
  asking_ = false;
  if (options_.mode == Mode::Terminal) draw(true);
}

void ProgressDisplay::finish() {
  const std::lock_guard lock(mutex_);
  if (finished_) return;
  if (options_.mode == Mode::Terminal) clear_line();
  if (options_.mode == Mode::Lines) print_lines(true);
  finished_ = true;
}

}  // namespace grounded
