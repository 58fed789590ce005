// The scripted mode's timed events (docs/viewer.md): one per line,
//   FRAME EVENT ARGUMENTS...      e.g.  "10 orbit 30 0", "25 key T", "40 resize 320 200"
// and a line whose first word starts with '#' is a comment (`append` may
// write '#' into a shader). Events run at the start of their frame, in file order.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace xilight::view {

class ScriptError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ScriptEvent {
    enum class Kind {
        orbit,       // orbit YAW PITCH: degrees, as a mouse drag turns the camera
        zoom,        // zoom STEPS: as the mouse wheel; > 0 closer
        key,         // key NAME: a key press (controls.hpp)
        resize,      // resize WIDTH HEIGHT: the window's size
        screenshot,  // screenshot FILE: as the screenshot key, into FILE
        capture,     // capture FILE: what the window shows in this frame, into FILE
        append,      // append FILE TEXT...: appends a line to FILE in the --shaders folder
        time,        // time SECONDS: the animation's pose at that time, paused there
    };
    std::uint64_t frame = 0;
    Kind kind = Kind::key;
    glm::vec2 amount{0.0f};  // orbit: yaw, pitch; zoom: x; resize: width, height
    std::string name;        // key: its name; screenshot, capture, append: the file
    std::string text;        // append: the line
    double seconds = 0.0;    // time
    int line = 0;            // in the script, for messages
};

// Parses a whole script; throws ScriptError "SOURCE:LINE: problem". The
// events come back sorted by frame, keeping file order within a frame.
std::vector<ScriptEvent> parse_script(std::string_view text, const std::string& source);

}  // namespace xilight::view
