// Advice to the kernel for large buffers about to be touched for the first time.
#pragma once

#include <cstddef>

namespace texgraph {

// Asks for transparent huge pages over the whole 2 MiB pages inside [data, data + bytes), for buffers of 8
// MiB or more that have been allocated but not yet touched. Each first-touch fault then maps 2 MiB instead of
// 4 KiB: a 2048^2 RGBA float image is 64 MiB, 16,384 faults otherwise, which measured a third of decoding a
// large texture. Advice only: where the kernel gives no huge pages nothing changes, and nothing depends on
// it.
void adviseHugePages(void* data, std::size_t bytes);

} // namespace texgraph
