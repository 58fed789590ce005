#include "xilight/graph/graph.hpp"

#include "bindings.hpp"
#include "xilight/graph/plan.hpp"

#include <atomic>
#include <sstream>
#include <utility>

namespace xilight::graph {
namespace {

std::uint32_t next_graph_id() {
    static std::atomic<std::uint32_t> counter{0};
    return ++counter;  // 0 is "no graph"
}

bool whole(const Subresources& r, const ImageDesc& desc) {
    const VkImageSubresourceRange range = resolve(desc, r);
    return range.baseMipLevel == 0 && range.levelCount == desc.mip_levels && range.baseArrayLayer == 0 &&
           range.layerCount == layer_count(desc);
}

}  // namespace

AttachmentOps AttachmentOps::clear_color(float r, float g, float b, float a) {
    AttachmentOps ops;
    ops.clear.color = {{r, g, b, a}};
    return ops;
}

AttachmentOps AttachmentOps::clear_depth(float depth) {
    AttachmentOps ops;
    ops.clear.depthStencil = {depth, 0};
    return ops;
}

AttachmentOps AttachmentOps::keep() {
    AttachmentOps ops;
    ops.load = VK_ATTACHMENT_LOAD_OP_LOAD;
    return ops;
}

bool Use::reads_previous() const {
    const UsageInfo& i = info();
    if (!i.writes) return true;
    if (i.attachment) return usage != Usage::resolve_attachment && ops.load == VK_ATTACHMENT_LOAD_OP_LOAD;
    return i.reads;
}

bool Use::keeps_previous(const ResourceDecl& resource) const {
    if (reads_previous()) return true;
    return resource.is_image && !whole(range, resource.image);
}

bool ResourceDecl::has_initial_contents() const {
    switch (lifetime) {
    case Lifetime::imported:
    case Lifetime::history: return true;
    case Lifetime::persistent: return history == invalid_index;
    case Lifetime::transient: return !is_image && buffer.host == HostAccess::write;
    }
    return false;
}

// Builder ------------------------------------------------------------------

// Records a use; a writing use makes the next version and returns its handle.
template <typename Handle>
Handle PassBuilder::use(Handle handle, bool is_image, Usage usage, std::shared_ptr<const CustomUsage> custom,
                        const UseOptions& options, AttachmentOps ops) {
    Use use{.is_image = is_image,
            .resource = handle.index,
            .version = handle.version,
            .graph = handle.graph,
            .usage = usage,
            .custom = std::move(custom),
            .range = options.range,
            .ops = ops,
            .binding = options.binding,
            .sampler = options.sampler};
    // A foreign handle is reported by validate(); it must not change this graph's versions.
    const bool ours = handle.graph == graph_.id_ && handle.index < graph_.resources_.size();
    if (use.info().writes && ours) {
        use.produces = graph_.resources_[handle.index].versions++;
        handle.version = use.produces;
    }
    pass_.uses.push_back(std::move(use));
    return handle;
}

ImageHandle PassBuilder::color_attachment(ImageHandle image, AttachmentOps ops, Subresources range) {
    return use(image, true, Usage::color_attachment, nullptr, {.range = range}, ops);
}

ImageHandle PassBuilder::depth_attachment(ImageHandle image, AttachmentOps ops, Subresources range) {
    return use(image, true, Usage::depth_attachment, nullptr, {.range = range}, ops);
}

void PassBuilder::depth_read(ImageHandle image, Subresources range) {
    AttachmentOps ops = AttachmentOps::keep();
    ops.store = VK_ATTACHMENT_STORE_OP_NONE;  // read-only: nothing to store
    use(image, true, Usage::depth_read, nullptr, {.range = range}, ops);
}

ImageHandle PassBuilder::resolve_attachment(ImageHandle target, ImageHandle multisampled, VkResolveModeFlagBits mode) {
    AttachmentOps ops;
    ops.load = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    ImageHandle result = use(target, true, Usage::resolve_attachment, nullptr, {}, ops);
    pass_.uses.back().resolve_source = multisampled.index;
    pass_.uses.back().resolve_mode = mode;
    return result;
}

void PassBuilder::read(ImageHandle image, Usage usage, const UseOptions& options) {
    use(image, true, usage, nullptr, options, {});
}

ImageHandle PassBuilder::write(ImageHandle image, Usage usage, const UseOptions& options) {
    return use(image, true, usage, nullptr, options, {});
}

void PassBuilder::read(BufferHandle buffer, Usage usage, const UseOptions& options) {
    use(buffer, false, usage, nullptr, options, {});
}

BufferHandle PassBuilder::write(BufferHandle buffer, Usage usage, const UseOptions& options) {
    return use(buffer, false, usage, nullptr, options, {});
}

namespace {

std::shared_ptr<const CustomUsage> custom_usage(const UsageInfo& info) {
    auto custom = std::make_shared<CustomUsage>();
    custom->name = info.name.empty() ? "custom" : std::string(info.name);
    custom->info = info;
    custom->info.name = custom->name;
    custom->info.attachment = false;  // attachments are declared with their own functions
    return custom;
}

}  // namespace

ImageHandle PassBuilder::access(ImageHandle image, const UsageInfo& info, const UseOptions& options) {
    return use(image, true, Usage::custom, custom_usage(info), options, {});
}

BufferHandle PassBuilder::access(BufferHandle buffer, const UsageInfo& info, const UseOptions& options) {
    return use(buffer, false, Usage::custom, custom_usage(info), options, {});
}

void PassBuilder::set_side_effects() { pass_.side_effects = true; }
void PassBuilder::set_conditional() { pass_.conditional = true; }

// Graph --------------------------------------------------------------------

Graph::Graph() : id_(next_graph_id()) {}

std::uint32_t Graph::add_resource(ResourceDecl decl) {
    resources_.push_back(std::move(decl));
    return static_cast<std::uint32_t>(resources_.size() - 1);
}

ImageHandle Graph::create_image(const ImageDesc& desc) {
    ResourceDecl decl;
    decl.image = desc;
    return {add_resource(std::move(decl)), 0, id_};
}

BufferHandle Graph::create_buffer(const BufferDesc& desc) {
    ResourceDecl decl;
    decl.is_image = false;
    decl.buffer = desc;
    return {add_resource(std::move(decl)), 0, id_};
}

ImageHandle Graph::create_persistent_image(const ImageDesc& desc) {
    ResourceDecl decl;
    decl.image = desc;
    decl.lifetime = Lifetime::persistent;
    return {add_resource(std::move(decl)), 0, id_};
}

BufferHandle Graph::create_persistent_buffer(const BufferDesc& desc) {
    ResourceDecl decl;
    decl.is_image = false;
    decl.buffer = desc;
    decl.lifetime = Lifetime::persistent;
    return {add_resource(std::move(decl)), 0, id_};
}

std::uint32_t Graph::history_of(std::uint32_t persistent, bool is_image) {
    if (persistent >= resources_.size() || resources_[persistent].is_image != is_image ||
        resources_[persistent].lifetime != Lifetime::persistent) {
        throw GraphError({"history: " +
                                    (persistent < resources_.size() ? "'" + resources_[persistent].name() + "'"
                                                                    : "resource #" + std::to_string(persistent)) +
                                    " is not a persistent " + (is_image ? "image" : "buffer")});
    }
    if (resources_[persistent].history != invalid_index) return resources_[persistent].history;
    ResourceDecl decl = resources_[persistent];
    decl.lifetime = Lifetime::history;
    decl.versions = 1;
    decl.history = invalid_index;
    decl.history_of = persistent;
    (decl.is_image ? decl.image.name : decl.buffer.name) += " (history)";
    const std::uint32_t index = add_resource(std::move(decl));
    resources_[persistent].history = index;
    return index;
}

ImageHandle Graph::history(ImageHandle persistent) {
    if (persistent.graph != id_) throw GraphError({"history: the handle is from another graph"});
    return {history_of(persistent.index, true), 0, id_};
}

BufferHandle Graph::history(BufferHandle persistent) {
    if (persistent.graph != id_) throw GraphError({"history: the handle is from another graph"});
    return {history_of(persistent.index, false), 0, id_};
}

ImageHandle Graph::import_image(const ImportedImage& image) {
    ResourceDecl decl;
    decl.image = image.desc;
    decl.lifetime = Lifetime::imported;
    decl.external_image = image.image;
    decl.external_view = image.view;
    decl.initial = image.initial;
    decl.final = image.final;
    decl.tracked = image.tracked;
    return {add_resource(std::move(decl)), 0, id_};
}

BufferHandle Graph::import_buffer(const ImportedBuffer& buffer) {
    ResourceDecl decl;
    decl.is_image = false;
    decl.buffer = buffer.desc;
    decl.lifetime = Lifetime::imported;
    decl.external_buffer = buffer.buffer;
    decl.initial = buffer.initial;
    decl.final = buffer.final;
    decl.tracked = buffer.tracked;
    return {add_resource(std::move(decl)), 0, id_};
}

void Graph::export_image(ImageHandle image, Usage usage) {
    if (image.graph != id_ || image.index >= resources_.size() || !resources_[image.index].is_image) {
        throw GraphError({"export_image: not an image of this graph"});
    }
    resources_[image.index].exported = true;
    resources_[image.index].export_usage = usage;
    resources_[image.index].final = state_after(usage);
}

void Graph::export_buffer(BufferHandle buffer, Usage usage) {
    if (buffer.graph != id_ || buffer.index >= resources_.size() || resources_[buffer.index].is_image) {
        throw GraphError({"export_buffer: not a buffer of this graph"});
    }
    resources_[buffer.index].exported = true;
    resources_[buffer.index].export_usage = usage;
    resources_[buffer.index].final = state_after(usage);
}

PassHandle Graph::add_pass(std::string name, PassKind kind, const std::function<void(PassBuilder&)>& setup,
                           RecordFn record) {
    passes_.push_back({.name = std::move(name), .kind = kind, .record = std::move(record)});
    PassBuilder builder(*this, passes_.back());
    setup(builder);
    return {static_cast<std::uint32_t>(passes_.size() - 1), id_};
}

namespace detail {

std::vector<VkDescriptorSetLayoutBinding> layout_bindings(const PassDecl& pass) {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (const Use& use : pass.uses) {
        if (use.binding == invalid_index) continue;
        const UsageInfo& info = use.info();
        bindings.push_back({.binding = use.binding,
                            .descriptorType = descriptor_type(info, use.is_image, use.sampler != VK_NULL_HANDLE),
                            .descriptorCount = 1,
                            .stageFlags = shader_stages(info.stages)});
    }
    return bindings;
}

}  // namespace detail

std::vector<VkDescriptorSetLayoutBinding> Graph::set_layout_bindings(PassHandle pass) const {
    if (pass.graph != id_ || pass.index >= passes_.size()) {
        throw GraphError({"set_layout_bindings: not a pass of this graph"});
    }
    return detail::layout_bindings(passes_[pass.index]);
}

std::vector<VkDescriptorSetLayoutBinding> Graph::set_layout_bindings(const std::string& pass) const {
    for (const PassDecl& p : passes_)
        if (p.name == pass) return detail::layout_bindings(p);
    throw GraphError({"set_layout_bindings: the graph has no pass '" + pass + "'"});
}

std::string Graph::signature() const {
    std::ostringstream out;
    for (const ResourceDecl& r : resources_) {
        const ImageDesc& i = r.image;
        out << (r.is_image ? 'I' : 'B') << r.name() << ':' << i.format << ':' << i.extent.width << 'x'
            << i.extent.height << 'x' << i.depth << ':' << i.mip_levels << ':' << i.array_layers << ':' << i.samples
            << ':' << static_cast<int>(i.type) << ':' << i.extra_usage << ':' << i.extra_flags << ':' << r.buffer.size
            << ':' << static_cast<int>(r.buffer.host) << ':' << r.buffer.extra_usage << ':'
            << static_cast<int>(r.lifetime) << r.exported << (r.tracked != nullptr) << ':' << r.history << ':'
            << r.initial.layout << ':' << r.initial.stages << ':' << r.initial.access << ':' << r.final.layout << ':'
            << r.final.stages << ':' << r.final.access << ';';  // states decide the first and last barriers
    }
    for (const PassDecl& p : passes_) {
        out << 'P' << p.name << ':' << static_cast<int>(p.kind) << ':' << p.side_effects << ':' << p.conditional;
        for (const Use& u : p.uses) {
            const UsageInfo& info = u.info();
            out << '[' << u.is_image << u.resource << '.' << u.version << '>' << u.produces << ':'
                << static_cast<int>(u.usage) << ':' << info.name << ':' << info.stages << ':' << info.access << ':'
                << info.layout << ':' << u.ops.load << u.ops.store << ':' << u.range.base_mip << ',' << u.range.mip_count
                << ',' << u.range.base_layer << ',' << u.range.layer_count << ':' << u.binding << ':'
                << (u.sampler != VK_NULL_HANDLE) << ':' << u.resolve_source << ':' << u.resolve_mode << ']';
        }
        out << ';';
    }
    return out.str();
}

}  // namespace xilight::graph
