#include "app/idiff_spellings.hpp"

#include <algorithm>
#include <array>
#include <string_view>

namespace xilight::app {
namespace {

constexpr std::array<std::string_view, 10> idiff_long_options{
    "-fail", "-failpercent", "-hardfail", "-allowfailures", "-warn", "-warnpercent", "-hardwarn", "-abs", "-scale", "-od"};

// idiff's options that take a value: the word after one is never rewritten.
constexpr std::array<std::string_view, 9> takes_value{
    "--fail", "--failpercent", "--hardfail", "--allowfailures", "--warn", "--warnpercent", "--hardwarn", "--scale", "-o"};

bool among(std::string_view word, auto&& words) { return std::find(words.begin(), words.end(), word) != words.end(); }

}  // namespace

std::vector<std::string> with_idiff_spellings(const std::vector<std::string>& arguments) {
    std::vector<std::string> out;
    bool value_next = false, positional_only = false;
    for (const std::string& word : arguments) {
        if (!value_next && !positional_only && among(word, idiff_long_options)) {
            out.push_back("-" + word);
        } else {
            out.push_back(word);
        }
        positional_only = positional_only || (!value_next && word == "--");
        value_next = !value_next && among(out.back(), takes_value);
    }
    return out;
}

}  // namespace xilight::app
