// The speed/accuracy ledger: every benchmark's entries in one table of rows (technique, setting, time,
// error), with each technique's Pareto front (no other setting of it is both faster and more accurate) and
// its default setting marked, written as JSON and CSV.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace texbench {

struct LedgerRow {
    std::string benchmark; // the program that measured it
    std::string technique;
    std::string setting; // the entry's knob values, "key=value" joined by spaces
    double medianMs = 0.0;
    double spreadMs = 0.0; // the range of the timed frames
    int frames = 0;
    double wallMedianMs = 0.0; // the same frames on the host's clock (0 where a benchmark has none)
    double wallSpreadMs = 0.0;
    double error = 0.0; // RMS, in errorUnit
    double maxError = 0.0;
    std::string errorUnit; // "1/255", "degrees", "torus units"
    // For errors in 1/255: 20 log10(255 / RMS) in dB, infinite for an exact match.
    double psnrDb() const;
    bool pareto = false;
    bool isDefault = false;
};

// The rows of one benchmark's ledger document (its "results"); throws texgraph::Error naming the benchmark
// and entry for an entry without a time or an error.
std::vector<LedgerRow> rowsOf(const std::string& benchmark, const nlohmann::json& document);

// Marks each technique's Pareto front and its default setting (the engine's defaults, from a table).
void markFrontsAndDefaults(std::vector<LedgerRow>& rows);

nlohmann::json ledgerJson(const std::vector<LedgerRow>& rows, const nlohmann::json& machine);
std::string ledgerCsv(const std::vector<LedgerRow>& rows);
// A Markdown table for people: per technique, its default setting and its Pareto front, fastest first.
std::string ledgerMarkdown(const std::vector<LedgerRow>& rows);

} // namespace texbench
