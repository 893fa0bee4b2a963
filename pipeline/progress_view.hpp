// What `campaign submit` shows while it runs: on a terminal a block of one line per active run
// (bar, simulated time, ETA) redrawn in place; piped, plain lines. And the summary at its end.
#pragma once
#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include "series.hpp"

namespace slurry::pipe {

// "a1b2c3d4 run    [#######.............]  35%  t = 14.0 / 40 d/u_inf  ETA 26 s"; without
// progress.json yet: "a1b2c3d4 run    starting".
std::string run_progress_line(const std::string& run_id, const std::string& command, const std::optional<Progress>& p);

// "12 s", "3 min 05 s", "1 h 02 min".
std::string human_duration(double seconds);

// A block of lines at the bottom of a terminal: draw() replaces the previous block, clear()
// removes it so that log lines can be printed where it was (call it before anything logs).
class LiveBlock {
 public:
  explicit LiveBlock(std::FILE* out) : out_(out) {}
  void draw(const std::string& text);
  void clear();

 private:
  std::FILE* out_;
  int lines_ = 0;
};

// The end of a submit: "campaign quick: 2 runs in 1 min 10 s: 2 done, 0 not steady, 0 failed",
// where the results are and what to type next. `counts` maps run states to numbers.
std::string submit_summary(const std::string& campaign, const std::map<std::string, int>& counts, double wall_s,
                           const std::string& root, const std::string& db);

}  // namespace slurry::pipe
