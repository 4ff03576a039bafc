#include "ledger.hpp"

#include "texgraph/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

namespace texbench {

namespace {

// What an entry measured, as opposed to the setting it measured it at.
const std::set<std::string> kMeasurements{"technique",
                                          "median_ms",
                                          "frame_ms",
                                          "wall_ms",
                                          "max_error_255",
                                          "mean_error_255",
                                          "rms_error_255",
                                          "max_error_degrees",
                                          "mean_error_degrees",
                                          "rms_error_degrees",
                                          "max_distance",
                                          "mean_distance",
                                          "rms_distance",
                                          "pixels_compared",
                                          "non_finite_pixels",
                                          "tessellation_ms",
                                          "cpu_make_ms",
                                          "gpu_convert_from_cube_ms",
                                          "solid_angle_largest_over_smallest",
                                          "worst_anisotropy",
                                          "triangles",
                                          "bake_seconds",
                                          "preprocess_ms",
                                          "passes",
                                          "knob",
                                          "note"};

// The setting each technique is drawn with when nothing is asked for: the engine's and samples' defaults
// (a technique not listed: its MULTITEXTURE form, which compile() picks).
const std::map<std::string, std::vector<std::string>> kDefaults{
    {"environment_mirror", {"map=CUBE", "map_size=128", "evaluation=PER_PIXEL"}},
    {"displacement_torus", {"form=tessellation", "level=8"}},
    {"bump_plane", {"variant=PRECOMPUTED", "storage=RG16F"}},
    {"bump_sphere", {"variant=PRECOMPUTED", "storage=RG16F"}},
    {"bump_torus", {"variant=PRECOMPUTED", "storage=RG16F"}},
    {"alpha_test", {"mips=plain", "msaa_samples=1"}},
    {"alpha_blend", {"mips=plain", "msaa_samples=1"}},
    {"alpha_coverage", {"mips=plain"}},
    {"alpha_sharpened", {"mips=plain"}},
    {"lightmap_resolution", {"form=multitexture", "texels_per_unit=16.0"}},
    {"lightmap_form", {"form=multitexture"}},
    {"bake_bounces", {"bounces=1"}},
    {"bake_samples", {"bounces=8", "samples=64"}},
    {"bake_resolution", {"bounces=8", "texels_per_unit=16.0"}},
    {"large_coordinates", {"wrap=REPEAT", "offset=100000.0", "rebased=false"}},
    {"filtering_ground", {"filter=trilinear", "mips=linear", "anisotropy=1.0", "msaa_samples=1"}},
    {"vs_gl_stage1", {"renderer=texgraph", "form=multitexture"}},
    {"vs_gl_modulate2", {"renderer=texgraph", "form=multitexture"}},
    {"vs_gl_chain4", {"renderer=texgraph", "form=multitexture"}},
    {"vs_gl_ab_plus_cd", {"renderer=texgraph", "form=multitexture"}},
};

// Keys whose values are measurements, whatever the benchmark calls them.
bool measuredKey(const std::string& key) {
    for (const char* part : {"error", "distance", "_ms", "seconds", "pixels"})
        if (key.find(part) != std::string::npos) return true;
    return false;
}

struct ErrorKey {
    const char* rms;
    const char* max;
    const char* unit;
};
constexpr ErrorKey kErrorKeys[] = {{"rms_error_255", "max_error_255", "1/255"},
                                   {"rms_error_degrees", "max_error_degrees", "degrees"},
                                   {"rms_distance", "max_distance", "torus units"}};

std::string valueText(const nlohmann::json& value) {
    if (value.is_string()) return value.get<std::string>();
    if (value.is_null()) return "none";
    return value.dump();
}

bool finite(const nlohmann::json& value) {
    return value.is_number() && std::isfinite(value.get<double>());
}

double spreadOf(const nlohmann::json& frames) {
    const auto values = frames.get<std::vector<double>>();
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    return *high - *low;
}

} // namespace

namespace {

// Blank where the unit is not 1/255, "inf" for an exact match.
std::string psnrText(const LedgerRow& row) {
    const double psnr = row.psnrDb();
    if (std::isnan(psnr)) return "";
    if (!std::isfinite(psnr)) return "inf";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", psnr);
    return text;
}

} // namespace

double LedgerRow::psnrDb() const {
    if (errorUnit != "1/255") return std::nan("");
    return error > 0.0 ? 20.0 * std::log10(255.0 / error) : HUGE_VAL;
}

std::vector<LedgerRow> rowsOf(const std::string& benchmark, const nlohmann::json& document) {
    if (!document.contains("results") || !document["results"].is_array())
        throw texgraph::Error(benchmark + ": the ledger has no \"results\" array");
    std::vector<LedgerRow> rows;
    const auto& results = document["results"];
    for (std::size_t i = 0; i < results.size(); ++i) {
        const auto& entry = results[i];
        const std::string where = benchmark + ": results[" + std::to_string(i) + "]";
        LedgerRow row{.benchmark = benchmark, .technique = entry.value("technique", benchmark)};
        std::ostringstream setting;
        for (const auto& [key, value] : entry.items()) {
            if (kMeasurements.count(key) || measuredKey(key)) continue;
            setting << (setting.tellp() > 0 ? " " : "") << key << "=" << valueText(value);
        }
        row.setting = setting.str();
        if (!finite(entry.value("median_ms", nlohmann::json())))
            throw texgraph::Error(where + ": no finite median_ms");
        row.medianMs = entry["median_ms"].get<double>();
        if (entry.contains("frame_ms") && entry["frame_ms"].is_array() && !entry["frame_ms"].empty()) {
            row.spreadMs = spreadOf(entry["frame_ms"]);
            row.frames = static_cast<int>(entry["frame_ms"].size());
        }
        if (finite(entry.value("wall_median_ms", nlohmann::json()))) {
            row.wallMedianMs = entry["wall_median_ms"].get<double>();
            if (entry.contains("wall_ms") && entry["wall_ms"].is_array() && !entry["wall_ms"].empty())
                row.wallSpreadMs = spreadOf(entry["wall_ms"]);
        }
        bool found = false;
        for (const ErrorKey& key : kErrorKeys)
            if (entry.contains(key.rms)) {
                if (!finite(entry[key.rms])) throw texgraph::Error(where + ": " + key.rms + " is not finite");
                row.error = entry[key.rms].get<double>();
                row.maxError =
                    finite(entry.value(key.max, nlohmann::json())) ? entry[key.max].get<double>() : 0.0;
                row.errorUnit = key.unit;
                found = true;
                break;
            }
        if (!found) throw texgraph::Error(where + ": no error measurement");
        rows.push_back(std::move(row));
    }
    return rows;
}

void markFrontsAndDefaults(std::vector<LedgerRow>& rows) {
    for (LedgerRow& row : rows) {
        row.pareto = std::none_of(rows.begin(), rows.end(), [&](const LedgerRow& other) {
            const bool sameTechnique = other.technique == row.technique && other.errorUnit == row.errorUnit;
            const bool noWorse = other.medianMs <= row.medianMs && other.error <= row.error;
            const bool better = other.medianMs < row.medianMs || other.error < row.error;
            return &other != &row && sameTechnique && noWorse && better;
        });
        // A setting the environment chose (lavapipe's other sampling path) is never the default.
        const std::string padded = " " + row.setting + " ";
        const auto has = [&](const std::string& part) {
            return padded.find(" " + part + " ") != std::string::npos;
        };
        const auto defaults = kDefaults.find(row.technique);
        row.isDefault =
            padded.find(" gallivm=") == std::string::npos &&
            (defaults != kDefaults.end() ? std::all_of(defaults->second.begin(), defaults->second.end(), has)
                                         : has("form=multitexture"));
    }
}

nlohmann::json ledgerJson(const std::vector<LedgerRow>& rows, const nlohmann::json& machine) {
    nlohmann::json out = nlohmann::json::array();
    for (const LedgerRow& row : rows)
        out.push_back(
            {{"benchmark", row.benchmark},
             {"technique", row.technique},
             {"setting", row.setting},
             {"median_ms", row.medianMs},
             {"spread_ms", row.spreadMs},
             {"frames", row.frames},
             {"wall_median_ms", row.wallMedianMs},
             {"wall_spread_ms", row.wallSpreadMs},
             {"rms_error", row.error},
             {"max_error", row.maxError},
             {"error_unit", row.errorUnit},
             // JSON has no infinity: an exact match has no finite PSNR.
             {"psnr_db", std::isfinite(row.psnrDb()) ? nlohmann::json(row.psnrDb()) : nlohmann::json()},
             {"pareto", row.pareto},
             {"default", row.isDefault}});
    return {{"machine", machine}, {"rows", out}};
}

std::string ledgerCsv(const std::vector<LedgerRow>& rows) {
    auto quoted = [](const std::string& text) {
        std::string out = "\"";
        for (const char c : text)
            out += c == '"' ? std::string("\"\"") : std::string(1, c);
        return out + "\"";
    };
    std::ostringstream csv;
    csv << "benchmark,technique,setting,median_ms,spread_ms,frames,wall_median_ms,wall_spread_ms,rms_error,"
           "max_error,error_unit,psnr_db,pareto,default\n";
    for (const LedgerRow& row : rows)
        csv << quoted(row.benchmark) << "," << quoted(row.technique) << "," << quoted(row.setting) << ","
            << row.medianMs << "," << row.spreadMs << "," << row.frames << "," << row.wallMedianMs << ","
            << row.wallSpreadMs << "," << row.error << "," << row.maxError << "," << quoted(row.errorUnit)
            << "," << psnrText(row) << "," << (row.pareto ? 1 : 0) << "," << (row.isDefault ? 1 : 0) << "\n";
    return csv.str();
}

std::string ledgerMarkdown(const std::vector<LedgerRow>& rows) {
    std::map<std::string, std::vector<const LedgerRow*>> byTechnique;
    for (const LedgerRow& row : rows)
        if (row.pareto || row.isDefault) byTechnique[row.technique].push_back(&row);
    std::ostringstream md;
    md << "| technique | setting | GPU ms | wall ms | RMS error | PSNR dB | "
          "|\n|---|---|---|---|---|---|---|\n";
    for (auto& [technique, entries] : byTechnique) {
        std::sort(entries.begin(), entries.end(),
                  [](const LedgerRow* a, const LedgerRow* b) { return a->medianMs < b->medianMs; });
        for (const LedgerRow* row : entries) {
            char numbers[128];
            std::snprintf(numbers, sizeof numbers, "%.3f | %.3f | %.4g %s | %s", row->medianMs,
                          row->wallMedianMs, row->error, row->errorUnit.c_str(), psnrText(*row).c_str());
            md << "| " << technique << " | " << row->setting << " | " << numbers << " | "
               << (row->isDefault ? (row->pareto ? "default, front" : "default") : "front") << " |\n";
        }
    }
    return md.str();
}

} // namespace texbench
