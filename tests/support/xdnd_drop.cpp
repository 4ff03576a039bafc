// The XDND drag source: freedesktop.org's XDND protocol, version 5 (XdndEnter with the type in the message,
// XdndPosition, XdndStatus from the target, XdndDrop, the selection converted to text/uri-list, and
// XdndFinished), through Xlib.
#include "xdnd_drop.hpp"

#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <array>
#include <chrono>
#include <memory>
#include <thread>

namespace texgraph::testing {
namespace {

void sendClientMessage(Display* display, Window to, Atom type, const std::array<long, 5>& data) {
    XEvent event{};
    event.xclient.type = ClientMessage;
    event.xclient.display = display;
    event.xclient.window = to;
    event.xclient.message_type = type;
    event.xclient.format = 32;
    for (int i = 0; i < 5; ++i)
        event.xclient.data.l[i] = data[static_cast<std::size_t>(i)];
    XSendEvent(display, to, False, NoEventMask, &event);
    XFlush(display);
}

} // namespace

std::string dropFilesOnWindow(const std::string& windowId, const std::vector<std::filesystem::path>& files) {
    std::unique_ptr<Display, int (*)(Display*)> display(XOpenDisplay(nullptr), XCloseDisplay);
    if (!display) return "cannot open the display";
    Display* d = display.get();
    const Window target = std::stoul(windowId);
    const Window source = XCreateSimpleWindow(d, DefaultRootWindow(d), 0, 0, 1, 1, 0, 0, 0);
    const auto atom = [&](const char* name) { return XInternAtom(d, name, False); };
    const Atom selection = atom("XdndSelection"), uriList = atom("text/uri-list"),
               copy = atom("XdndActionCopy");
    XSetSelectionOwner(d, selection, source, CurrentTime);
    std::string uris;
    for (const auto& file : files)
        uris += "file://" + std::filesystem::absolute(file).string() + "\r\n";

    sendClientMessage(d, target, atom("XdndEnter"),
                      {static_cast<long>(source), 5L << 24, static_cast<long>(uriList), 0, 0});
    sendClientMessage(
        d, target, atom("XdndPosition"),
        {static_cast<long>(source), 0, (20L << 16) | 20L, CurrentTime, static_cast<long>(copy)});
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    bool accepted = false, dropped = false;
    while (std::chrono::steady_clock::now() < deadline) {
        if (!XPending(d)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
            continue;
        }
        XEvent event;
        XNextEvent(d, &event);
        if (event.type == ClientMessage && event.xclient.message_type == atom("XdndStatus")) {
            accepted = (event.xclient.data.l[1] & 1) != 0;
            if (!accepted) return "the window does not accept text/uri-list";
            if (!dropped)
                sendClientMessage(d, target, atom("XdndDrop"),
                                  {static_cast<long>(source), 0, CurrentTime, 0, 0});
            dropped = true;
        } else if (event.type == SelectionRequest) {
            // The target asks for the dropped data: the URIs, one per line, in the property it names.
            const XSelectionRequestEvent& request = event.xselectionrequest;
            XChangeProperty(d, request.requestor, request.property, request.target, 8, PropModeReplace,
                            reinterpret_cast<const unsigned char*>(uris.data()),
                            static_cast<int>(uris.size()));
            XEvent reply{};
            reply.xselection.type = SelectionNotify;
            reply.xselection.display = d;
            reply.xselection.requestor = request.requestor;
            reply.xselection.selection = request.selection;
            reply.xselection.target = request.target;
            reply.xselection.property = request.property;
            reply.xselection.time = request.time;
            XSendEvent(d, request.requestor, False, NoEventMask, &reply);
            XFlush(d);
        } else if (event.type == ClientMessage && event.xclient.message_type == atom("XdndFinished")) {
            XDestroyWindow(d, source);
            return "";
        }
    }
    XDestroyWindow(d, source);
    return accepted ? "the window did not finish the drop within 5 s"
                    : "the window did not answer XdndPosition";
}

} // namespace texgraph::testing
