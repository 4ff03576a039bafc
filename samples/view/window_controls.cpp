// GLFW's callbacks: mouse drags orbit and pan, the wheel zooms, keys switch looks, dropped files are kept
// for the window's loop; a pointer the panel owns moves nothing.
#include "window_controls.hpp"

#include "texgraph/tone_map.hpp"
#include "view_panel.hpp"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <cmath>

namespace texview {
namespace {

Controls& controlsOf(GLFWwindow* window) {
    return *static_cast<Controls*>(glfwGetWindowUserPointer(window));
}

void onKey(GLFWwindow* window, int key, int, int action, int mods) {
    if (action != GLFW_PRESS) return;
    Controls& c = controlsOf(window);
    c.changed = true;
    const int views = static_cast<int>(std::size(texgraph::kViewDebugViews));
    switch (key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
    case GLFW_KEY_D:
        c.debug = (c.debug + ((mods & GLFW_MOD_SHIFT) ? views - 1 : 1)) % views;
        break;
    case GLFW_KEY_S:
        c.classic = !c.classic;
        break;
    case GLFW_KEY_R:
        c.yaw = c.initial[0], c.pitch = c.initial[1], c.distance = c.initial[2], c.pan = glm::vec3(0.0f);
        c.camera = -1;
        break;
    case GLFW_KEY_C: // the file's cameras in turn, then the orbit camera again
        c.camera = c.camera + 1 < c.cameras ? c.camera + 1 : -1;
        break;
    case GLFW_KEY_F12:
        c.screenshot = true;
        break;
    case GLFW_KEY_TAB:
        c.panel = !c.panel;
        break;
    case GLFW_KEY_V:
        c.variant = c.variant + 1 < c.variants ? c.variant + 1 : -1;
        break;
    case GLFW_KEY_SPACE:
        c.playing = c.animated && !c.playing;
        break;
    case GLFW_KEY_T: { // the tone curves in turn (Shift: backwards)
        const int curves = static_cast<int>(texgraph::toneMappers().size());
        c.toneMapper = (c.toneMapper + ((mods & GLFW_MOD_SHIFT) ? curves - 1 : 1)) % curves;
        break;
    }
    case GLFW_KEY_EQUAL: // half a stop brighter or darker
    case GLFW_KEY_KP_ADD:
        c.exposureStops += 0.5f;
        break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
        c.exposureStops -= 0.5f;
        break;
    case GLFW_KEY_RIGHT_BRACKET: // the environment turned by 15 degrees either way
        c.environmentYaw += 15.0f;
        break;
    case GLFW_KEY_LEFT_BRACKET:
        c.environmentYaw -= 15.0f;
        break;
    default:
        break;
    }
}

void onButton(GLFWwindow* window, int button, int action, int) {
    Controls& c = controlsOf(window);
    glfwGetCursorPos(window, &c.lastX, &c.lastY);
    const bool pressed = action == GLFW_PRESS;
    c.changed = true;
    if (pressed && c.overPanel(window)) return; // the panel's click
    if (button == GLFW_MOUSE_BUTTON_LEFT) c.dragging = pressed;
    if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) c.panning = pressed;
}

void onCursor(GLFWwindow* window, double x, double y) {
    Controls& c = controlsOf(window);
    const auto dx = static_cast<float>(x - c.lastX), dy = static_cast<float>(y - c.lastY);
    c.lastX = x, c.lastY = y;
    c.changed =
        c.changed || c.dragging || c.panning || c.overPanel(window); // the panel highlights what it is over
    if (c.dragging) c.yaw -= 0.3f * dx, c.pitch = std::clamp(c.pitch + 0.3f * dy, -89.0f, 89.0f);
    const float distance = c.distance > 0 ? c.distance : c.framedDistance;
    if (c.panning) c.pan += (-dx * c.right + dy * c.up) * (distance * 0.002f);
}

void onScroll(GLFWwindow* window, double, double amount) {
    Controls& c = controlsOf(window);
    c.changed = true;
    if (c.overPanel(window)) return;
    c.distance =
        (c.distance > 0 ? c.distance : c.framedDistance) * std::pow(0.9f, static_cast<float>(amount));
}

void onResize(GLFWwindow* window, int, int) {
    controlsOf(window).resized = controlsOf(window).changed = true;
}

void onDrop(GLFWwindow* window, int count, const char** paths) {
    Controls& c = controlsOf(window);
    c.dropped.insert(c.dropped.end(), paths, paths + count);
    c.changed = true;
}

void onRefresh(GLFWwindow* window) {
    controlsOf(window).changed = true;
}

} // namespace

bool Controls::overPanel(GLFWwindow* window) const {
    double x = 0, y = 0;
    glfwGetCursorPos(window, &x, &y);
    return panel && panelShown && panelShown->ownsPointer(x, y);
}

void installControls(GLFWwindow* window, Controls& controls) {
    glfwSetWindowUserPointer(window, &controls);
    glfwSetKeyCallback(window, onKey);
    glfwSetMouseButtonCallback(window, onButton);
    glfwSetCursorPosCallback(window, onCursor);
    glfwSetScrollCallback(window, onScroll);
    glfwSetFramebufferSizeCallback(window, onResize);
    glfwSetWindowRefreshCallback(window, onRefresh);
    glfwSetDropCallback(window, onDrop);
}

} // namespace texview
