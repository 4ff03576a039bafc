// The fuzz targets without libFuzzer, for the test suite: every file under the paths given is run as it is,
// then as a fixed number of mutated copies (bits flipped, bytes overwritten, ranges deleted or repeated, the
// end cut off), drawn from a seeded generator so that every run tries the same inputs. A failure is what it
// is under libFuzzer: an exception other than texgraph::Error, a crash, or a sanitizer report.
//   fuzz_<target>_replay [--mutations N] PATH...    (paths that do not exist are skipped, and said so)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

// xorshift64: small, and the same sequence on every machine.
struct Random {
    std::uint64_t state;
    std::uint64_t next() {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        return state;
    }
    std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

std::vector<std::uint8_t> mutated(std::vector<std::uint8_t> bytes, Random& random) {
    const int edits = 1 + static_cast<int>(random.below(4));
    for (int e = 0; e < edits && !bytes.empty(); ++e) {
        const std::size_t at = random.below(bytes.size());
        switch (random.below(6)) {
        case 0:
            bytes[at] ^= static_cast<std::uint8_t>(1u << random.below(8));
            break;
        case 1:
            bytes[at] = static_cast<std::uint8_t>(random.next());
            break;
        case 2:
            bytes[at] = random.below(2) ? 0x00 : 0xff;
            break;
        case 3:
            bytes.erase(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                        bytes.begin() +
                            static_cast<std::ptrdiff_t>(std::min(bytes.size(), at + 1 + random.below(16))));
            break;
        case 4: {
            const std::size_t length = std::min(bytes.size() - at, 1 + random.below(16));
            const std::vector<std::uint8_t> copy(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                                                 bytes.begin() + static_cast<std::ptrdiff_t>(at + length));
            bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(random.below(bytes.size())),
                         copy.begin(), copy.end());
            break;
        }
        default:
            bytes.resize(at);
            break;
        }
    }
    return bytes;
}

} // namespace

int main(int argc, char** argv) {
    int mutations = 100;
    std::vector<std::filesystem::path> files;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--mutations") == 0 && i + 1 < argc) {
            mutations = std::atoi(argv[++i]);
            continue;
        }
        const std::filesystem::path path(argv[i]);
        if (!std::filesystem::exists(path)) {
            std::printf("skipped %s: it does not exist\n", path.c_str());
            continue;
        }
        if (std::filesystem::is_directory(path)) {
            for (const auto& entry : std::filesystem::recursive_directory_iterator(path))
                if (entry.is_regular_file()) files.push_back(entry.path());
        } else {
            files.push_back(path);
        }
    }
    std::sort(files.begin(), files.end());
    std::size_t runs = 0;
    for (std::size_t f = 0; f < files.size(); ++f) {
        std::ifstream in(files[f], std::ios::binary);
        const std::vector<std::uint8_t> seed((std::istreambuf_iterator<char>(in)),
                                             std::istreambuf_iterator<char>());
        LLVMFuzzerTestOneInput(seed.data(), seed.size());
        ++runs;
        // Large seeds (whole textures) run once: their mutations would cost seconds each.
        if (seed.size() > 256 * 1024) continue;
        Random random{0x9e3779b97f4a7c15ull ^ (f + 1)};
        for (int m = 0; m < mutations; ++m, ++runs) {
            const auto input = mutated(seed, random);
            LLVMFuzzerTestOneInput(input.data(), input.size());
        }
    }
    std::printf("%zu inputs from %zu seed files, no finding\n", runs, files.size());
    return files.empty() ? 1 : 0;
}
