#include "app/diff_json.hpp"

#include <nlohmann/json.hpp>

namespace xilight::app {
namespace {

double percent_of(std::uint64_t count, std::uint64_t total) {
    return total == 0 ? 0.0 : 100.0 * static_cast<double>(count) / static_cast<double>(total);
}

nlohmann::ordered_json image_json(const diff::DiffImageInfo& info) {
    nlohmann::ordered_json j = {{"file", info.file.string()}};
    const bool read = !info.channels.empty();
    j["width"] = read ? nlohmann::ordered_json(info.width) : nullptr;
    j["height"] = read ? nlohmann::ordered_json(info.height) : nullptr;
    j["channels"] = info.channels;
    return j;
}

}  // namespace

std::string result_json(const diff::DiffResult& r) {
    const diff::DiffTolerances& t = r.tolerances;
    const diff::DiffMetrics& m = r.metrics;
    nlohmann::ordered_json j;
    j["verdict"] = diff::verdict_name(r.verdict);
    j["message"] = r.message;
    j["golden"] = image_json(r.golden);
    j["actual"] = image_json(r.actual);
    j["subimage"] = r.part.subimage;
    j["miplevel"] = r.part.miplevel;
    j["compared_channels"] = r.compared_channels;
    j["alpha_compared"] = r.alpha_compared;
    j["tolerances"] = {{"fail", t.fail},
                       {"warn", t.warn},
                       {"failpercent", t.fail_percent},
                       {"warnpercent", t.warn_percent},
                       {"hardfail", t.hard_fail},
                       {"hardwarn", t.hard_warn},
                       {"allowfailures", t.allow_failures},
                       {"psnr_min", t.psnr_min}};
    j["metrics"] = nullptr;
    j["worst_pixel"] = nullptr;
    if (r.compared()) {
        j["metrics"] = {{"mean_error", m.mean_error},
                        {"rms_error", m.rms_error},
                        {"psnr", m.psnr},
                        {"max_error", m.max_error},
                        {"pixels", m.pixels},
                        {"failing_pixels", m.failing_pixels},
                        {"failing_percent", percent_of(m.failing_pixels, m.pixels)},
                        {"warning_pixels", m.warning_pixels},
                        {"warning_percent", percent_of(m.warning_pixels, m.pixels)},
                        {"nonfinite_pixels", m.nonfinite_pixels},
                        {"perceptual_failures", t.perceptual ? nlohmann::ordered_json(m.perceptual_failures) : nullptr}};
        j["worst_pixel"] = {{"x", m.max_x},
                            {"y", m.max_y},
                            {"channel", m.max_channel},
                            {"golden", m.golden_at_max},
                            {"actual", m.actual_at_max}};
    }
    j["notes"] = r.notes;
    return j.dump(2) + "\n";
}

}  // namespace xilight::app
