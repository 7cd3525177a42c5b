#include "tools/texel-view/viewer_window.h"

#include "engine/core/error.h"
#include "engine/vk/check.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

namespace texel {
namespace {

// GLFW's last error text, as its error callback reported it.
std::string& lastGlfwError() {
    static std::string text;
    return text;
}

} // namespace

std::string glfwError() {
    const std::string& t = lastGlfwError();
    return t.empty() ? "no reason given (is DISPLAY set? try xvfb-run)"
                     : t + " (is DISPLAY set? try xvfb-run)";
}

GlfwSession::GlfwSession() {
    glfwSetErrorCallback([](int, const char* text) { lastGlfwError() = text ? text : ""; });
    if (!glfwInit()) throw Error("GLFW could not initialize: " + glfwError());
    if (!glfwVulkanSupported()) {
        glfwTerminate(); // the destructor does not run for a constructor that throws
        throw Error("GLFW found no Vulkan loader");
    }
}

GlfwSession::~GlfwSession() {
    glfwTerminate();
}

std::vector<std::string> glfwInstanceExtensions() {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    std::vector<std::string> extensions;
    for (uint32_t i = 0; i < count; ++i)
        extensions.emplace_back(names[i]);
    return extensions;
}

Window::Window(uint32_t w, uint32_t h, const std::string& title) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    window = glfwCreateWindow(int(w), int(h), title.c_str(), nullptr, nullptr);
    if (!window) throw Error("could not open a window: " + glfwError());
}

Window::~Window() {
    glfwDestroyWindow(window);
}

WindowSurface::WindowSurface(Context& ctx, GLFWwindow* window) : instance(ctx.instance()) {
    TEXEL_VK(glfwCreateWindowSurface(instance, window, nullptr, &surface));
}

WindowSurface::~WindowSurface() {
    vkDestroySurfaceKHR(instance, surface, nullptr);
}

ImGuiSession::ImGuiSession(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini: every run starts with one layout
    ImGui::StyleColorsDark();
    if (!ImGui_ImplGlfw_InitForVulkan(window, true))
        throw Error("ImGui's GLFW backend could not start");
}

ImGuiSession::~ImGuiSession() {
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

} // namespace texel
