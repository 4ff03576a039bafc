#include "texgraph/atomic_file.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/pipeline.hpp"

#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

namespace texgraph {
namespace {

std::vector<char> readWholeFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return {};
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace

PipelineCache::PipelineCache(const Context& context, std::filesystem::path file) : file_(std::move(file)) {
    // The driver validates the header (vendor, device, cache UUID) and ignores data from another driver.
    const auto data = file_.empty() ? std::vector<char>{} : readWholeFile(file_);
    try {
        cache_ = vk::raii::PipelineCache(
            context.device(),
            vk::PipelineCacheCreateInfo{.initialDataSize = data.size(), .pInitialData = data.data()});
        loadedFromDisk_ = !data.empty();
    } catch (const vk::SystemError&) {
        cache_ = vk::raii::PipelineCache(context.device(), vk::PipelineCacheCreateInfo{});
    }
}

PipelineCache::~PipelineCache() {
    if (file_.empty() || !*cache_) return;
    try {
        save();
    } catch (const std::exception& e) {
        std::cerr << "texgraph: warning: " << e.what() << "\n";
    }
}

void PipelineCache::save() const {
    if (file_.empty()) return;
    const auto data = cache_.getData();
    writeFileAtomically(file_, std::as_bytes(std::span(data)));
}

} // namespace texgraph
