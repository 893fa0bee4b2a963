// `campaign report` for the stirred tank (scene: stirred_tank, issue 23): the power number and the
// suspended fraction against revolutions, the bed's observables at the snapshot revolutions, the
// cost per revolution, and the paper's Fig. 8 (a vertical slice through the axis, 10 d thick, at
// each snapshot: the particles in it coloured by speed over the liquid speed in the mid-plane).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "queries.hpp"

namespace slurry::pipe {

// The report's tank section (Markdown) with its PNGs written into dir; empty if no run is a tank's.
std::string tank_report(const std::vector<RunView>& v, const std::filesystem::path& dir);

}  // namespace slurry::pipe
