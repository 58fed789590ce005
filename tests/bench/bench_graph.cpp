// bench_graph: the CPU cost of the render graph, per graph size (4, 64,
// 1,000 and 10,000 passes).
//   compile()                 GPU-free, with a fake memory oracle: warm (the
//                             same graph compiled again and again) and cold
//                             (32 MiB written before each run, so that the
//                             caches hold other data, as when an engine
//                             recompiles between frames)
//   ExecutableGraph           construction (compile, images, views, memory,
//                             descriptor sets) and record() into a command
//                             buffer on a Vulkan device (lavapipe without a
//                             GPU), without validation, when one can be created
// Each number is the median of --repeats runs (after one warm-up; at most 11
// for construction), timed with std::chrono::steady_clock; compile() also
// gives the minimum, the steadier figure on a shared machine. The pass
// callbacks record nothing, so record() measures the graph's own commands:
// barriers, debug labels and timestamps. The last lines give the 10,000 /
// 1,000 ratios, which issue 12 wants at most 12.
//
//   bench_graph [--repeats N] [--json FILE]
//   bench_graph --profile PASSES RUNS   compile the ladder of PASSES passes
//                                       RUNS times and nothing else (for
//                                       perf or valgrind --tool=callgrind)
#include "gpu/context.hpp"
#include "xilight/graph/executable.hpp"
#include "xilight/graph/plan.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace xilight::graph;
using Clock = std::chrono::steady_clock;

void nothing(const PassContext&) {}

// A ladder of n passes: each step reads the two images before it and writes
// the next; every 8th step is a transfer copy instead of a compute pass, and
// every 4th compute pass also updates a statistics buffer. The last image
// and the statistics are exported, so nothing is culled.
Graph ladder(std::uint32_t n) {
    Graph g;
    std::vector<ImageHandle> images;
    for (std::uint32_t i = 0; i < n; ++i) {
        images.push_back(g.create_image({"image_" + std::to_string(i), VK_FORMAT_R32_SFLOAT, {64, 64}}));
    }
    BufferHandle stats = g.create_buffer({"stats", 4096});
    g.add_pass("seed", PassKind::compute, [&](PassBuilder& b) {
        images[0] = b.write(images[0], Usage::storage_write_compute);
        stats = b.write(stats, Usage::storage_write_compute);
    }, nothing);
    for (std::uint32_t i = 1; i < n; ++i) {
        if (i % 8 == 0) {
            g.add_pass("copy_" + std::to_string(i), PassKind::transfer, [&](PassBuilder& b) {
                b.read(images[i - 1], Usage::transfer_src);
                images[i] = b.write(images[i], Usage::transfer_dst);
            }, nothing);
            continue;
        }
        g.add_pass("step_" + std::to_string(i), PassKind::compute, [&](PassBuilder& b) {
            b.read(images[i - 1], Usage::sampled_compute);
            if (i >= 2) b.read(images[i - 2], Usage::sampled_compute);
            images[i] = b.write(images[i], Usage::storage_write_compute);
            if (i % 4 == 0) stats = b.write(stats, Usage::storage_read_write_compute);
        }, nothing);
    }
    g.export_image(images[n - 1], Usage::sampled_fragment);
    g.export_buffer(stats, Usage::host_read);
    return g;
}

MemoryRequirements fake_memory(const ResourceDecl& r, VkImageUsageFlags, VkBufferUsageFlags) {
    if (!r.is_image) return {r.buffer.size, 256, ~0u};
    return {VkDeviceSize{4} * r.image.extent.width * r.image.extent.height, 4096, ~0u};
}

// The median and the minimum of `repeats` runs after one warm-up. On a
// shared machine other work only ever adds time, so the minimum is the
// steadier figure for comparing sizes; both are reported.
struct Timing {
    double median = 0.0;
    double min = 0.0;
};

template <typename Run>
Timing time_ms(int repeats, Run&& run_once) {
    run_once();  // warm-up: first-touch allocations, caches
    std::vector<double> samples;
    for (int i = 0; i < repeats; ++i) samples.push_back(run_once());
    std::sort(samples.begin(), samples.end());
    return {samples[samples.size() / 2], samples.front()};
}

double since_ms(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// A command pool and one command buffer that record() writes into again and again.
class Recorder {
public:
    explicit Recorder(const xilight::gpu::Context& context) : device_(context.device()) {
        const VkCommandPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                           .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                           .queueFamilyIndex = context.queue_family()};
        xilight::gpu::check(vkCreateCommandPool(device_, &pool, nullptr, &pool_), "creating a command pool");
        const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                .commandPool = pool_,
                                                .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                                .commandBufferCount = 1};
        xilight::gpu::check(vkAllocateCommandBuffers(device_, &alloc, &cmd_), "allocating a command buffer");
    }
    ~Recorder() { vkDestroyCommandPool(device_, pool_, nullptr); }
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    // Milliseconds spent in record() alone.
    double time_record(ExecutableGraph& graph) {
        xilight::gpu::check(vkResetCommandBuffer(cmd_, 0), "resetting the command buffer");
        const VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        xilight::gpu::check(vkBeginCommandBuffer(cmd_, &begin), "beginning the command buffer");
        const Clock::time_point start = Clock::now();
        graph.record(cmd_);
        const double ms = since_ms(start);
        xilight::gpu::check(vkEndCommandBuffer(cmd_), "ending the command buffer");
        return ms;
    }

private:
    VkDevice device_;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
};

struct Result {
    std::uint32_t passes = 0;
    Timing compile;       // warm
    Timing cold_compile;  // caches evicted before each run
    std::optional<double> construct_ms;  // median; no device: not measured
    std::optional<double> record_ms;     // median
};

// Reads and writes every cache line of more memory than the caches hold
// (L2 here is 2 MiB a core), so the next run finds the graph out of cache.
// (A plain fill may use non-temporal stores, which leave the caches alone.)
void evict_caches() {
    static std::vector<unsigned char> scratch(32u << 20);
    for (std::size_t i = 0; i < scratch.size(); i += 64) scratch[i] = static_cast<unsigned char>(scratch[i] + 1);
}

std::string json_string(const std::string& text) {
    std::string out = "\"";
    for (char c : text) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return out + "\"";
}

void write_json(const std::string& path, const std::string& device, int repeats, const std::vector<Result>& results) {
    std::ofstream out(path);
    out << "{\n  \"benchmark\": \"bench_graph\",\n  \"repeats\": " << repeats << ",\n  \"device\": "
        << (device.empty() ? "null" : json_string(device)) << ",\n  \"results\": [\n";
    for (std::size_t i = 0; i < results.size(); ++i) {
        const Result& r = results[i];
        out << "    {\"passes\": " << r.passes << ", \"compile_ms\": " << r.compile.median
            << ", \"compile_min_ms\": " << r.compile.min
            << ", \"compile_us_per_pass\": " << 1000.0 * r.compile.median / r.passes
            << ", \"cold_compile_ms\": " << r.cold_compile.median << ", \"cold_compile_min_ms\": " << r.cold_compile.min
            << ", \"construct_ms\": ";
        if (r.construct_ms) out << *r.construct_ms;
        else out << "null";
        out << ", \"record_ms\": ";
        if (r.record_ms) out << *r.record_ms << ", \"record_us_per_pass\": " << 1000.0 * *r.record_ms / r.passes;
        else out << "null, \"record_us_per_pass\": null";
        out << "}" << (i + 1 < results.size() ? "," : "") << "\n";
    }
    out << "  ]\n}\n";
    if (!out) throw std::runtime_error("cannot write " + path);
}

int usage(const char* program) {
    std::cerr << "usage: " << program << " [--repeats N] [--json FILE] | --profile PASSES RUNS\n";
    return 2;
}

int profile(std::uint32_t passes, int runs) {
    const Graph graph = ladder(passes);
    const CompileOptions options{.alias_memory = true, .memory = fake_memory};
    std::size_t scheduled = 0;
    for (int i = 0; i < runs; ++i) scheduled += compile(graph, options).passes.size();
    std::cout << "compiled " << runs << " x " << passes << " passes (" << scheduled << " scheduled)\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    int repeats = 51;
    std::string json_path;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--profile" && i + 2 < argc) return profile(static_cast<std::uint32_t>(std::atoi(argv[i + 1])), std::atoi(argv[i + 2]));
        if (arg == "--repeats" && i + 1 < argc) repeats = std::atoi(argv[++i]);
        else if (arg == "--json" && i + 1 < argc) json_path = argv[++i];
        else return usage(argv[0]);
    }
    if (repeats < 1) return usage(argv[0]);

    try {
        std::unique_ptr<xilight::gpu::Context> context;
        std::string device;
        try {
            context = std::make_unique<xilight::gpu::Context>(xilight::gpu::ContextOptions{});
            device = context->device_name() + " (" + context->driver_info() + ")";
        } catch (const std::exception& e) {
            std::cout << "no Vulkan device, record() is not measured: " << e.what() << "\n";
        }
        std::cout << "bench_graph: median of " << repeats << " runs (steady_clock)\n";
        if (context) std::cout << "device: " << device << "\n";
        std::printf("%8s %11s %9s %8s %11s %9s %13s %10s %8s\n", "passes", "compile ms", "(min)", "us/pass",
                    "cold ms", "(min)", "construct ms", "record ms", "us/pass");

        std::vector<Result> results;
        for (std::uint32_t passes : {4u, 64u, 1000u, 10000u}) {
            const Graph graph = ladder(passes);
            Result r{.passes = passes};
            const CompileOptions options{.alias_memory = true, .memory = fake_memory};
            auto timed_compile = [&](bool cold) {
                if (cold) evict_caches();
                const Clock::time_point start = Clock::now();
                const CompiledPlan plan = compile(graph, options);
                const double ms = since_ms(start);
                if (plan.passes.size() != passes) throw std::logic_error("the ladder lost passes to culling");
                return ms;
            };
            r.compile = time_ms(repeats, [&] { return timed_compile(false); });
            r.cold_compile = time_ms(repeats, [&] { return timed_compile(true); });
            if (context) {
                r.construct_ms = time_ms(std::min(repeats, 11), [&] {
                    const Clock::time_point start = Clock::now();
                    ExecutableGraph executable(context->graph_device(), graph);
                    return since_ms(start);
                }).median;
                ExecutableGraph executable(context->graph_device(), graph);
                Recorder recorder(*context);
                r.record_ms = time_ms(repeats, [&] { return recorder.time_record(executable); }).median;
            }
            std::printf("%8u %11.3f %9.3f %8.2f %11.3f %9.3f ", passes, r.compile.median, r.compile.min,
                        1000.0 * r.compile.median / passes, r.cold_compile.median, r.cold_compile.min);
            if (r.record_ms) {
                std::printf("%13.1f %10.3f %8.2f\n", *r.construct_ms, *r.record_ms, 1000.0 * *r.record_ms / passes);
            } else {
                std::printf("%13s %10s %8s\n", "-", "-", "-");
            }
            results.push_back(r);
        }
        const Result& thousand = results[2];
        const Result& ten_thousand = results[3];
        std::printf("10,000 / 1,000 passes: compile %.1fx (min %.1fx), cold %.1fx (min %.1fx)",
                    ten_thousand.compile.median / thousand.compile.median, ten_thousand.compile.min / thousand.compile.min,
                    ten_thousand.cold_compile.median / thousand.cold_compile.median,
                    ten_thousand.cold_compile.min / thousand.cold_compile.min);
        if (thousand.record_ms) {
            std::printf(", construct %.1fx, record %.1fx", *ten_thousand.construct_ms / *thousand.construct_ms,
                        *ten_thousand.record_ms / *thousand.record_ms);
        }
        std::printf("\n");
        if (!json_path.empty()) {
            write_json(json_path, device, repeats, results);
            std::cout << "wrote " << json_path << "\n";
        }
    } catch (const std::exception& e) {
        std::cerr << "bench_graph: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
