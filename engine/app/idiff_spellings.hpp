// OpenImageIO's idiff spells its long options with one dash (-fail 0.004);
// CLI11 reads a single dash as short options. So that an idiff line in
// someone's CI can be pointed at `xilight diff` as it is, those words are
// rewritten to xilight's spelling before parsing.
#pragma once

#include <string>
#include <vector>

namespace xilight::app {

// The arguments after "diff", with every idiff spelling (-fail, -failpercent,
// -hardfail, -allowfailures, -warn, -warnpercent, -hardwarn, -abs, -scale,
// -od) as its "--" form; values, other words and everything after "--" are
// kept. -o, -p, -q, -v and -a are short options already.
std::vector<std::string> with_idiff_spellings(const std::vector<std::string>& arguments);

}  // namespace xilight::app
