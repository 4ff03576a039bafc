#include "plot.hpp"

#include "child_process.hpp"
#include "texgraph/error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace texbench {

namespace {

// Log axes cannot show 0: an exact result is drawn at this error.
constexpr double kSmallestError = 1e-4;

std::string escaped(const std::string& text) {
    std::string out;
    for (const char c : text)
        out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
    return out;
}

} // namespace

void plotLedger(const std::vector<LedgerRow>& rows, const std::filesystem::path& png,
                const std::filesystem::path& folder, const std::string& title) {
    std::map<std::string, std::vector<const LedgerRow*>> byTechnique;
    for (const LedgerRow& row : rows)
        byTechnique[row.technique + " (" + row.errorUnit + ")"].push_back(&row);
    if (byTechnique.empty()) throw texgraph::Error("texgraph-bench: nothing to plot");
    const int panels = static_cast<int>(byTechnique.size());
    const int columns = std::min(panels, 4), lines = (panels + columns - 1) / columns;

    std::ostringstream script;
    script << "set terminal pngcairo size " << 420 * columns << "," << 340 * lines + 40
           << " font 'sans,9' noenhanced\n"
           << "set output '" << png.string() << ".tmp.png'\n"
           << "set multiplot layout " << lines << "," << columns << " title \"" << escaped(title) << "\"\n"
           << "set logscale xy\nset grid\nset key off\nset xlabel 'GPU ms (median)'\n";
    int index = 0;
    for (const auto& [name, entries] : byTechnique) {
        const auto data = folder / ("panel-" + std::to_string(index++) + ".dat");
        std::ofstream out(data);
        // Block 0: every setting; block 1: the Pareto front, by time; block 2: the default.
        for (const LedgerRow* row : entries)
            out << row->medianMs << " " << std::max(row->error, kSmallestError) << "\n";
        out << "\n\n";
        std::vector<const LedgerRow*> front;
        std::copy_if(entries.begin(), entries.end(), std::back_inserter(front),
                     [](const LedgerRow* r) { return r->pareto; });
        std::sort(front.begin(), front.end(),
                  [](const LedgerRow* a, const LedgerRow* b) { return a->medianMs < b->medianMs; });
        for (const LedgerRow* row : front)
            out << row->medianMs << " " << std::max(row->error, kSmallestError) << "\n";
        out << "\n\n";
        bool anyDefault = false;
        for (const LedgerRow* row : entries)
            if (row->isDefault) {
                out << row->medianMs << " " << std::max(row->error, kSmallestError) << "\n";
                anyDefault = true;
            }
        if (!anyDefault) out << "NaN NaN\n";
        out.close();
        script << "set title \"" << escaped(name) << "\"\nset ylabel 'RMS error'\n"
               << "plot '" << data.string() << "' index 0 with points pt 7 ps 0.6 lc rgb '#5080c0', "
               << "'' index 1 with linespoints pt 7 ps 0.8 lw 2 lc rgb '#d04020', "
               << "'' index 2 with points pt 6 ps 2.5 lw 2 lc rgb '#108040'\n";
    }
    script << "unset multiplot\n";
    const auto scriptFile = folder / "ledger.gnuplot";
    std::ofstream(scriptFile) << script.str();
    const auto log = folder / "gnuplot.log";
    const int status = runChild("gnuplot", {scriptFile.string()}, {}, log);
    if (status == 127)
        throw texgraph::Error("texgraph-bench: gnuplot is not installed (Debian: gnuplot-nox)");
    if (status != 0)
        throw texgraph::Error("texgraph-bench: gnuplot failed (exit " + std::to_string(status) + "), see " +
                              log.string());
    std::filesystem::rename(png.string() + ".tmp.png", png); // atomic: a partial plot never replaces one
}

} // namespace texbench
