// load_gltf: the document's default scene as render-space triangles, materials,
// a camera and lights, with defaults and repairs reported as warnings.
#include "scene/area_light.hpp"
#include "scene/gltf_accessor.hpp"
#include "scene/gltf_animation.hpp"
#include "scene/gltf_context.hpp"
#include "scene/gltf_deformation.hpp"
#include "scene/gltf_draco.hpp"
#include "scene/gltf_file_contents.hpp"
#include "scene/gltf_material.hpp"
#include "scene/gltf_node_objects.hpp"
#include "scene/gltf_nodes.hpp"
#include "scene/gltf_textures.hpp"
#include "scene/primitive_modes.hpp"
#include "scene/render_space.hpp"
#include "scene/scene.hpp"
#include "scene/scene_defaults.hpp"
#include "scene/world_primitive.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

namespace xilight::scene {

namespace {

// One kind of repair, counted over the whole file, reported as one warning.
struct RepairTally {
    std::size_t count = 0;
    std::string first;  // where it first happened

    void add(std::size_t n, const std::string& where) {
        if (n > 0 && count == 0) first = where;
        count += n;
    }

    // One warning for all of them: before + count + after + where the first was.
    void warn(const gltf::LoadContext& context, const std::string& before, const std::string& after) const {
        if (count > 0) context.warn(before + std::to_string(count) + after + " (first: " + first + ")");
    }
};

class SceneAssembler {
public:
    SceneAssembler(const gltf::LoadContext& context, const LoadOptions& options, Scene& scene)
        : context_(context), options_(options), scene_(scene) {}

    void assemble() {
        scene_.contents = gltf::file_contents(context_);
        scene_.textures = gltf::convert_textures(context_);
        std::vector<gltf::SpecularGlossinessMaterial> specular_glossiness;
        scene_.materials = gltf::convert_materials(context_, specular_glossiness);
        scene_.images = gltf::convert_images(context_, scene_.textures, scene_.materials);
        gltf::bake_specular_glossiness_textures(context_, specular_glossiness, scene_);
        pose_ = requested_pose();
        const std::vector<gltf::NodeInstance> instances = gltf::flatten_scene_nodes(context_, pose_);
        node_worlds_ = gltf::node_worlds(context_, instances);
        check_vertex_budget(instances);
        for (const gltf::NodeInstance& instance : instances) {
            if (context_.model.nodes[std::size_t(instance.node)].mesh >= 0) add_mesh(instance);
        }
        if (scene_.primitives.empty()) {
            if (not_triangles_.count > 0 && degenerate_.count == 0) {
                context_.fail("no triangles: its " + std::to_string(not_triangles_.count) +
                              " primitives are points or lines, which have no surface to shade (first: " +
                              not_triangles_.first + ")");
            }
            context_.fail(degenerate_.count == 0 ? "no triangles"
                                                 : "no triangles (all " + std::to_string(degenerate_.count) +
                                                       " were degenerate)");
        }
        move_to_render_space();
        scene_.bounds = bounds_of(scene_.primitives);
        std::vector<Light> punctual_lights;
        for (const gltf::NodeInstance& instance : instances) {
            if (auto camera = gltf::node_camera(context_, instance, scene_.origin)) scene_.cameras.push_back(*camera);
            if (auto light = gltf::node_punctual_light(context_, instance, scene_.origin)) {
                punctual_lights.push_back(std::move(*light));
            }
        }
        report_repairs();
        place_cameras();
        place_lights(std::move(punctual_lights));
    }

private:
    // The animation's pose at the time asked for; none (every node at rest)
    // when no time or animation is asked for, or the file has no animations.
    gltf::ScenePose requested_pose() {
        const PoseRequest& request = options_.pose;
        const auto& animations = context_.model.animations;
        if (!request.seconds && request.animation.empty()) {
            if (!animations.empty()) {
                context_.warn("animations are not played: the scene is drawn at rest (" +
                              std::to_string(animations.size()) + (animations.size() == 1 ? " animation" : " animations") +
                              "; first: " + scene_.contents.animations.front().name +
                              "); --time SECONDS poses it, xilight view --play plays it");
            }
            return {};
        }
        const double seconds = request.seconds.value_or(0.0);
        if (!(seconds >= 0.0) || !std::isfinite(seconds)) throw PoseError("the time to pose at must be finite and >= 0");
        if (animations.empty() && request.animation.empty()) {
            context_.warn("the file has no animations: it is drawn as stored, whatever the time");
            return {};
        }
        const int animation = gltf::find_animation(context_, request.animation);
        scene_.pose = Pose{animation, seconds};
        return gltf::sample_animation(context_, animation, seconds);
    }

    std::string describe_node(int index) const {
        return gltf::describe("node", index, context_.model.nodes[std::size_t(index)].name);
    }

    // The vertices a POSITION accessor can hold: 0 when a reference is out of
    // range or the count exceeds the bytes, which reading it reports precisely.
    std::size_t stored_positions(const tinygltf::Primitive& primitive) const {
        const auto& model = context_.model;
        const auto position = primitive.attributes.find("POSITION");
        if (position == primitive.attributes.end() || position->second < 0 ||
            std::size_t(position->second) >= model.accessors.size()) {
            return 0;
        }
        const tinygltf::Accessor& accessor = model.accessors[std::size_t(position->second)];
        // A Draco mesh's accessor counts what it decodes to (decode_draco_primitive bounds the mesh too).
        if (primitive.extensions.count(gltf::draco_extension)) return accessor.count;
        if (accessor.bufferView < 0 || std::size_t(accessor.bufferView) >= model.bufferViews.size()) return 0;
        const std::size_t bytes = model.bufferViews[std::size_t(accessor.bufferView)].byteLength;
        return accessor.count <= bytes / sizeof(glm::vec3) ? accessor.count : 0;
    }

    // Before anything is read: a small file may instance a mesh many times.
    void check_vertex_budget(const std::vector<gltf::NodeInstance>& instances) const {
        const auto& model = context_.model;
        std::size_t total = 0;
        for (const gltf::NodeInstance& instance : instances) {
            const int mesh = model.nodes[std::size_t(instance.node)].mesh;
            if (mesh < 0 || std::size_t(mesh) >= model.meshes.size()) continue;  // reported when it is read
            for (const tinygltf::Primitive& primitive : model.meshes[std::size_t(mesh)].primitives) {
                total += stored_positions(primitive);
                if (total > max_scene_vertices) {
                    context_.fail("the scene has more than " + std::to_string(max_scene_vertices) +
                                  " vertices once its nodes are instanced (" + describe_node(instance.node) + ")");
                }
            }
        }
    }

    void add_mesh(const gltf::NodeInstance& instance) {
        const int mesh_index = context_.model.nodes[std::size_t(instance.node)].mesh;
        if (std::size_t(mesh_index) >= context_.model.meshes.size()) {
            context_.fail(describe_node(instance.node) + " refers to mesh " + std::to_string(mesh_index) +
                          ", but the file has " + std::to_string(context_.model.meshes.size()) + " meshes");
        }
        const tinygltf::Mesh& mesh = context_.model.meshes[std::size_t(mesh_index)];
        if (mesh.primitives.empty()) {
            context_.fail(gltf::describe("mesh", mesh_index, mesh.name) + " has no primitives (glTF requires one)");
        }
        const tinygltf::Node& node = context_.model.nodes[std::size_t(instance.node)];
        Deformation deformation{.node_world = instance.world};
        static const gltf::NodePose at_rest;
        deformation.weights =
            gltf::morph_weights(context_, instance.node, pose_.empty() ? at_rest : pose_[std::size_t(instance.node)]);
        if (node.skin >= 0) deformation.joints = gltf::joint_matrices(context_, node.skin, node_worlds_);
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const std::string where = gltf::describe("mesh", mesh_index, mesh.name) + " primitive " + std::to_string(p);
            add_primitive(mesh.primitives[p], where, deformation);
        }
    }

    // How a node deforms its mesh's primitives: morph weights, then its skin's joints.
    struct Deformation {
        glm::dmat4 node_world;
        std::vector<double> weights;  // one per morph target
        std::optional<std::vector<glm::dmat4>> joints;
    };

    void add_primitive(const tinygltf::Primitive& source, const std::string& where, const Deformation& deformation) {
        const std::optional<PrimitiveMode> mode = primitive_mode(source.mode);
        if (!mode) {
            context_.fail(where + " has mode " + std::to_string(source.mode) + ", which glTF does not define (0 to 6)");
        }
        if (!has_triangles(*mode)) {
            not_triangles_.add(1, where + ", " + std::string(mode_name(*mode)));
            return;
        }
        const std::uint32_t material = material_index(source.material, where);

        LocalTriangles local = read_triangles(source, *mode, where);
        warn_of_missing_texture_coordinates(material, local, where);
        glm::dmat4 world = deformation.node_world;
        if (source.extensions.count(gltf::draco_extension)) {
            // Draco reorders vertices: the targets' uncompressed accessors no longer match them.
            if (!source.targets.empty()) morph_targets_.add(1, where);
        } else {
            gltf::apply_morph_targets(context_, source, deformation.weights, where, local);
        }
        if (deformation.joints) {
            world = glm::translate(glm::dmat4(1.0),
                                   gltf::apply_skin(context_, source, *deformation.joints, deformation.node_world, where, local));
        }

        PrimitiveRepairs repairs;
        Primitive primitive = make_world_primitive(local, world, material, repairs);
        if (repairs.vertex_out_of_range) {
            context_.fail("POSITION of " + where + ": vertex " + std::to_string(*repairs.vertex_out_of_range) +
                          " lies beyond 1e18 scene units once placed by its nodes (single precision cannot shade it)");
        }
        degenerate_.add(repairs.degenerate_triangles, where);
        recomputed_normals_.add(repairs.recomputed_normals, where);
        if (primitive.indices.empty()) return;

        placements_.push_back({glm::dvec3(world[3]), repairs, where});
        scene_.primitives.push_back(std::move(primitive));
    }

    // The primitive's attributes and triangle list, read from its accessors
    // or decoded from its Draco mesh, positions checked finite.
    LocalTriangles read_triangles(const tinygltf::Primitive& source, PrimitiveMode mode, const std::string& where) {
        LocalTriangles local;
        if (const auto draco = source.extensions.find(gltf::draco_extension); draco != source.extensions.end()) {
            local = gltf::decode_draco_primitive(context_, draco->second, where);
        } else {
            read_accessors(source, mode, where, local);
        }
        for (std::size_t v = 0; v < local.positions.size(); ++v) {
            const glm::vec3 p = local.positions[v];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                context_.fail("POSITION of " + where + ": vertex " + std::to_string(v) + " is not finite");
            }
        }
        if (local.normals.empty()) missing_normals_.add(1, where);
        return local;
    }

    void read_accessors(const tinygltf::Primitive& source, PrimitiveMode mode, const std::string& where,
                        LocalTriangles& local) const {
        const auto position = source.attributes.find("POSITION");
        if (position == source.attributes.end()) context_.fail(where + " has no POSITION attribute");
        const bool quantized = context_.quantized();
        local.positions = gltf::read_vec3(context_, position->second, "POSITION of " + where,
                                          quantized ? gltf::Components::quantized_position : gltf::Components::floats);

        if (const auto normal = source.attributes.find("NORMAL"); normal != source.attributes.end()) {
            local.normals = gltf::read_vec3(context_, normal->second, "NORMAL of " + where,
                                            quantized ? gltf::Components::quantized_direction : gltf::Components::floats);
            if (local.normals.size() != local.positions.size()) {
                context_.fail(where + " has " + std::to_string(local.normals.size()) + " normals for " +
                              std::to_string(local.positions.size()) + " positions");
            }
        }

        read_optional_attributes(source, where, local);

        if (source.indices >= 0) {
            local.indices = gltf::read_indices(context_, source.indices, "indices of " + where, local.positions.size());
        } else {
            local.indices.resize(local.positions.size());
            std::iota(local.indices.begin(), local.indices.end(), 0u);
        }
        if (mode != PrimitiveMode::triangles) {
            local.indices = triangle_list(mode, local.indices);
        } else if (local.indices.size() % 3 != 0) {
            context_.fail(where + " has " + std::to_string(local.indices.size()) +
                          (source.indices >= 0 ? " indices" : " vertices and no indices") +
                          ", not a multiple of 3 for a triangle list");
        }
    }

    // The origin from the world-space bounds, every primitive moved to render
    // space, the emitters made lights there, and a warning where the file
    // holds its positions too coarsely for the scene's size.
    void move_to_render_space() {
        glm::dvec3 min(std::numeric_limits<double>::max()), max(std::numeric_limits<double>::lowest());
        for (std::size_t p = 0; p < scene_.primitives.size(); ++p) {
            for (const Vertex& vertex : scene_.primitives[p].vertices) {
                const glm::dvec3 world = placements_[p].node_origin + glm::dvec3(vertex.position);
                min = glm::min(min, world);
                max = glm::max(max, world);
            }
        }
        scene_.origin = render_origin(min, max);
        for (std::size_t p = 0; p < scene_.primitives.size(); ++p) {
            Primitive& primitive = scene_.primitives[p];
            place_primitive(primitive, placements_[p].node_origin - scene_.origin);
            const Material& surface = scene_.materials[primitive.material];
            // An emissive texture's surface glows but lights nothing: its pattern
            // is not one emitter's radiance (glTF viewers light nothing by emission).
            if (surface.is_emissive() && !surface.emissive_texture.present()) {
                area_lights_.push_back(make_area_light(primitive, p, surface, placements_[p].where));
            }
        }
        warn_of_lost_precision(glm::length(max - min));
    }

    // The primitive whose positions the file holds least finely, if that is
    // coarser than position_precision_limit of the scene's size.
    void warn_of_lost_precision(double scene_size) const {
        auto precision = [](const Placement& p) { return p.repairs.float_precision + p.repairs.double_precision; };
        const Placement& coarsest = *std::max_element(
            placements_.begin(), placements_.end(),
            [&](const Placement& a, const Placement& b) { return precision(a) < precision(b); });
        if (!(precision(coarsest) > position_precision_limit * scene_size)) return;
        const PrimitiveRepairs& r = coarsest.repairs;
        const bool in_vertices = r.float_precision >= r.double_precision;
        const double distance = in_vertices ? r.stored_distance : r.node_distance;
        char text[512];
        std::snprintf(text, sizeof text,
                      "%s holds its positions to %.3g units, %.2g%% of the scene's size (%.3g), and the image shows "
                      "it: %s %.3g units from %s origin (%.3g times the scene's size), where %s holds no finer. %s",
                      coarsest.where.c_str(), precision(coarsest), 100.0 * precision(coarsest) / scene_size,
                      scene_size, in_vertices ? "its float32 vertices lie" : "its node lies", distance,
                      in_vertices ? "their node's" : "the file's", distance / scene_size,
                      in_vertices ? "float32" : "double precision",
                      in_vertices ? "Keep vertices near their node's origin and put the offset in its translation"
                                  : "Move the scene nearer its file's origin");
        context_.warn(text);
    }

    // A texture that reads a coordinate set the primitive lacks sees (0, 0) everywhere.
    void warn_of_missing_texture_coordinates(std::uint32_t material, const LocalTriangles& local,
                                             const std::string& where) const {
        const Material& m = scene_.materials[material];
        for (const TextureSlot& slot : m.texture_slots()) {
            if (!slot.ref->present() || !(slot.ref->texcoord == 0 ? local.uv0 : local.uv1).empty()) continue;
            context_.warn(where + ": the " + slot.name + " of " + gltf::describe("material", int(material), m.name) +
                          " reads TEXCOORD_" + std::to_string(slot.ref->texcoord) +
                          ", which the primitive lacks; it shows the texture's colour at (0, 0) only");
        }
    }

    // TEXCOORD_0/1, COLOR_0 and TANGENT, each one per position when present.
    void read_optional_attributes(const tinygltf::Primitive& source, const std::string& where,
                                  LocalTriangles& local) const {
        using gltf::Components;
        const bool quantized = context_.quantized();
        auto read = [&](const char* name, std::initializer_list<int> types, Components components) {
            const auto found = source.attributes.find(name);
            if (found == source.attributes.end()) return std::vector<glm::vec4>();
            auto values = gltf::read_vertex_attribute(context_, found->second, std::string(name) + " of " + where, types,
                                                      components);
            if (values.size() != local.positions.size()) {
                context_.fail(where + " has " + std::to_string(values.size()) + " " + name + " values for " +
                              std::to_string(local.positions.size()) + " positions");
            }
            for (std::size_t v = 0; v < values.size(); ++v) {
                const glm::vec4 x = values[v];
                if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z) || !std::isfinite(x.w)) {
                    context_.fail(std::string(name) + " of " + where + ": vertex " + std::to_string(v) + " is not finite");
                }
            }
            return values;
        };
        auto uv = [](const std::vector<glm::vec4>& values) {
            std::vector<glm::vec2> out(values.size());
            for (std::size_t v = 0; v < values.size(); ++v) out[v] = glm::vec2(values[v]);
            return out;
        };
        const Components texcoords = quantized ? Components::quantized_position : Components::floats_or_normalized_unsigned;
        local.uv0 = uv(read("TEXCOORD_0", {TINYGLTF_TYPE_VEC2}, texcoords));
        local.uv1 = uv(read("TEXCOORD_1", {TINYGLTF_TYPE_VEC2}, texcoords));
        local.colors = read("COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, Components::floats_or_normalized_unsigned);
        for (glm::vec4& c : local.colors) c = glm::clamp(c, 0.0f, 1.0f);
        local.tangents = read("TANGENT", {TINYGLTF_TYPE_VEC4}, quantized ? Components::quantized_direction : Components::floats);
    }

    std::uint32_t material_index(int index, const std::string& where) {
        if (index < 0) {
            if (!default_material_) {
                default_material_ = std::uint32_t(scene_.materials.size());
                scene_.materials.push_back(gltf::default_material());
            }
            return *default_material_;
        }
        if (std::size_t(index) >= context_.model.materials.size()) {
            context_.fail(where + " refers to material " + std::to_string(index) + ", but the file has " +
                          std::to_string(context_.model.materials.size()) + " materials");
        }
        return std::uint32_t(index);
    }

    static Bounds bounds_of(const std::vector<Primitive>& primitives) {
        Bounds bounds{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(std::numeric_limits<float>::lowest())};
        for (const Primitive& primitive : primitives) {
            for (const Vertex& vertex : primitive.vertices) {
                bounds.min = glm::min(bounds.min, vertex.position);
                bounds.max = glm::max(bounds.max, vertex.position);
            }
        }
        return bounds;
    }

    void report_repairs() {
        missing_normals_.warn(context_, "computed flat normals for ", " primitives without NORMAL");
        recomputed_normals_.warn(context_, "recomputed ", " zero-length or NaN normals from the geometry");
        degenerate_.warn(context_, "dropped ", " degenerate triangles, of zero area or with coincident corners");
        not_triangles_.warn(context_, "skipped ", " primitives of points or lines, which have no surface to shade");
        morph_targets_.warn(context_, "morph targets of Draco-compressed primitives are ignored: ",
                            " primitives are drawn in their base shape");
    }

    void place_cameras() {
        for (Camera& camera : scene_.cameras) {
            if (camera.zfar != 0.0f) continue;
            camera.zfar = far_plane_for_bounds(camera.position, camera.znear, scene_.bounds);
            context_.warn("camera '" + camera.name + "' has no zfar; using " + std::to_string(camera.zfar) +
                          " from the scene bounds");
        }
        if (scene_.cameras.empty()) {
            scene_.camera = default_camera(scene_.bounds, scene_.primitives);
            context_.warn("no camera; using a default camera framing the scene");
            return;
        }
        scene_.camera = scene_.cameras.front();
    }

    // Area lights first: a frame renders the first lights when a scene has
    // more than it holds, and an emitter in the scene is what the image shows
    // lighting it.
    void place_lights(std::vector<Light> punctual_lights) {
        scene_.lights = std::move(area_lights_);
        for (Light& light : punctual_lights) scene_.lights.push_back(std::move(light));
        if (scene_.lights.empty()) {
            scene_.lights.push_back(default_sun(scene_.camera));
            scene_.default_sky = default_sky_radiance();
            context_.warn("no light; using a default sun from behind the camera and a uniform sky");
        }
    }

    // Where a primitive's positions are relative to until move_to_render_space.
    struct Placement {
        glm::dvec3 node_origin;     // its node's world-space origin
        PrimitiveRepairs repairs;   // with how finely the file holds it
        std::string where;          // "mesh 0 'floor' primitive 0"
    };

    const gltf::LoadContext& context_;
    const LoadOptions& options_;
    Scene& scene_;
    gltf::ScenePose pose_;  // empty: at rest
    std::vector<std::optional<glm::dmat4>> node_worlds_;
    std::vector<Placement> placements_;  // one per primitive
    std::optional<std::uint32_t> default_material_;
    std::vector<Light> area_lights_;
    RepairTally missing_normals_, recomputed_normals_, degenerate_, not_triangles_, morph_targets_;
};

}  // namespace

Scene load_gltf_from_memory(std::span<const unsigned char> bytes, const std::filesystem::path& file,
                            const LoadOptions& options) {
    Scene scene;
    scene.source = file;
    const gltf::LoadContext context{file, gltf::parse_document(bytes, file, scene.warnings), scene.warnings};
    SceneAssembler(context, options, scene).assemble();
    return scene;
}

Scene load_gltf(const std::filesystem::path& file, const LoadOptions& options) {
    return load_gltf_from_memory(gltf::read_file(file), file, options);
}

}  // namespace xilight::scene
