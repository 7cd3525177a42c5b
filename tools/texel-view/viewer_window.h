#pragma once
// GLFW's lifetime and its error text, the viewer's window and its Vulkan surface, and ImGui's
// context over the window: each made by its constructor and released by its destructor, so the
// viewer declares them in the order they need each other.
#include "engine/vk/context.h"

#include <string>
#include <vector>

struct GLFWwindow;

namespace texel {

// GLFW's own words for its last error and the usual remedy, for our messages.
std::string glfwError();

// glfwInit, with GLFW's error callback installed first so that a failure has GLFW's reason; a
// GLFW without a Vulkan loader is an error too. glfwTerminate at the end.
struct GlfwSession {
    GlfwSession();
    ~GlfwSession();
    GlfwSession(const GlfwSession&) = delete;
    GlfwSession& operator=(const GlfwSession&) = delete;
};

// The instance extensions GLFW needs for a window surface.
std::vector<std::string> glfwInstanceExtensions();

// A window with no client API (Vulkan draws into it), `w` x `h` pixels.
struct Window {
    GLFWwindow* window = nullptr;
    Window(uint32_t w, uint32_t h, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;
};

// The window's Vulkan surface, destroyed before the instance.
struct WindowSurface {
    VkInstance instance = VK_NULL_HANDLE;
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    WindowSurface(Context& ctx, GLFWwindow* window);
    ~WindowSurface();
    WindowSurface(const WindowSurface&) = delete;
    WindowSurface& operator=(const WindowSurface&) = delete;
};

// ImGui's context and its GLFW backend (input, display size, time), for one window. Made after
// the viewer's own input callbacks (viewer_input.h): the backend chains to them.
struct ImGuiSession {
    explicit ImGuiSession(GLFWwindow* window);
    ~ImGuiSession();
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;
};

} // namespace texel
