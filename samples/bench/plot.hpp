// ledger.png: error against time per technique on log axes, each technique's Pareto front joined and its
// default setting ringed, drawn by gnuplot.
#pragma once

#include "ledger.hpp"

#include <filesystem>

namespace texbench {

// Writes the plot's data and script under `folder` and runs gnuplot; throws texgraph::Error (naming the log)
// if gnuplot is missing or fails.
void plotLedger(const std::vector<LedgerRow>& rows, const std::filesystem::path& png,
                const std::filesystem::path& folder, const std::string& title);

} // namespace texbench
