// Declaring a frame: resources, and passes that use them. A Graph is plain
// data; compile() turns it into a plan and ExecutableGraph runs it on Vulkan.
#pragma once

#include "xilight/graph/resources.hpp"
#include "xilight/graph/usage.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace xilight::graph {

enum class PassKind { graphics, compute, transfer };

// Load and store operations of an attachment, declared with its use.
struct AttachmentOps {
    VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_CLEAR;
    VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_STORE;
    VkClearValue clear{};

    static AttachmentOps clear_color(float r, float g, float b, float a);
    static AttachmentOps clear_depth(float depth);
    static AttachmentOps keep();  // load the previous contents
};

// What a use may say besides its usage: which part of an image it touches,
// and the descriptor binding through which the graph binds it for the pass
// (ExecutableGraph then writes the pass's descriptor set; see
// Graph::set_layout_bindings). Sampled images bound with a sampler are
// combined image samplers.
struct UseOptions {
    Subresources range{};
    std::uint32_t binding = invalid_index;  // invalid: the graph binds nothing for this use
    VkSampler sampler = VK_NULL_HANDLE;
};

class PassContext;
using RecordFn = std::function<void(const PassContext&)>;

// A usage declared by its synchronization state (PassBuilder::access), with
// the name it is shown under.
struct CustomUsage {
    std::string name;
    UsageInfo info;  // info.name views `name`
};

// How a resource lives.
enum class Lifetime {
    transient,   // made by the graph, alive within one execution; its memory may be shared
    persistent,  // made by the graph, kept across executions: version 0 is what the last one left
    history,     // the previous execution's last version of a persistent resource (read-only)
    imported,    // owned by the engine
};

struct ResourceDecl;

// One declared use of a resource by a pass.
struct Use {
    bool is_image = true;
    std::uint32_t resource = invalid_index;
    std::uint32_t version = 0;               // the version read (for writes: the one overwritten)
    std::uint32_t graph = 0;                 // the identity of the Graph the handle came from
    std::uint32_t produces = invalid_index;  // writes: the version this use makes
    Usage usage = Usage::sampled_fragment;
    std::shared_ptr<const CustomUsage> custom;  // usage == custom only
    Subresources range{};                    // images only
    AttachmentOps ops;                       // attachments only
    std::uint32_t binding = invalid_index;
    VkSampler sampler = VK_NULL_HANDLE;
    std::uint32_t resolve_source = invalid_index;  // resolve_attachment: the multisampled colour attachment
    VkResolveModeFlagBits resolve_mode = VK_RESOLVE_MODE_AVERAGE_BIT;

    const UsageInfo& info() const { return custom ? custom->info : usage_info(usage); }
    // Does the use depend on the old contents of what it touches?
    bool reads_previous() const;
    // Is the version it makes the old one with only part changed (a write to
    // some mips or layers, or one that reads)? Then the old one must exist.
    bool keeps_previous(const ResourceDecl& resource) const;
};

struct PassDecl {
    std::string name;
    PassKind kind = PassKind::graphics;
    std::vector<Use> uses;
    bool side_effects = false;  // never culled (e.g. writes a host-visible buffer it does not declare)
    bool conditional = false;   // may be switched off per execution (ExecutableGraph::set_enabled)
    RecordFn record;
};

struct ResourceDecl {
    bool is_image = true;
    ImageDesc image;
    BufferDesc buffer;
    Lifetime lifetime = Lifetime::transient;
    VkImage external_image = VK_NULL_HANDLE;
    VkImageView external_view = VK_NULL_HANDLE;
    VkBuffer external_buffer = VK_NULL_HANDLE;
    ResourceState initial;  // imported, untracked only
    ResourceState final;    // imported: as given; exported: state_after(export usage)
    TrackedState* tracked = nullptr;  // imported and tracked
    bool exported = false;
    Usage export_usage = Usage::transfer_src;  // exported only: who reads it after the graph
    std::uint32_t versions = 1;  // versions made so far (version 0 is the initial contents)
    std::uint32_t history = invalid_index;     // persistent: its history resource, if one was asked for
    std::uint32_t history_of = invalid_index;  // history: the persistent resource it is the past of

    const std::string& name() const { return is_image ? image.name : buffer.name; }
    bool imported() const { return lifetime == Lifetime::imported; }
    bool persistent() const { return lifetime == Lifetime::persistent || lifetime == Lifetime::history; }
    // Its state at the start of an execution comes from the previous one.
    bool tracked_across_executions() const { return persistent() || tracked != nullptr; }
    // Version 0 holds data (it need not be written before it is read).
    bool has_initial_contents() const;
};

class Graph;

// Handed to a pass's setup function; every use goes through it.
class PassBuilder {
public:
    // Attachments of a graphics pass: one mip level, and the layers rendered
    // (layered rendering when more than one).
    ImageHandle color_attachment(ImageHandle image, AttachmentOps ops = {}, Subresources range = {});
    ImageHandle depth_attachment(ImageHandle image, AttachmentOps ops = AttachmentOps::clear_depth(1.0f),
                                 Subresources range = {});
    void depth_read(ImageHandle image, Subresources range = {});  // depth test against it without writing
    // `target` receives the multisample resolve of the colour attachment `multisampled` of this pass.
    ImageHandle resolve_attachment(ImageHandle target, ImageHandle multisampled,
                                   VkResolveModeFlagBits mode = VK_RESOLVE_MODE_AVERAGE_BIT);

    // Any other named use. A use whose usage writes returns the new version.
    void read(ImageHandle image, Usage usage, const UseOptions& options = {});
    ImageHandle write(ImageHandle image, Usage usage, const UseOptions& options = {});
    void read(BufferHandle buffer, Usage usage, const UseOptions& options = {});
    BufferHandle write(BufferHandle buffer, Usage usage, const UseOptions& options = {});

    // A use no named usage describes, as stages, access and layout (and the
    // Vulkan usage flags it needs). Returns the new version when info.writes.
    ImageHandle access(ImageHandle image, const UsageInfo& info, const UseOptions& options = {});
    BufferHandle access(BufferHandle buffer, const UsageInfo& info, const UseOptions& options = {});

    void set_side_effects();  // keep the pass even if nothing reads its results
    // The pass may be switched off for an execution without recompiling
    // (ExecutableGraph::set_enabled; it starts on). Off, it records nothing
    // but its barriers, so what it writes keeps its previous contents:
    // validate() refuses a transient that it makes and another pass uses.
    void set_conditional();

private:
    friend class Graph;
    PassBuilder(Graph& graph, PassDecl& pass) : graph_(graph), pass_(pass) {}
    template <typename Handle>
    Handle use(Handle handle, bool is_image, Usage usage, std::shared_ptr<const CustomUsage> custom,
               const UseOptions& options, AttachmentOps ops);
    Graph& graph_;
    PassDecl& pass_;
};

class Graph {
public:
    Graph();

    // Transients: the graph makes them; alive within one execution.
    ImageHandle create_image(const ImageDesc& desc);
    BufferHandle create_buffer(const BufferDesc& desc);

    // Persistent resources: the graph makes them and keeps them from one
    // execution to the next, with their state. Version 0 is what the previous
    // execution left (zero before the first), so a pass may read and update it.
    ImageHandle create_persistent_image(const ImageDesc& desc);
    BufferHandle create_persistent_buffer(const BufferDesc& desc);
    // The previous execution's last version of a persistent resource, to read
    // while this execution writes a new one (ping-pong: two physical copies,
    // swapped every execution; zero in the first). Its version 0 is then not
    // meaningful: write the persistent resource before reading it.
    ImageHandle history(ImageHandle persistent);
    BufferHandle history(BufferHandle persistent);

    ImageHandle import_image(const ImportedImage& image);
    BufferHandle import_buffer(const ImportedBuffer& buffer);

    // Keep a transient alive after execution and leave it ready for `usage`
    // (e.g. transfer_src for a readback, sampled_fragment for the next frame).
    void export_image(ImageHandle image, Usage usage);
    void export_buffer(BufferHandle buffer, Usage usage);

    // setup declares the pass's uses; record is called when the compiled
    // graph is recorded into a command buffer. The name is for people (debug
    // labels, timings, errors); the handle is how code finds the pass again.
    PassHandle add_pass(std::string name, PassKind kind, const std::function<void(PassBuilder&)>& setup,
                        RecordFn record);

    const std::vector<ResourceDecl>& resources() const { return resources_; }
    const std::vector<PassDecl>& passes() const { return passes_; }
    std::uint32_t id() const { return id_; }  // carried by every handle this graph makes

    // The descriptor-set layout of a pass: one binding per use declared with
    // a binding number, its descriptor type and shader stages from the usage.
    // Throws GraphError for a pass of another graph, or an unknown name.
    std::vector<VkDescriptorSetLayoutBinding> set_layout_bindings(PassHandle pass) const;
    std::vector<VkDescriptorSetLayoutBinding> set_layout_bindings(const std::string& pass) const;

    // Everything that decides the compiled plan (descriptions, passes, uses),
    // but not the callbacks or imported handles: when it changes, recompile.
    std::string signature() const;

private:
    friend class PassBuilder;
    std::uint32_t add_resource(ResourceDecl decl);
    std::uint32_t history_of(std::uint32_t persistent, bool is_image);
    std::uint32_t id_;
    std::vector<ResourceDecl> resources_;
    std::vector<PassDecl> passes_;
};

}  // namespace xilight::graph
