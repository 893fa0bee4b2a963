// The run loop around a scene: time series, restart files, progress, signals, guards, exit codes.
#pragma once
#include <string>
#include <vector>

namespace slurry {

// Exit codes (schemas/run_dir.md).
enum ExitCode : int { kFinished = 0, kUsage = 1, kBadSpec = 2, kDiverged = 3, kIoError = 4, kInterrupted = 5 };

int run_new(const std::string& spec_path, const std::string& out_dir, const std::vector<std::string>& overrides);
int run_resume(const std::string& dir, const std::vector<std::string>& overrides);

}  // namespace slurry
