#include "tools/texel-view/viewer_input.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>

namespace texel {

double wallSeconds() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

// The callbacks are installed before ImGui's GLFW backend, which chains to them; each asks ImGui
// whether the panel takes the event.
Input::Input(GLFWwindow* window, const Camera& start) : orbit(start) {
    glfwSetWindowUserPointer(window, this);
    glfwGetCursorPos(window, &lastX, &lastY);
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
        auto* in = static_cast<Input*>(glfwGetWindowUserPointer(w));
        // The drag starts where the cursor callback last put the cursor: reading
        // glfwGetCursorPos here would give the position after motion that arrived in the same
        // poll, and a fast drag would be lost.
        const bool press = action == GLFW_PRESS && !ImGui::GetIO().WantCaptureMouse;
        if (button == GLFW_MOUSE_BUTTON_LEFT) {
            const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
            in->dragging = press && !shift;
            in->shiftPanning = press && shift;
        } else if (button == GLFW_MOUSE_BUTTON_RIGHT) {
            in->rightPanning = press;
        }
    });
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
        auto* in = static_cast<Input*>(glfwGetWindowUserPointer(w));
        // Cursor positions are in the window's coordinates, as its size is: a drag's angle and a
        // pan's distance are fractions of the window, the same at any size.
        int width = 0, height = 0;
        if (in->dragging || in->shiftPanning || in->rightPanning)
            glfwGetWindowSize(w, &width, &height);
        if (in->dragging) {
            in->orbit.drag(x - in->lastX, y - in->lastY, width);
            in->stamp();
        }
        if (in->shiftPanning || in->rightPanning) {
            in->orbit.pan(x - in->lastX, y - in->lastY, height);
            in->stamp();
        }
        in->lastX = x, in->lastY = y;
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
        if (ImGui::GetIO().WantCaptureMouse) return;
        auto* in = static_cast<Input*>(glfwGetWindowUserPointer(w));
        in->orbit.zoom(dy);
        in->stamp();
    });
    glfwSetWindowIconifyCallback(window, [](GLFWwindow* w, int iconified) {
        static_cast<Input*>(glfwGetWindowUserPointer(w))->iconified = iconified == GLFW_TRUE;
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
        auto* in = static_cast<Input*>(glfwGetWindowUserPointer(w));
        in->keys.push_back(key);
        in->stamp();
    });
}

} // namespace texel
