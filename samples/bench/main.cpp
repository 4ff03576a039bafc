// texgraph-bench: the speed/accuracy ledger. Runs every benchmark program (each in a child process, with its
// output in DIR/logs/), gathers their entries into one table of technique, setting, GPU time and error, marks
// each technique's Pareto front and default setting, and writes DIR/ledger.json, DIR/ledger.csv and
// DIR/ledger.png (error against time, log axes, by gnuplot), and the fronts and defaults as a table in
// DIR/ledger.md. --quick measures small renders and few frames,
// for a smoke test; --only TECHNIQUE runs the benchmarks whose name contains it.
#include "child_process.hpp"
#include "ledger.hpp"
#include "plot.hpp"
#include "program.hpp"
#include "progress_bar.hpp"
#include "texgraph/atomic_file.hpp"
#include "texgraph/error.hpp"

#include <algorithm>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <unistd.h>

namespace {

struct Benchmark {
    std::string name; // the program, next to texgraph-bench
    // The techniques its ledger holds rows of (a row of another is an error, so the table cannot go stale).
    std::vector<std::string> techniques;
    std::vector<std::string> full, quick;
    // A knob only the environment sets (lavapipe's float sampling path), and the tag its rows' settings get.
    std::map<std::string, std::string> environment = {};
    std::string tag = {};
    // What it measures against, where that may be absent (it then exits 77): skipped, and said so.
    std::string skippedWithout = {};
};

// What a benchmark program exits with where what it measures against is not installed.
constexpr int kSkippedExit = 77;

// Every benchmark with the arguments of a full run and of a quick one.
const std::vector<Benchmark> kBenchmarks{
    {"texgraph-bench-techniques",
     {"modulate2", "chain4", "dot3", "ab_plus_cd", "quake3"},
     {},
     {"--frames", "3", "--size", "64x64", "--error-size", "32x32"}},
    {"texgraph-bench-alpha",
     {"alpha_test", "alpha_blend", "alpha_coverage", "alpha_sharpened"},
     {},
     {"--frames", "3", "--size", "96x64"}},
    {"texgraph-bench-lightmap",
     {"lightmap_resolution", "lightmap_form"},
     {},
     {"--frames", "3", "--resolutions", "2,16", "--floor-size", "64x64", "--forms-resolution", "4",
      "--room-size", "96x64", "--error-size", "96x64"}},
    {"texgraph-bench-bake",
     {"bake_bounces", "bake_samples", "bake_resolution"},
     {},
     {"--points", "8", "--reference-samples", "2048", "--bounces", "0,1", "--samples", "64", "--resolutions", "16"}},
    {"texgraph-bench-bump",
     {"bump_plane", "bump_sphere", "bump_torus"},
     {},
     {"--frames", "3", "--size", "64x64", "--error-size", "96x96"}},
    {"texgraph-bench-displacement",
     {"displacement_torus"},
     {},
     {"--frames", "3", "--size", "64x64", "--error-size", "96x96", "--levels", "1", "4", "8"}},
    {"texgraph-bench-envmap",
     {"environment_mirror"},
     {},
     {"--frames", "3", "--size", "64x64", "--error-size", "96x96", "--sizes", "32", "128"}},
    {"texgraph-bench-coordinates",
     {"large_coordinates"},
     {},
     {"--frames", "3", "--size", "64x64", "--offsets", "0", "4096", "100000"}},
    {"texgraph-bench-filtering",
     {"filtering_ground"},
     {},
     {"--frames", "3", "--size", "96x48", "--error-size", "64x32"}},
    // The combine functions again on lavapipe's float (SoA) sampling path, in a child process of their own.
    {"texgraph-bench-techniques",
     {"modulate2", "chain4", "dot3", "ab_plus_cd", "quake3"},
     {},
     {"--frames", "3", "--size", "64x64", "--error-size", "32x32"},
     {{"GALLIVM_PERF", "no_aos_sampling"}},
     "gallivm=no_aos_sampling"},
    // And the filters, where the sampling path matters most.
    {"texgraph-bench-filtering",
     {"filtering_ground"},
     {},
     {"--frames", "3", "--size", "96x48", "--error-size", "64x32"},
     {{"GALLIVM_PERF", "no_aos_sampling"}},
     "gallivm=no_aos_sampling"},
    // texgraph's forms against OpenGL fixed function's on the same rasterizer, interleaved in one run.
    {"texgraph-bench-gl",
     {"vs_gl_stage1", "vs_gl_modulate2", "vs_gl_chain4", "vs_gl_ab_plus_cd"},
     {},
     {"--frames", "2", "--rounds", "1", "--size", "64x64"},
     {},
     {},
     "the OpenGL oracle (OSMesa, built with the tests)"},
    // Real glTF scenes: every form and intermediate of the pass graph.
    // (One technique per scene, named after it: "gltf_*" admits them all.)
    {"texgraph-bench-scenes",
     {"gltf_*"},
     {},
     {"--frames", "2", "--size", "64x64", "--scenes", "3"},
     {},
     {},
     "the shared glTF models (../shared/assets/models)"},
};

// The processor's name as the kernel reports it (x86 and most others: "model name").
std::string cpuModel() {
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line;
    while (std::getline(cpuinfo, line))
        if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos)
            return line.substr(line.find(':') + 2);
    return "unknown";
}

std::string utcDate() {
    const std::time_t now = std::time(nullptr);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d", std::gmtime(&now));
    return text;
}

std::filesystem::path ownFolder() {
    return std::filesystem::read_symlink("/proc/self/exe").parent_path();
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Run every benchmark and write the speed/accuracy ledger", "texgraph-bench");
    std::string out, only;
    bool quick = false;
    app.add_option("--out", out, "Folder for ledger.json, ledger.csv, ledger.png and the logs")->required();
    app.add_flag("--quick", quick, "Small renders and few frames: checks the ledger, not the machine");
    app.add_option(
        "--only", only,
        "Only this technique (e.g. environment_mirror), or the benchmarks whose name contains this");

    return texgraph::program::run(app, argc, argv, [&] {
        namespace fs = std::filesystem;
        const fs::path folder(out), logs = fs::path(out) / "logs";
        // --only a technique runs the benchmarks that measure it and keeps its rows; otherwise it picks
        // benchmarks by name.
        const auto measures = [&](const Benchmark& benchmark) {
            return std::find(benchmark.techniques.begin(), benchmark.techniques.end(), only) !=
                   benchmark.techniques.end();
        };
        const bool oneTechnique = std::any_of(kBenchmarks.begin(), kBenchmarks.end(), measures);
        std::vector<const Benchmark*> chosen;
        for (const Benchmark& benchmark : kBenchmarks)
            if (oneTechnique ? measures(benchmark) : benchmark.name.find(only) != std::string::npos)
                chosen.push_back(&benchmark);
        if (chosen.empty()) {
            std::string known;
            for (const Benchmark& benchmark : kBenchmarks)
                for (const std::string& technique : benchmark.techniques)
                    if (known.find(technique) == std::string::npos) known += " " + technique;
            throw texgraph::Error("--only " + only +
                                  ": no technique or benchmark is called that (techniques:" + known + ")");
        }
        fs::create_directories(logs);

        std::vector<texbench::LedgerRow> rows;
        std::set<std::string> devices;
        texgraph::program::ProgressBar bar("texgraph-bench");
        for (std::size_t i = 0; i < chosen.size(); ++i) {
            const Benchmark& benchmark = *chosen[i];
            bar.update("benchmarks", static_cast<double>(i) / static_cast<double>(chosen.size()));
            const std::string label = benchmark.name + (benchmark.tag.empty() ? "" : "-" + benchmark.tag);
            const fs::path part = logs / (label + ".json"), log = logs / (label + ".log");
            std::vector<std::string> arguments = quick ? benchmark.quick : benchmark.full;
            arguments.insert(arguments.end(), {"--json", part.string()});
            const bool built = fs::exists(ownFolder() / benchmark.name);
            const int status =
                built ? texbench::runChild(ownFolder() / benchmark.name, arguments, benchmark.environment, log)
                      : kSkippedExit;
            if (!benchmark.skippedWithout.empty() && status == kSkippedExit) {
                std::cout << "texgraph-bench: skipped " << benchmark.name << ": " << benchmark.skippedWithout
                          << " is not here\n";
                continue;
            }
            if (status != 0)
                throw texgraph::Error(benchmark.name + " failed (exit " + std::to_string(status) + "), see " +
                                      log.string());
            std::ifstream in(part);
            const auto document = nlohmann::json::parse(in, nullptr, false);
            if (document.is_discarded()) throw texgraph::Error(part.string() + ": not JSON");
            if (document.contains("device") && document["device"].is_string())
                devices.insert(document["device"].get<std::string>());
            for (auto& row : texbench::rowsOf(label, document)) {
                const auto listed = [&](const std::string& name) {
                    return name == row.technique ||
                           (name.ends_with('*') && row.technique.rfind(name.substr(0, name.size() - 1), 0) == 0);
                };
                if (std::none_of(benchmark.techniques.begin(), benchmark.techniques.end(), listed))
                    throw texgraph::Error(part.string() + ": technique \"" + row.technique +
                                          "\" is not in texgraph-bench's table for " + benchmark.name);
                if (!benchmark.tag.empty()) row.setting += " " + benchmark.tag;
                if (!oneTechnique || row.technique == only) rows.push_back(std::move(row));
            }
        }
        bar.update("benchmarks", 1.0);
        texbench::markFrontsAndDefaults(rows);

        char host[256] = {};
        gethostname(host, sizeof host - 1);
        const long cores = sysconf(_SC_NPROCESSORS_ONLN);
        const std::string cpu = cpuModel(), date = utcDate();
        std::string deviceList;
        for (const auto& device : devices)
            deviceList += (deviceList.empty() ? "" : ", ") + device;
        const nlohmann::json machine{
            {"host", host},
            {"cores", cores},
            {"cpu", cpu},
            {"devices", devices},
            {"date", date},
            {"quick", quick},
            {"note", "GPU time: median of timed frames after warm-up (wall: the host's clock around each "
                     "frame, submission to results); error: RMS"}};
        const std::string measuredOn = "Measured on " + (deviceList.empty() ? std::string("?") : deviceList) +
                                       ", " + cpu + ", " + std::to_string(cores) + " cores, " + date +
                                       (quick ? " (quick)" : "") + ".\n\n";
        auto write = [&](const char* name, const std::string& text) {
            texgraph::writeFileAtomically(folder / name, std::as_bytes(std::span(text.data(), text.size())));
        };
        write("ledger.json", texbench::ledgerJson(rows, machine).dump(2) + "\n");
        write("ledger.csv", texbench::ledgerCsv(rows));
        write("ledger.md", measuredOn + texbench::ledgerMarkdown(rows));
        texbench::plotLedger(rows, folder / "ledger.png", logs,
                             "texgraph ledger: RMS error against GPU time" +
                                 std::string(quick ? " (quick)" : ""));
        std::size_t front = 0;
        for (const auto& row : rows)
            front += row.pareto;
        std::cout << "texgraph-bench: " << rows.size() << " settings from " << chosen.size()
                  << " benchmarks, " << front << " on a Pareto front; wrote "
                  << (folder / "ledger.json").string() << ", ledger.csv, ledger.md, ledger.png\n";
    });
}
