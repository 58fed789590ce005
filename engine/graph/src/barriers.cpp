// Compile step 6: the synchronization2 barriers. The state of every
// subresource (mip level and layer; a buffer is one) is followed through the
// passes in order; a barrier is placed exactly where a hazard (write after
// write, write after read, read after a write not yet visible) or a layout
// change occurs, and all barriers a pass needs are batched in front of it,
// neighbouring subresources with the same transition merged into one range.
// Read after read needs none. Persistent and tracked resources start from a
// state known only when recording: their first barrier takes its source from
// the tracked state, and the plan records the state they end in.
//
// Everything is kept in flat vectors sorted by (resource, cell), with no
// container per pass or per resource: compile() stays linear in the uses.
#include "subresources.hpp"
#include "xilight/graph/plan.hpp"

#include <algorithm>
#include <tuple>
#include <utility>

namespace xilight::graph {
namespace {

constexpr VkAccessFlags2 write_access_bits =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT |
    VK_ACCESS_2_MEMORY_WRITE_BIT;

// What has happened to one subresource so far.
struct Track {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 write_stages = 0;    // the last write (or layout transition)
    VkAccessFlags2 write_access = 0;
    VkPipelineStageFlags2 read_stages = 0;     // reads since that write
    VkPipelineStageFlags2 visible_stages = 0;  // to whom the last write is already visible
    VkAccessFlags2 visible_access = 0;
    bool from_tracked = false;  // nothing known yet: the state comes from the tracked state
    bool touched = false;       // some pass (or the final barrier) used it
};

// The uses one pass makes of one subresource, merged.
struct Access {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool writes = false;
};

// One subresource's barrier, before neighbouring ones are merged.
struct Request {
    ResourceState src, dst;
    bool tracked = false;
    friend bool operator==(const Request&, const Request&) = default;
};

// The barriers of one batch, per cell, in (resource, cell) order.
struct CellRequest {
    std::uint32_t resource, cell;
    Request request;
};
using Requests = std::vector<CellRequest>;

void apply(bool is_image, Track& t, const Access& a, Requests* out, std::uint32_t resource, std::uint32_t cell) {
    const bool layout_change = is_image && t.layout != a.layout;
    const ResourceState dst{a.stages, a.access, is_image ? a.layout : VK_IMAGE_LAYOUT_UNDEFINED};
    auto emit = [&](VkPipelineStageFlags2 src_stages, VkAccessFlags2 src_access, bool tracked) {
        if (!out) return;
        out->push_back({resource, cell, {{src_stages ? src_stages : VK_PIPELINE_STAGE_2_NONE, src_access, t.layout}, dst, tracked}});
    };
    t.touched = true;
    if (t.from_tracked || a.writes || layout_change) {
        const VkPipelineStageFlags2 src_stages = t.write_stages | t.read_stages;
        if (t.from_tracked || layout_change || src_stages != 0) emit(src_stages, t.write_access, t.from_tracked);
        t.from_tracked = false;
        t.layout = dst.layout;
        if (a.writes) {
            t = {t.layout, a.stages, a.access & write_access_bits, 0, 0, 0, false, true};
        } else {
            // The barrier counts as a write made visible to this read.
            t = {t.layout, a.stages, 0, a.stages, a.stages, a.access, false, true};
        }
        return;
    }
    const bool visible = (a.stages & ~t.visible_stages) == 0 && (a.access & ~t.visible_access) == 0;
    if (t.write_stages != 0 && !visible) {
        emit(t.write_stages, t.write_access, false);
        t.visible_stages |= a.stages;
        t.visible_access |= a.access;
    }
    t.read_stages |= a.stages;
}

// The uses one pass makes of one cell; `order` keeps declaration order
// among equal cells without a stable sort (which allocates).
struct CellAccess {
    std::uint32_t resource, cell, order;
    bool is_image;  // of the resource: the runs need nothing else of its declaration
    Access access;
};

// The pass's uses merged per cell, in (resource, cell) order, into `merged`
// (reused from pass to pass). A later use's layout wins; validate() made sure
// the uses of one cell agree on it.
void merged_accesses(const Graph& graph, const PassDecl& pass, std::vector<CellAccess>& merged) {
    merged.clear();
    for (const Use& use : pass.uses) {
        const UsageInfo& info = use.info();
        const ResourceDecl& res = graph.resources()[use.resource];
        detail::for_each_cell(res, use.range, [&](std::uint32_t cell) {
            const auto order = static_cast<std::uint32_t>(merged.size());
            merged.push_back({use.resource, cell, order, res.is_image, {info.stages, info.access, info.layout, info.writes}});
        });
    }
    std::sort(merged.begin(), merged.end(), [](const CellAccess& a, const CellAccess& b) {
        return std::tie(a.resource, a.cell, a.order) < std::tie(b.resource, b.cell, b.order);
    });
    std::size_t out = 0;
    for (std::size_t i = 0; i < merged.size(); ++i) {
        if (out > 0 && merged[out - 1].resource == merged[i].resource && merged[out - 1].cell == merged[i].cell) {
            Access& a = merged[out - 1].access;
            a.stages |= merged[i].access.stages;
            a.access |= merged[i].access.access;
            a.layout = merged[i].access.layout;
            a.writes = a.writes || merged[i].access.writes;
            continue;
        }
        merged[out++] = merged[i];
    }
    merged.resize(out);
}

bool wants_final(const ResourceDecl& res) {
    return res.exported || (res.imported() && (res.final.layout != VK_IMAGE_LAYOUT_UNDEFINED ||
                                               res.final.stages != VK_PIPELINE_STAGE_2_NONE));
}

Access final_access(const ResourceDecl& res) {
    return {res.final.stages, res.final.access, res.final.layout, (res.final.access & write_access_bits) != 0};
}

// Scratch space of merge_into(), kept from batch to batch.
struct MergeScratch {
    std::vector<ImageBarrier> open, done, runs, still_open;
};

// Neighbouring cells with the same barrier become one range: runs of layers
// within a level first, then equal runs in consecutive levels. `requests`
// is in (resource, cell) order, so each resource's cells are one slice.
void merge_into(const Graph& graph, const Requests& requests, BarrierBatch& batch, MergeScratch& scratch) {
    for (std::size_t begin = 0; begin < requests.size();) {
        const std::uint32_t r = requests[begin].resource;
        std::size_t end = begin;
        while (end < requests.size() && requests[end].resource == r) ++end;
        const ResourceDecl& res = graph.resources()[r];
        const Request& first = requests[begin].request;
        if (!res.is_image) {
            batch.buffers.push_back({r, first.src, first.dst, first.tracked});
            begin = end;
            continue;
        }
        if (detail::cell_count(res) == 1) {  // most images: nothing to merge
            batch.images.push_back({r, resolve(res.image, {}), first.src, first.dst, first.tracked});
            begin = end;
            continue;
        }
        const std::uint32_t layers = layer_count(res.image);
        std::vector<ImageBarrier>& open = scratch.open;  // ranges that may still grow by a level
        std::vector<ImageBarrier>& done = scratch.done;
        open.clear();
        done.clear();
        std::size_t next = begin;  // the next request of this resource, in cell order
        for (std::uint32_t level = 0; level < res.image.mip_levels && next < end; ++level) {
            std::vector<ImageBarrier>& runs = scratch.runs;
            runs.clear();
            for (; next < end && requests[next].cell < (level + 1) * layers; ++next) {
                const std::uint32_t layer = requests[next].cell - level * layers;
                const Request& q = requests[next].request;
                if (!runs.empty() && runs.back().src == q.src && runs.back().dst == q.dst &&
                    runs.back().src_tracked == q.tracked &&
                    runs.back().range.baseArrayLayer + runs.back().range.layerCount == layer) {
                    ++runs.back().range.layerCount;
                    continue;
                }
                runs.push_back({r, {aspect_of(res.image.format), level, 1, layer, 1}, q.src, q.dst, q.tracked});
            }
            std::vector<ImageBarrier>& still_open = scratch.still_open;
            still_open.clear();
            for (ImageBarrier& run : runs) {
                auto grow = std::find_if(open.begin(), open.end(), [&](const ImageBarrier& b) {
                    return b.range.baseArrayLayer == run.range.baseArrayLayer &&
                           b.range.layerCount == run.range.layerCount && b.src == run.src && b.dst == run.dst &&
                           b.src_tracked == run.src_tracked &&
                           b.range.baseMipLevel + b.range.levelCount == level;
                });
                if (grow != open.end()) {
                    ++grow->range.levelCount;
                    still_open.push_back(*grow);
                    open.erase(grow);
                } else {
                    still_open.push_back(run);
                }
            }
            done.insert(done.end(), open.begin(), open.end());
            std::swap(open, still_open);
        }
        done.insert(done.end(), open.begin(), open.end());
        std::sort(done.begin(), done.end(), [](const ImageBarrier& a, const ImageBarrier& b) {
            return std::tie(a.range.baseMipLevel, a.range.baseArrayLayer) < std::tie(b.range.baseMipLevel, b.range.baseArrayLayer);
        });
        batch.images.insert(batch.images.end(), done.begin(), done.end());
        begin = end;
    }
}

// What has happened to every cell of every resource: resource r's cells
// are cells[first[r]] .. cells[first[r + 1] - 1].
struct Tracks {
    std::vector<std::size_t> first;
    std::vector<Track> cells;
    Track* of(std::uint32_t resource) { return cells.data() + first[resource]; }
    std::size_t count(std::uint32_t resource) const { return first[resource + 1] - first[resource]; }
};

// Every scheduled pass's merged accesses, made once for both runs:
// pass i's are cells[first[i]] .. cells[first[i + 1] - 1].
struct FrameAccesses {
    std::vector<std::size_t> first;
    std::vector<CellAccess> cells;
};

FrameAccesses frame_accesses(const Graph& graph, const CompiledPlan& plan) {
    FrameAccesses f;
    std::vector<CellAccess> pass;
    std::size_t uses = 0;  // a cell per use, for most uses
    for (const ScheduledPass& scheduled : plan.passes) uses += graph.passes()[scheduled.pass].uses.size();
    f.cells.reserve(uses);
    f.first.reserve(plan.passes.size() + 1);
    f.first.push_back(0);
    for (const ScheduledPass& scheduled : plan.passes) {
        merged_accesses(graph, graph.passes()[scheduled.pass], pass);
        f.cells.insert(f.cells.end(), pass.begin(), pass.end());
        f.first.push_back(f.cells.size());
    }
    return f;
}

// Follows every resource through the frame; with `batches` set, records the
// barriers (one batch per scheduled pass, plus the final one). `finals`
// lists the resources that get a final barrier.
Tracks run(const Graph& graph, const FrameAccesses& frame, Tracks tracks, const std::vector<std::uint32_t>& finals,
           std::vector<BarrierBatch>* batches, BarrierBatch* final_batch) {
    const auto& decls = graph.resources();
    Requests requests;
    MergeScratch scratch;
    for (std::size_t position = 0; position + 1 < frame.first.size(); ++position) {
        requests.clear();
        for (std::size_t i = frame.first[position]; i < frame.first[position + 1]; ++i) {
            const CellAccess& c = frame.cells[i];
            apply(c.is_image, tracks.of(c.resource)[c.cell], c.access, batches ? &requests : nullptr, c.resource, c.cell);
        }
        if (batches) merge_into(graph, requests, (*batches)[position], scratch);
    }
    requests.clear();
    for (std::uint32_t r : finals) {
        for (std::uint32_t cell = 0; cell < tracks.count(r); ++cell) {
            apply(decls[r].is_image, tracks.of(r)[cell], final_access(decls[r]), final_batch ? &requests : nullptr, r, cell);
        }
    }
    if (final_batch) merge_into(graph, requests, *final_batch, scratch);
    return tracks;
}

Track imported_start(const ResourceState& initial) {
    Track t;
    t.layout = initial.layout;
    if (initial.access & write_access_bits) {
        t.write_stages = initial.stages;
        t.write_access = initial.access & write_access_bits;
    } else {
        t.read_stages = initial.stages;
    }
    return t;
}

// The state a subresource is left in, as the next user's source state.
ResourceState left_in(const Track& t) {
    if (!t.touched) return {};
    return {t.write_stages | t.read_stages, t.write_access, t.layout};
}

}  // namespace

void plan_barriers(const Graph& graph, CompiledPlan& plan) {
    const auto& decls = graph.resources();
    Tracks start;
    start.first.assign(decls.size() + 1, 0);
    for (std::uint32_t r = 0; r < decls.size(); ++r) start.first[r + 1] = start.first[r] + detail::cell_count(decls[r]);
    start.cells.resize(start.first.back());
    // One look at each declaration: at 10,000 passes they no longer stay in cache.
    std::vector<bool> tracked(decls.size());
    std::vector<std::uint32_t> finals;
    for (std::uint32_t r = 0; r < decls.size(); ++r) {
        Track t;
        tracked[r] = decls[r].tracked_across_executions();
        if (tracked[r]) t.from_tracked = true;
        else if (decls[r].imported()) t = imported_start(decls[r].initial);
        std::fill_n(start.of(r), start.count(r), t);
        if (plan.resources[r].used && wants_final(decls[r])) finals.push_back(r);
    }
    // First follow the frame once to learn the state each resource ends in.
    const FrameAccesses frame = frame_accesses(graph, plan);
    Tracks end = run(graph, frame, start, finals, nullptr, nullptr);

    // A transient's contents are discarded at its first use (UNDEFINED layout),
    // but the memory's previous user must be done with it: the previous
    // occupant of its block, or for the first occupant the last one of the
    // previous execution of this same graph.
    for (const MemoryBlock& block : plan.blocks) {
        for (std::size_t i = 0; i < block.resources.size(); ++i) {
            const std::uint32_t previous = block.resources[(i + block.resources.size() - 1) % block.resources.size()];
            if (tracked[previous]) continue;  // alone in its block, tracked
            // A host-written buffer (alone in its block, one per frame in flight) is
            // filled by the host before each submission, which makes those writes
            // visible: its first use waits for nothing.
            if (block.host_visible) continue;
            Track t;
            for (std::size_t c = 0; c < end.count(previous); ++c) {
                t.write_stages |= end.of(previous)[c].write_stages | end.of(previous)[c].read_stages;
                t.write_access |= end.of(previous)[c].write_access;
            }
            std::fill_n(start.of(block.resources[i]), start.count(block.resources[i]), t);
        }
    }
    std::vector<BarrierBatch> batches(plan.passes.size());
    plan.final_barriers = {};
    Tracks final_tracks = run(graph, frame, start, finals, &batches, &plan.final_barriers);
    for (std::size_t i = 0; i < plan.passes.size(); ++i) plan.passes[i].before = std::move(batches[i]);
    for (std::uint32_t r = 0; r < decls.size(); ++r) {
        if (!tracked[r]) continue;
        plan.resources[r].end_states.clear();
        for (std::size_t c = 0; c < final_tracks.count(r); ++c) {
            plan.resources[r].end_states.push_back(left_in(final_tracks.of(r)[c]));
        }
    }
}

}  // namespace xilight::graph
