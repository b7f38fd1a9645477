// What a run tells the person who started it while it runs, on stderr. Display only: nothing here
// reaches results.json, and wall time is read only to pace the display.
//
// Three kinds of text, each from a source (a node id, or "grounded" for the scheduler, whose status
// comes last on the terminal's line):
//  - a note: something worth knowing once (a feature never seen, trials skipped, k larger than
//    the training rows), printed as a line of its own;
//  - a warning: something the person must know even when they asked for quiet (a real robot's
//    500 Hz cycle running without real-time priority, or overrunning), printed as a note is,
//    "[source] warning: ...", in every mode, Off included;
//  - a status: the source's latest state ("trial 18/40, 0.65 trials/s, 34 s left"), which
//    replaces its last one; an empty status removes it.
// On a terminal every status shares one line at the bottom, redrawn at most every `redraw` and
// cut to the terminal's width (a line that wraps could no longer be overwritten with '\r'); a
// note clears that line, is printed, and the line is drawn again under it. Anywhere else (a log
// file, CI) notes are lines as well, and a source's status is printed as a line when it first
// comes and then at most once every `line_interval`, with the last unprinted one at the end: a
// log of a 40-minute run shows how it went in about a hundred lines, not thousands.
// Safe to call from the run's threads at once.
#pragma once

#include <chrono>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace grounded {

class ProgressDisplay {
 public:
  enum class Mode { Off, Lines, Terminal };
  using Clock = std::chrono::steady_clock;
  struct Options {
    Mode mode = Mode::Off;
    std::function<void(std::string_view)> write;  // empty: stderr, flushed after every write
    int width = 0;                                // terminal columns; 0: ask stderr's terminal each draw
    Clock::duration redraw = std::chrono::milliseconds(500);
    Clock::duration line_interval = std::chrono::seconds(60);
    std::function<Clock::time_point()> now;  // empty: Clock::now (tests step their own)
  };

  // Off with `quiet`; Terminal when stderr is a terminal and CI is not set; Lines otherwise.
  static Mode mode_for_stderr(bool quiet);

  explicit ProgressDisplay(Options options);
  ~ProgressDisplay();  // finish()
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  Mode mode() const { return options_.mode; }
  void note(std::string_view source, std::string_view text);
  void warn(std::string_view source, std::string_view text);  // printed even when Off
  void status(std::string_view source, std::string_view text);
  // A question for the person at the terminal (a real robot's operator), printed whatever the
  // mode, even Off: the status line is cleared and not drawn again until end_question(), after
  // the answer has been read (the Enter that ended it left the cursor on a fresh line).
  void begin_question(std::string_view text);
  void end_question();
  // The end of the run's display: on a terminal the status line is cleared; in Lines mode the
  // statuses not yet printed are. Later calls print nothing more than notes.
  void finish();

 private:
  struct Slot {
    std::string source, text;
    std::string printed;  // Lines: the text last printed
    Clock::time_point printed_at{};
  };
  Slot& slot(std::string_view source);
  void print_line(std::string_view source, std::string_view text);  // a note's or a warning's line
  void write(std::string_view text);
  void clear_line();  // terminal: erase a drawn status line
  void draw(bool force);
  void print_lines(bool all);
  int width() const;
  Clock::time_point now() const;

  Options options_;
  std::mutex mutex_;
  std::vector<Slot> slots_;  // in the order the sources first reported
  bool drawn_ = false;       // terminal: a status line is on screen
  bool asking_ = false;
  bool finished_ = false;
  Clock::time_point last_draw_{};
};

}  // namespace grounded
