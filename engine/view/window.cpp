#define GLFW_INCLUDE_VULKAN
#include "view/window.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <string>

namespace xilight::view {
namespace {

std::string glfw_error() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown GLFW error";
}

}  // namespace

Window::Window(glm::uvec2 size, const std::string& title) {
    if (!glfwInit()) throw WindowError("cannot open a window: " + glfw_error());
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw WindowError("cannot open a window: GLFW finds no Vulkan loader");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    window_ = glfwCreateWindow(int(size.x), int(size.y), title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string why = glfw_error();
        glfwTerminate();
        throw WindowError("cannot open a window: " + why);
    }
    glfwSetWindowUserPointer(window_, this);
    // Installed before the panel's ImGui back end, which chains to them.
    glfwSetKeyCallback(window_, &Window::on_key);
    glfwSetMouseButtonCallback(window_, &Window::on_button);
    glfwSetCursorPosCallback(window_, &Window::on_cursor);
    glfwSetScrollCallback(window_, &Window::on_scroll);
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

std::vector<const char*> Window::instance_extensions() const {
    std::uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    return {names, names + count};
}

VkSurfaceKHR Window::create_surface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    const VkResult result = glfwCreateWindowSurface(instance, window_, nullptr, &surface);
    if (result != VK_SUCCESS) throw WindowError("cannot create a Vulkan surface for the window: " + glfw_error());
    return surface;
}

glm::uvec2 Window::framebuffer_size() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {std::uint32_t(std::max(w, 0)), std::uint32_t(std::max(h, 0))};
}

bool Window::should_close() const { return glfwWindowShouldClose(window_); }
void Window::close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::poll() { glfwPollEvents(); }
void Window::wait() { glfwWaitEventsTimeout(0.1); }

std::vector<InputEvent> Window::take_input() {
    std::vector<InputEvent> events;
    events.swap(input_);
    return events;
}

bool Window::resize(glm::uvec2 size, double seconds) {
    glfwSetWindowSize(window_, int(size.x), int(size.y));
    const double deadline = glfwGetTime() + seconds;
    while (framebuffer_size() != size && glfwGetTime() < deadline) glfwWaitEventsTimeout(0.01);
    return framebuffer_size() == size;
}

void Window::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void Window::on_key(GLFWwindow* w, int key, int, int action, int) {
    if (action == GLFW_RELEASE) return;
    static_cast<Window*>(glfwGetWindowUserPointer(w))->input_.push_back({InputEvent::Kind::key, key, {}});
}

void Window::on_button(GLFWwindow* w, int button, int action, int) {
    auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    self->dragging_ = action == GLFW_PRESS;
    glfwGetCursorPos(w, &self->cursor_.x, &self->cursor_.y);
}

void Window::on_cursor(GLFWwindow* w, double x, double y) {
    auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
    const glm::dvec2 now(x, y);
    if (self->dragging_) self->input_.push_back({InputEvent::Kind::drag, 0, glm::vec2(now - self->cursor_)});
    self->cursor_ = now;
}

void Window::on_scroll(GLFWwindow* w, double, double dy) {
    static_cast<Window*>(glfwGetWindowUserPointer(w))->input_.push_back({InputEvent::Kind::scroll, 0, {0.0f, float(dy)}});
}

}  // namespace xilight::view
