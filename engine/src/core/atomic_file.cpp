#include "texgraph/atomic_file.hpp"

#include "texgraph/error.hpp"

#include <atomic>
#include <chrono>
#include <fstream>
#include <string>
#include <system_error>
#include <unistd.h>

namespace texgraph {
namespace {

std::filesystem::path temporaryNameFor(const std::filesystem::path& destination) {
    static std::atomic<unsigned> counter{0}; // distinguishes threads of one process; the pid, processes
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    // Hidden (leading dot) so that folder listings and globs do not pick up a half-written file.
    auto name = "." + destination.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                std::to_string(counter.fetch_add(1)) + "-" + std::to_string(stamp);
    // Keep the real extension last: some writers (OpenImageIO) pick the format from it.
    name += destination.extension().string();
    return destination.parent_path() / name;
}

} // namespace

void replaceFileAtomically(
    const std::filesystem::path& destination,
    const std::function<void(const std::filesystem::path& temporary)>& writeTemporary) {
    std::error_code ec;
    if (!destination.parent_path().empty()) {
        std::filesystem::create_directories(destination.parent_path(), ec);
        if (ec) throw Error(destination.string() + ": cannot create its folder: " + ec.message());
    }
    const auto temporary = temporaryNameFor(destination);
    try {
        writeTemporary(temporary);
    } catch (...) {
        std::filesystem::remove(temporary, ec);
        throw;
    }
    std::filesystem::rename(temporary, destination, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw Error(destination.string() + ": cannot write: " + ec.message());
    }
}

void writeFileAtomically(const std::filesystem::path& destination, std::span<const std::byte> bytes) {
    replaceFileAtomically(destination, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out) throw Error(destination.string() + ": cannot write");
    });
}

} // namespace texgraph
