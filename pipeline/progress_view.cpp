#include "progress_view.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace slurry::pipe {

std::string human_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) return fmt::format("{:.0f} s", s);
  if (s < 3600) return fmt::format("{} min {:02d} s", int(s / 60), int(std::fmod(s, 60)));
  return fmt::format("{} h {:02d} min", int(s / 3600), int(std::fmod(s, 3600) / 60));
}

std::string run_progress_line(const std::string& run_id, const std::string& command, const std::optional<Progress>& p) {
  std::string head = fmt::format("{} {:<6}", run_id.substr(0, 8), command);
  if (!p) return head + " starting";
  const int width = 20;
  double f = p->total_steps > 0 ? std::clamp(p->step / p->total_steps, 0.0, 1.0) : 0.0;
  int filled = static_cast<int>(std::floor(f * width));
  return fmt::format("{} [{}{}] {:3.0f}%  t = {:.1f} / {:.0f} d/u_inf  ETA {}", head, std::string(filled, '#'),
                     std::string(width - filled, '.'), 100 * f, p->t, p->t_end, human_duration(p->eta_s));
}

void LiveBlock::clear() {
  if (lines_ > 0) fmt::print(out_, "\033[{}F\033[J", lines_);  // up to the block's first line, erase to the end
  lines_ = 0;
  std::fflush(out_);
}

void LiveBlock::draw(const std::string& text) {
  clear();
  fmt::print(out_, "{}", text);
  lines_ = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  std::fflush(out_);
}

std::string submit_summary(const std::string& campaign, const std::map<std::string, int>& counts, double wall_s,
                           const std::string& root, const std::string& db) {
  auto n = [&](const char* s) {
    auto it = counts.find(s);
    return it == counts.end() ? 0 : it->second;
  };
  int total = 0;
  for (auto& [s, k] : counts) total += k;
  const int failed = n("failed") + n("diverged");
  const int other = total - n("done") - n("not_steady") - failed;
  std::string s = fmt::format("campaign {}: {} run(s) in {}: {} done, {} not steady, {} failed", campaign, total,
                              human_duration(wall_s), n("done"), n("not_steady"), failed);
  if (n("diverged")) s += fmt::format(" ({} diverged)", n("diverged"));
  if (other) s += fmt::format(", {} unfinished (pending, interrupted, cancelled or running)", other);
  s += fmt::format("\n  results: {} (database {})\n", root, db);
  s += fmt::format("  next:    campaign results {}", campaign);
  if (n("not_steady")) s += fmt::format("\n           campaign resume {} --until-error 2%   (extends the runs not steady)", campaign);
  if (failed) s += fmt::format("\n           campaign status {}   (why they failed; campaign retry {} --failed)", campaign, campaign);
  if (other) s += fmt::format("\n           campaign resume {}   (runs what is unfinished)", campaign);
  return s + "\n";
}

}  // namespace slurry::pipe
