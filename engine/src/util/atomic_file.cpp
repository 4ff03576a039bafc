#include "texgraph/atomic_file.hpp"

#include "texgraph/error.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <system_error>

namespace texgraph {
namespace {

std::filesystem::path temporaryNameFor(const std::filesystem::path& destination) {
    // Random, so that concurrent writers (threads or processes) never share a temporary; no shared state.
    std::random_device entropy;
    const std::uint64_t suffix = (static_cast<std::uint64_t>(entropy()) << 32) ^ entropy();
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(suffix));
    // Hidden (leading dot) so that folder listings and globs do not pick up a half-written file; the real
    // extension stays last because some writers (OpenImageIO) choose the format from it.
    return destination.parent_path() /
           ("." + destination.stem().string() + ".tmp-" + hex + destination.extension().string());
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
