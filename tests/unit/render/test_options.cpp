// The option table (render/options.hpp): every row takes its default, its
// bounds and nothing outside them, writes and reads back its setting, and
// spells values as the command line reads them.
#include "render/options.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace xilight::render {
namespace {

TEST(RenderOptions, EveryRowAcceptsItsDefaultAndItsBoundsAndRefusesWhatLiesOutside) {
    const RenderSettings defaults;
    for (const RenderOption& row : render_options()) {
        SCOPED_TRACE(std::string(row.name));
        if (const auto value = row.get(defaults)) {
            EXPECT_EQ(row.problem(*value), std::nullopt);
        }
        EXPECT_EQ(row.problem(row.min), std::nullopt);
        EXPECT_EQ(row.problem(row.max), std::nullopt);
        EXPECT_NE(row.problem(std::nan("")), std::nullopt);
        EXPECT_NE(row.problem(HUGE_VAL), std::nullopt);
        EXPECT_NE(row.problem(-HUGE_VAL), std::nullopt);
        if (row.min > 0) {
            EXPECT_NE(row.problem(row.min / 2), std::nullopt);
        }
        if (row.values != OptionValues::number) {
            EXPECT_NE(row.problem(row.min + 0.5), std::nullopt);
        }
    }
    EXPECT_NE(render_option(Setting::pcf_size).problem(4), std::nullopt);
    EXPECT_EQ(render_option(Setting::pcf_size).problem(5), std::nullopt);
    EXPECT_EQ(*render_option(Setting::pcf_size).problem(4), "expected an odd whole number from 1 to 15");
    EXPECT_NE(render_option(Setting::msaa).problem(3), std::nullopt);
    EXPECT_EQ(*render_option(Setting::samples).problem(0), "expected a whole number from 1 to 4096");
}

TEST(RenderOptions, EveryRowWritesTheSettingItReads) {
    for (const RenderOption& row : render_options()) {
        SCOPED_TRACE(std::string(row.name));
        for (double value : {row.min, std::min(row.max, 1e30)}) {  // 1e30: a large value a float holds
            RenderSettings s;
            row.set(s, value);
            ASSERT_TRUE(row.get(s).has_value());
            EXPECT_EQ(float(*row.get(s)), float(value));
        }
    }
}

TEST(RenderOptions, NamesAreUniqueAndEverySettingHasItsRow) {
    std::set<std::string> names;
    for (const RenderOption& row : render_options()) {
        EXPECT_TRUE(names.insert(std::string(row.name)).second) << row.name;
        EXPECT_EQ(std::string(row.name).find_first_not_of("abcdefghijklmnopqrstuvwxyz-"), std::string::npos) << row.name;
        EXPECT_EQ(&render_option(row.setting), &row);
    }
}

TEST(RenderOptions, ValuesAreSpelledAsTheCommandLineReadsThem) {
    EXPECT_EQ(render_option(Setting::shadow_map).spelled(4294967295.0), "4294967295");
    EXPECT_EQ(render_option(Setting::gi_tolerance).spelled(double(0.02f)), "0.02");
    EXPECT_EQ(render_option(Setting::radius).spelled(double(28.5f)), "28.5");
    const float awkward = 0.1f + 1e-8f;
    EXPECT_EQ(std::stof(render_option(Setting::radius).spelled(double(awkward))), awkward);
}

TEST(RenderOptions, ProbeSettingsAreReadOnlyWithProbes) {
    RenderSettings s;
    s.indirect = Indirect::constant;
    EXPECT_FALSE(render_option(Setting::probe_rays).used(s));
    EXPECT_TRUE(render_option(Setting::samples).used(s));
    s.indirect = Indirect::probes;
    EXPECT_TRUE(render_option(Setting::probe_rays).used(s));
}

}  // namespace
}  // namespace xilight::render

namespace xilight::render {
namespace {

// The technique and indirect-light tables (settings.hpp): each name parses
// back to its value, none twice, and a name outside them parses to nothing.
TEST(SettingNames, EachTechniqueAndIndirectNameParsesBackAndNoneRepeats) {
    std::set<std::string> names;
    for (const TechniqueName& t : technique_names()) {
        EXPECT_EQ(parse_technique(t.name), t.technique) << t.name;
        EXPECT_EQ(technique_name(t.technique), t.name);
        EXPECT_NE(std::string(t.help), "") << t.name;
        EXPECT_TRUE(names.insert(t.name).second) << t.name;
    }
    names.clear();
    for (const IndirectName& i : indirect_names()) {
        EXPECT_EQ(parse_indirect(i.name), i.indirect) << i.name;
        EXPECT_EQ(indirect_name(i.indirect), i.name);
        EXPECT_TRUE(names.insert(i.name).second) << i.name;
    }
    EXPECT_EQ(parse_technique("Hard"), std::nullopt);
    EXPECT_EQ(parse_indirect(""), std::nullopt);
}

}  // namespace
}  // namespace xilight::render
