// texgraph-view's window input: what the mouse, the keys and dropped files have asked of the view, written
// by GLFW's callbacks (installControls) and read by the window's loop once per frame.
#pragma once

#include "texgraph/view_frame.hpp"

#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

struct GLFWwindow;

namespace texview {

class ViewPanel;

// What the input has done to the view since the window opened; GLFW's callbacks write it.
struct Controls {
    float yaw = 0, pitch = 0, distance = 0; // distance 0: framed
    glm::vec3 pan{0.0f};
    int debug = 0;
    int camera = -1, cameras = 0; // the file's camera shown, -1: the orbit camera
    bool classic = false, screenshot = false, resized = false;
    bool playing = false, animated = false; // Space toggles playing where the scene has animations
    int variant = -1, variants = 0;         // the material variant drawn, -1: the file's materials
    int toneMapper = 0;                     // index into texgraph::toneMappers()
    float exposureStops = 0.0f;             // the exposure is 2^stops times the command line's
    float environmentYaw = 0.0f;            // degrees added to the command line's turn of the environment
    float environmentStops = 0.0f;          // its intensity is 2^stops times the command line's
    bool changed = true; // something to draw anew: the first frame, input, a resize, a request to redraw
    bool panel = true;   // the on-screen panel shown (Tab)
    std::vector<std::string> dropped;         // files dropped on the window since the last frame
    const ViewPanel* panelShown = nullptr;    // while shown: the pointer over it does not move the camera
    bool overPanel(GLFWwindow* window) const; // the pointer is the panel's (ViewPanel::ownsPointer)
    bool dragging = false, panning = false;
    double lastX = 0, lastY = 0;
    std::array<float, 3> initial{};
    float framedDistance = 1.0f;
    glm::vec3 right{1, 0, 0}, up{0, 1, 0};
};

// Makes `controls` the window's user pointer and installs the callbacks that write it (before the panel's,
// which chain to them).
void installControls(GLFWwindow* window, Controls& controls);

} // namespace texview
