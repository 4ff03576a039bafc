// Drops files on an X11 window as a file manager does, by the XDND protocol (version 5): a drag source of
// its own announces text/uri-list, moves over the window, drops, and hands over the files' URIs when the
// window asks for the selection. For window tests on a virtual display (Xvfb has no file manager).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace texgraph::testing {

// Drops `files` on window `window` (its X id, as xdotool prints it) of the display DISPLAY names, and waits
// up to five seconds for the window to say it has finished. Returns an empty string, or what went wrong.
std::string dropFilesOnWindow(const std::string& window, const std::vector<std::filesystem::path>& files);

} // namespace texgraph::testing
