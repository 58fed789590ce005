// The viewer's GLFW window: a Vulkan surface, its size, and the mouse and
// keyboard input, queued as events for the viewer to take each frame.
#pragma once

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>
#include <vector>

struct GLFWwindow;

namespace xilight::view {

// No display to open a window on, or no Vulkan support in GLFW.
class WindowError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct InputEvent {
    enum class Kind { key, drag, scroll };
    Kind kind = Kind::key;
    int key = 0;             // key: the GLFW key, pressed or repeating
    glm::vec2 delta{0.0f};   // drag: pixels the cursor moved with the left button held; scroll: y, wheel steps
};

class Window {
public:
    Window(glm::uvec2 size, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // The instance extensions a surface on this window needs.
    std::vector<const char*> instance_extensions() const;
    VkSurfaceKHR create_surface(VkInstance instance) const;

    glm::uvec2 framebuffer_size() const;  // 0x0 while minimised
    bool should_close() const;
    void close();
    void poll();                           // handles pending window events, queues input
    void wait();                           // blocks until some window event arrives
    std::vector<InputEvent> take_input();

    // Asks for a new size and waits (up to `seconds`) until the window has it.
    bool resize(glm::uvec2 size, double seconds);
    void set_title(const std::string& title);
    GLFWwindow* handle() const { return window_; }

private:
    static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void on_button(GLFWwindow* w, int button, int action, int mods);
    static void on_cursor(GLFWwindow* w, double x, double y);
    static void on_scroll(GLFWwindow* w, double dx, double dy);

    GLFWwindow* window_ = nullptr;
    std::vector<InputEvent> input_;
    bool dragging_ = false;
    glm::dvec2 cursor_{0.0};
};

}  // namespace xilight::view
