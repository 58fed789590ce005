#include "view/script.hpp"

#include "view/controls.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace xilight::view {
namespace {

float number(const std::string& word, const std::string& where) {
    std::istringstream in(word);
    float value = 0.0f;
    char extra = 0;
    if (!(in >> value) || in >> extra) throw ScriptError(where + "expected a number, got '" + word + "'");
    return value;
}

ScriptEvent parse_line(const std::string& line, const std::string& where) {
    std::istringstream in(line);
    std::string frame_word, kind;
    in >> frame_word >> kind;
    ScriptEvent e;
    const auto [end, error] = std::from_chars(frame_word.data(), frame_word.data() + frame_word.size(), e.frame);
    if (error != std::errc() || end != frame_word.data() + frame_word.size()) {
        throw ScriptError(where + "expected a frame number first, got '" + frame_word + "'");
    }
    if (kind == "append") {
        e.kind = ScriptEvent::Kind::append;
        in >> e.name;
        std::getline(in >> std::ws, e.text);
        if (e.name.empty() || e.text.empty()) throw ScriptError(where + "'append' takes a file and the text of a line");
        return e;
    }
    std::vector<std::string> args;
    for (std::string word; in >> word;) args.push_back(word);
    auto want = [&](std::size_t count) {
        if (args.size() != count) {
            throw ScriptError(where + "'" + kind + "' takes " + std::to_string(count) + " arguments, got " +
                              std::to_string(args.size()));
        }
    };
    if (kind == "orbit") {
        want(2);
        e.kind = ScriptEvent::Kind::orbit;
        e.amount = {number(args[0], where), number(args[1], where)};
    } else if (kind == "zoom") {
        want(1);
        e.kind = ScriptEvent::Kind::zoom;
        e.amount.x = number(args[0], where);
    } else if (kind == "key") {
        want(1);
        e.kind = ScriptEvent::Kind::key;
        e.name = args[0];
        if (!action_for_key(e.name)) throw ScriptError(where + "no key is named '" + e.name + "'");
    } else if (kind == "resize") {
        want(2);
        e.kind = ScriptEvent::Kind::resize;
        e.amount = {number(args[0], where), number(args[1], where)};
        if (e.amount.x < 1 || e.amount.y < 1 || e.amount != glm::floor(e.amount)) {
            throw ScriptError(where + "resize takes a width and a height in whole pixels, at least 1");
        }
    } else if (kind == "screenshot" || kind == "capture") {
        want(1);
        e.kind = kind == "screenshot" ? ScriptEvent::Kind::screenshot : ScriptEvent::Kind::capture;
        e.name = args[0];
    } else if (kind == "time") {
        want(1);
        e.kind = ScriptEvent::Kind::time;
        std::istringstream word(args[0]);
        char extra = 0;
        if (!(word >> e.seconds) || word >> extra || !std::isfinite(e.seconds) || e.seconds < 0.0) {
            throw ScriptError(where + "'time' takes the seconds to pose the animation at, a number >= 0; got '" +
                              args[0] + "'");
        }
    } else {
        throw ScriptError(where + "unknown event '" + kind +
                          "' (orbit, zoom, key, resize, screenshot, capture, append, time)");
    }
    return e;
}

}  // namespace

std::vector<ScriptEvent> parse_script(std::string_view text, const std::string& source) {
    std::vector<ScriptEvent> events;
    std::istringstream in{std::string(text)};
    int number = 0;
    for (std::string line; std::getline(in, line);) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') continue;  // blank or a comment
        ScriptEvent e = parse_line(line, source + ":" + std::to_string(number) + ": ");
        e.line = number;
        events.push_back(std::move(e));
    }
    std::stable_sort(events.begin(), events.end(), [](const ScriptEvent& a, const ScriptEvent& b) { return a.frame < b.frame; });
    return events;
}

}  // namespace xilight::view
