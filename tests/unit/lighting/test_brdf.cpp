// shaders/brdf.glsl compiled as C++ (lighting/brdf.hpp), the same lines the
// forward shader runs, against the glTF 2.0 specification's formulas
// (Appendix B) written out again here in double precision:
// - pointwise, on a grid of materials and directions;
// - white furnace: the directional albedo (integral of f (n.l) over the
//   hemisphere) of a white material is what the specification's
//   single-scattering BRDF gives, at most 1 (1 for smooth metals) except
//   where the specification's own layering exceeds it (dielectrics seen at
//   more than about 50 degrees);
// - the ambient specular fit against the integrated specular albedo;
// - edge cases (roughness 0, grazing view, l = -v) stay finite.
// XILIGHT_BRDF_TABLE=1 in the environment prints the measured albedos and the
// fit's errors (docs/brdf.md lists them).
#include "hemisphere_integrals.hpp"
#include "lighting/brdf.hpp"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

namespace xilight::lighting {
namespace {

using glm::dvec3;
using namespace test;

bool print_tables()
{
    const char* value = std::getenv("XILIGHT_BRDF_TABLE");
    return value != nullptr && value[0] != '\0' && value[0] != '0';
}

// ---------------------------------------------------------------------------
// The reference: the specification's formulas in double, written the way the
// specification first states them (G = G1(l) G1(v), f_spec = F D G /
// (4 n.l n.v)) rather than brdf.glsl's folded visibility term.

// Smith's masking term for GGX, one direction.
double reference_g1(double alpha, double n_dot_x)
{
    const double a2 = alpha * alpha;
    return 2.0 * n_dot_x / (n_dot_x + std::sqrt(a2 + (1.0 - a2) * n_dot_x * n_dot_x));
}

struct ReferenceBrdf {
    dvec3 diffuse{0.0};
    dvec3 specular{0.0};
    dvec3 total() const { return diffuse + specular; }
};

ReferenceBrdf reference_brdf(dvec3 base_color, double metallic, double roughness, dvec3 n, dvec3 l, dvec3 v)
{
    const double n_dot_l = glm::dot(n, l);
    const double n_dot_v = glm::dot(n, v);
    if (n_dot_l <= 0.0 || n_dot_v <= 0.0) return {};
    const dvec3 h = glm::normalize(l + v);
    const double alpha = reference_alpha(roughness);

    const dvec3 c_diff = base_color * (1.0 - metallic);
    const dvec3 f0 = dvec3(0.04) * (1.0 - metallic) + base_color * metallic;
    const dvec3 fresnel = f0 + (dvec3(1.0) - f0) * std::pow(1.0 - std::abs(glm::dot(v, h)), 5.0);
    const double d = reference_d(alpha, glm::dot(n, h));
    const double g = reference_g1(alpha, n_dot_l) * reference_g1(alpha, n_dot_v);

    ReferenceBrdf f;
    f.diffuse = (dvec3(1.0) - fresnel) * c_diff / pi;
    f.specular = fresnel * (d * g / (4.0 * n_dot_l * n_dot_v));
    return f;
}



// The directional albedo of brdf.glsl's gltf_brdf, integral of f(l, v) (n.l)
// over l, with the BRDF a black box (hemisphere_integrals.hpp). Deterministic.
dvec3 shader_albedo(glm::vec3 base_color, float metallic, float roughness, double theta_view,
                    Lattice lattice = lattice_4181)
{
    return directional_albedo(
        [&](glm::vec3 n, glm::vec3 l, glm::vec3 v) { return shading::gltf_brdf(base_color, metallic, roughness, n, l, v); },
        {reference_alpha(roughness)}, theta_view, lattice);
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton's method on the
// Legendre recurrence).
struct GaussRule {
    std::vector<double> nodes;
    std::vector<double> weights;
};

GaussRule gauss_legendre(int order)
{
    GaussRule rule;
    for (int i = 0; i < order; ++i) {
        double x = std::cos(pi * (i + 0.75) / (order + 0.5));
        double derivative = 1.0;
        for (int iteration = 0; iteration < 100; ++iteration) {
            double p_previous = 1.0;
            double p = x;
            for (int k = 2; k <= order; ++k) {
                const double p_next = ((2.0 * k - 1.0) * x * p - (k - 1.0) * p_previous) / k;
                p_previous = p;
                p = p_next;
            }
            derivative = order * (x * p - p_previous) / (x * x - 1.0);
            const double step = p / derivative;
            x -= step;
            if (std::abs(step) < 1e-15) break;
        }
        rule.nodes.push_back(x);
        rule.weights.push_back(2.0 / ((1.0 - x * x) * derivative * derivative));
    }
    return rule;
}

// integral over [a, b] of g with the rule mapped onto it.
template <typename Value, typename Function>
Value integrate(const GaussRule& rule, double a, double b, Function g)
{
    Value sum(0.0);
    const double half = 0.5 * (b - a);
    for (std::size_t i = 0; i < rule.nodes.size(); ++i)
        sum += g(a + half * (1.0 + rule.nodes[i])) * (rule.weights[i] * half);
    return sum;
}

// The same albedo of the reference formula, integrated another way: each
// lobe by itself, in spherical coordinates, Gauss-Legendre in the polar
// angle and the midpoint rule in the azimuth (periodic, so it converges
// fast). The diffuse part: f_diffuse (n.l) over l. The specular part over
// the half vector h (f_spec (n.l) 4 (v.h), the Jacobian of l = reflect(v, h)),
// up to the polar angle where l reaches the horizon, in closed form: for
// v = (sin t, 0, cos t) and h at (theta, phi), n.l = A cos(2 theta - psi)
// with tan psi = tan t cos phi, so l is above the surface for
// theta < pi/4 + psi/2. Panels that double in width from alpha / 4 resolve the
// peak of D at any roughness, and no panel straddles the horizon.
ReferenceBrdf reference_albedo(dvec3 base_color, double metallic, double roughness, double theta_view,
                               int order = 16, int azimuths = 96)
{
    const GaussRule rule = gauss_legendre(order);
    const double alpha = reference_alpha(roughness);
    const dvec3 v = view_at(theta_view);
    const double theta_v = theta_view * pi / 180.0;
    ReferenceBrdf sum;
    for (int j = 0; j < azimuths; ++j) {
        const double phi = 2.0 * pi * (j + 0.5) / azimuths;
        const dvec3 azimuth(std::cos(phi), std::sin(phi), 0.0);
        auto direction = [&](double theta) { return std::sin(theta) * azimuth + dvec3(0.0, 0.0, std::cos(theta)); };
        // Diffuse, four panels over [0, pi/2].
        for (int panel = 0; panel < 4; ++panel) {
            sum.diffuse += integrate<dvec3>(rule, panel * pi / 8.0, (panel + 1) * pi / 8.0, [&](double theta) {
                const dvec3 l = direction(theta);
                return reference_brdf(base_color, metallic, roughness, up, l, v).diffuse * (l.z * std::sin(theta));
            });
        }
        // Specular, over the half vector.
        const double psi = std::atan2(std::sin(theta_v) * std::cos(phi), std::cos(theta_v));
        const double theta_max = 0.25 * pi + 0.5 * psi;
        double lower = 0.0;
        double upper = std::min(0.25 * alpha, theta_max);
        while (lower < theta_max) {
            sum.specular += integrate<dvec3>(rule, lower, upper, [&](double theta) {
                const dvec3 h = direction(theta);
                const dvec3 l = reflect_about(v, h);
                return reference_brdf(base_color, metallic, roughness, up, l, v).specular *
                       (l.z * 4.0 * glm::dot(v, h) * std::sin(theta));
            });
            lower = upper;
            upper = std::min(2.0 * upper, theta_max);
        }
    }
    const double azimuth_step = 2.0 * pi / azimuths;
    sum.diffuse *= azimuth_step;
    sum.specular *= azimuth_step;
    return sum;
}

// ---------------------------------------------------------------------------

TEST(Brdf, Helpers)
{
    const glm::vec3 base(0.9f, 0.5f, 0.1f);
    EXPECT_EQ(shading::gltf_diffuse_color(base, 0.0f), base);
    EXPECT_EQ(shading::gltf_diffuse_color(base, 1.0f), glm::vec3(0.0f));
    EXPECT_NEAR(shading::gltf_diffuse_color(base, 0.25f).x, 0.675f, 1e-6f);
    EXPECT_NEAR(shading::gltf_f0(base, 0.0f).y, 0.04f, 1e-7f);
    EXPECT_NEAR(shading::gltf_f0(base, 1.0f).x, 0.9f, 1e-6f);
    EXPECT_NEAR(shading::gltf_f0(base, 0.5f).z, 0.07f, 1e-6f);
}

// How far float rounding alone may move the specular term, relative: a float
// dot product or a normalised float vector is off by about 2e-7 (a few ulps
// of 1), which is a relative error of 2e-7 / (n.l) in n.l and so in Vis
// (likewise n.v), and an error of ~2e-7 rad in h's direction, which D turns
// into d ln D / d theta_h = 4 sin cos (1 - alpha^2) / (sin^2 + alpha^2 cos^2)
// times that (at most 2 / alpha, at theta_h = alpha). These matter only at
// grazing angles (n.l = cos 89.9 deg: 1e-4) and on the flank of a sharp peak
// (roughness 0: 4e-4); the float inputs are themselves that uncertain, so no
// float implementation can do better.
double specular_conditioning(double alpha, dvec3 n, dvec3 l, dvec3 v)
{
    constexpr double rounding = 2e-7;
    const dvec3 h = glm::normalize(l + v);
    const double cos_h = std::clamp(glm::dot(n, h), 0.0, 1.0);
    const double sin_h = std::sqrt(1.0 - cos_h * cos_h);
    const double a2 = alpha * alpha;
    const double steepness = 4.0 * sin_h * cos_h * (1.0 - a2) / (sin_h * sin_h + a2 * cos_h * cos_h);
    return rounding * (steepness + 1.0 / glm::dot(n, l) + 1.0 / glm::dot(n, v));
}

TEST(Brdf, MatchesTheSpecificationPointwise)
{
    // A tilted normal and its tangent frame, so that no direction is an axis.
    const dvec3 n = glm::normalize(dvec3(0.3, -0.5, 0.8));
    const dvec3 t = glm::normalize(glm::cross(n, dvec3(1.0, 0.0, 0.0)));
    const dvec3 b = glm::cross(n, t);
    auto direction = [&](double theta_degrees, double phi_degrees) {
        const double theta = theta_degrees * pi / 180.0;
        const double phi = phi_degrees * pi / 180.0;
        return std::sin(theta) * (std::cos(phi) * t + std::sin(phi) * b) + std::cos(theta) * n;
    };
    const glm::vec3 base(0.9f, 0.5f, 0.1f);
    const glm::vec3 n_f(n);
    // The reference sees the same float inputs, made unit in double.
    const dvec3 n_d = glm::normalize(dvec3(n_f));
    int checked = 0;
    // Where rounding adds less than 1e-6 to the tolerance: the largest
    // relative error and how many values; and the largest anywhere.
    double worst_plain = 0.0;
    double worst = 0.0;
    int plain = 0;
    for (const float roughness : {0.0f, 0.05f, 0.1f, 0.25f, 0.5f, 0.75f, 1.0f}) {
        for (const float metallic : {0.0f, 0.3f, 1.0f}) {
            for (const double theta_v : {0.0, 10.0, 30.0, 50.0, 70.0, 85.0, 89.9}) {
                for (const double theta_l : {0.0, 10.0, 30.0, 50.0, 70.0, 85.0, 89.9}) {
                    for (const double phi : {0.0, 45.0, 90.0, 135.0, 180.0}) {
                        const glm::vec3 v_f(direction(theta_v, 0.0));
                        const glm::vec3 l_f(direction(theta_l, phi));
                        const dvec3 v_d = glm::normalize(dvec3(v_f));
                        const dvec3 l_d = glm::normalize(dvec3(l_f));
                        const ReferenceBrdf expected =
                            reference_brdf(dvec3(base), metallic, roughness, n_d, l_d, v_d);
                        const glm::vec3 actual = shading::gltf_brdf(base, metallic, roughness, n_f, l_f, v_f);
                        const double conditioning =
                            specular_conditioning(reference_alpha(roughness), n_d, l_d, v_d);
                        for (int c = 0; c < 3; ++c) {
                            const double want = expected.total()[c];
                            const double tolerance = 1e-5 * want + conditioning * expected.specular[c];
                            ASSERT_NEAR(actual[c], want, tolerance)
                                << "roughness " << roughness << " metallic " << metallic << " theta_v " << theta_v
                                << " theta_l " << theta_l << " phi " << phi << " channel " << c;
                            if (want > 0.0) worst = std::max(worst, std::abs(actual[c] / want - 1.0));
                            if (conditioning < 1e-6) {
                                worst_plain = std::max(worst_plain, std::abs(actual[c] / want - 1.0));
                                ++plain;
                            }
                        }
                        ++checked;
                    }
                }
            }
        }
    }
    EXPECT_EQ(checked, 7 * 3 * 7 * 7 * 5);
    EXPECT_GT(plain, 2000);
    EXPECT_LT(worst_plain, 1e-5);
    if (print_tables())
        std::printf("pointwise: %d directions x 3 channels; largest relative error %.2g, %.2g among the %d values "
                    "that rounding cannot disturb by 1e-6\n",
                    checked, worst, worst_plain, plain);
}

TEST(Brdf, EdgeCasesStayFiniteAndNonNegative)
{
    auto finite_non_negative = [](glm::vec3 f) {
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(f[c]) || f[c] < 0.0f) return false;
        return true;
    };
    const glm::vec3 n(0.0f, 0.0f, 1.0f);
    const glm::vec3 base(0.8f, 0.6f, 0.4f);
    const glm::vec3 v = glm::normalize(glm::vec3(0.6f, 0.0f, 0.8f));
    const glm::vec3 mirror(-v.x, -v.y, v.z);
    const glm::vec3 grazing = glm::normalize(glm::vec3(1.0f, 0.0f, 1e-4f));  // n.v = 1e-4
    for (const float metallic : {0.0f, 1.0f}) {
        for (const float roughness : {0.0f, 1e-4f, 0.05f, 1.0f}) {
            SCOPED_TRACE(testing::Message() << "metallic " << metallic << " roughness " << roughness);
            // Roughness 0 at the mirror direction: the peak of D at alpha = 1e-3.
            const glm::vec3 peak = shading::gltf_brdf(base, metallic, roughness, n, mirror, v);
            EXPECT_TRUE(finite_non_negative(peak));
            EXPECT_GT(peak.x, 0.0f);
            EXPECT_TRUE(finite_non_negative(shading::gltf_brdf(base, metallic, roughness, n, n, n)));
            // Grazing view, and grazing light, each at n.x = 1e-4.
            EXPECT_TRUE(finite_non_negative(shading::gltf_brdf(base, metallic, roughness, n, n, grazing)));
            EXPECT_TRUE(finite_non_negative(shading::gltf_brdf(base, metallic, roughness, n, grazing, n)));
            EXPECT_TRUE(finite_non_negative(shading::gltf_brdf(base, metallic, roughness, n, grazing, grazing)));
            const glm::vec3 opposite(-grazing.x, -grazing.y, grazing.z);
            EXPECT_TRUE(finite_non_negative(shading::gltf_brdf(base, metallic, roughness, n, opposite, grazing)));
            // l = -v: h is undefined; one of the two is below the surface.
            EXPECT_EQ(shading::gltf_brdf(base, metallic, roughness, n, -v, v), glm::vec3(0.0f));
            const glm::vec3 horizon(1.0f, 0.0f, 0.0f);
            EXPECT_EQ(shading::gltf_brdf(base, metallic, roughness, n, -horizon, horizon), glm::vec3(0.0f));
            // Below the surface.
            EXPECT_EQ(shading::gltf_brdf(base, metallic, roughness, n, -n, v), glm::vec3(0.0f));
            EXPECT_EQ(shading::gltf_brdf(base, metallic, roughness, n, v, -n), glm::vec3(0.0f));
            // The ambient term at the ends of its range.
            for (const float n_dot_v : {0.0f, 1e-4f, 1.0f}) {
                const glm::vec3 ambient = shading::gltf_ambient_specular(base, roughness, n_dot_v);
                EXPECT_TRUE(finite_non_negative(ambient));
                EXPECT_LE(ambient.x, 1.0f);
            }
        }
    }
}

// The white furnace: base_color 1 under uniform unit radiance. What leaves
// towards v is the directional albedo; energy is conserved if it is <= 1.
const std::vector<float> furnace_roughness{0.05f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f, 1.0f};
const std::vector<double> furnace_angles{0.0, 15.0, 30.0, 45.0, 50.0, 60.0, 70.0, 75.0, 80.0, 85.0};

TEST(BrdfFurnace, DirectionalAlbedo)
{
    const bool print = print_tables();
    double worst = 0.0;
    for (const float metallic : {0.0f, 1.0f}) {
        if (print) {
            std::printf("directional albedo of gltf_brdf, base_color 1, metallic %.0f\nroughness", metallic);
            for (const double theta : furnace_angles) std::printf(" %6.0f deg", theta);
            std::printf("\n");
        }
        for (const float roughness : furnace_roughness) {
            if (print) std::printf("%9.2f", roughness);
            for (const double theta : furnace_angles) {
                SCOPED_TRACE(testing::Message() << "metallic " << metallic << " roughness " << roughness << " theta_v "
                                                << theta);
                const double albedo = shader_albedo(glm::vec3(1.0f), metallic, roughness, theta).x;
                const ReferenceBrdf reference = reference_albedo(dvec3(1.0), metallic, roughness, theta);
                if (print) std::printf(" %10.4f", albedo);
                worst = std::max(worst, std::abs(albedo / reference.total().x - 1.0));

                // It loses only what the specification's single-scattering BRDF
                // loses: the shader's integral is the reference formula's.
                EXPECT_NEAR(albedo, reference.total().x, 0.01 * reference.total().x);
                // Each lobe alone never gains energy.
                EXPECT_LE(reference.diffuse.x, 1.0);
                EXPECT_LE(reference.specular.x, 1.01);
                // Nor does the sum, except for dielectrics seen beyond about 50
                // degrees: the specification weights f_diffuse by 1 - F(v.h) for
                // each light direction, and for a grazing v most directions' h
                // are far from v, so the diffuse part keeps ~0.94 while the
                // specular part reflects up to F(n.v) ~ 0.65 (85 degrees). The
                // reference formula does the same (the check above).
                if (metallic == 1.0f || theta <= 50.0) {
                    EXPECT_LE(albedo, 1.01);
                }
                // A smooth metal (F = 1) reflects everything at normal incidence.
                if (metallic == 1.0f && roughness <= 0.2f && theta == 0.0) {
                    EXPECT_NEAR(albedo, 1.0, 0.01);
                }
            }
            if (print) std::printf("\n");
        }
    }
    if (print) std::printf("largest |gltf_brdf integral / reference integral - 1|: %.5f\n", worst);
}

TEST(BrdfFurnace, DielectricsGainEnergyAtGrazingViewAsTheSpecificationDoes)
{
    // The limit above: at 85 degrees a smooth white dielectric returns about
    // 1.59 of the light, diffuse 0.94 plus specular 0.65.
    const ReferenceBrdf reference = reference_albedo(dvec3(1.0), 0.0, 0.05, 85.0);
    EXPECT_NEAR(reference.diffuse.x, 0.939, 0.002);
    EXPECT_NEAR(reference.specular.x, 0.647, 0.002);
    EXPECT_NEAR(shader_albedo(glm::vec3(1.0f), 0.0f, 0.05f, 85.0).x, reference.total().x, 0.002);
}

TEST(BrdfFurnace, IntegratorsAreConverged)
{
    // The hardest cases: the narrowest lobes, grazing view, the roughest lobe.
    for (const float metallic : {0.0f, 1.0f}) {
        for (const float roughness : {0.05f, 0.1f, 1.0f}) {
            for (const double theta : {0.0, 45.0, 85.0}) {
                SCOPED_TRACE(testing::Message() << "metallic " << metallic << " roughness " << roughness << " theta_v "
                                                << theta);
                const double coarse = reference_albedo(dvec3(1.0), metallic, roughness, theta).total().x;
                const double fine = reference_albedo(dvec3(1.0), metallic, roughness, theta, 32, 256).total().x;
                EXPECT_NEAR(coarse, fine, 1e-5 * fine);
                const double sampled = shader_albedo(glm::vec3(1.0f), metallic, roughness, theta).x;
                const double more = shader_albedo(glm::vec3(1.0f), metallic, roughness, theta, lattice_17711).x;
                EXPECT_NEAR(sampled, more, 0.002 * more);
                EXPECT_NEAR(sampled, fine, 0.002 * fine);
            }
        }
    }
}

// gltf_ambient_specular against the specular albedo it stands for: the
// integral of F D Vis (n.l) with f0 = base_color, i.e. the albedo of the
// reference formula for a metal of that base color, at roughness values
// mostly between the nodes the fit was made on (a 0.025 grid).
// Tolerance 0.005: the fit's largest error measured here is 0.0024 for
// f0 = 0.04, 0.0030 for f0 = 0.5 and 0.0039 for f0 = 1 (docs/brdf.md).
TEST(BrdfAmbientSpecular, MatchesTheIntegratedSpecularAlbedo)
{
    const bool print = print_tables();
    const dvec3 f0(0.04, 0.5, 1.0);  // one f0 per channel
    const std::vector<double> angles{0.0, 20.0, 40.0, 60.0, 70.0, 80.0, 85.0, 88.0};
    double worst[3] = {0.0, 0.0, 0.0};
    if (print) {
        std::printf("gltf_ambient_specular - integral, f0 = 0.04 | f0 = 1\nroughness");
        for (const double theta : angles) std::printf(" %13.0f deg", theta);
        std::printf("\n");
    }
    for (const float roughness : {0.0f, 0.04f, 0.13f, 0.21f, 0.33f, 0.47f, 0.61f, 0.76f, 0.89f, 1.0f}) {
        if (print) std::printf("%9.2f", roughness);
        for (const double theta : angles) {
            const double n_dot_v = std::cos(theta * pi / 180.0);
            const dvec3 integral = reference_albedo(f0, 1.0, roughness, theta).specular;
            const glm::vec3 fit = shading::gltf_ambient_specular(glm::vec3(f0), roughness, float(n_dot_v));
            for (int c = 0; c < 3; ++c) {
                worst[c] = std::max(worst[c], std::abs(fit[c] - integral[c]));
                EXPECT_NEAR(fit[c], integral[c], 0.005)
                    << "f0 " << f0[c] << " roughness " << roughness << " theta_v " << theta;
            }
            if (print) std::printf(" %+.4f|%+.4f", fit.x - integral.x, fit.z - integral.z);
        }
        if (print) std::printf("\n");
    }
    if (print) std::printf("largest |error|: f0 0.04 %.4f, f0 0.5 %.4f, f0 1 %.4f\n", worst[0], worst[1], worst[2]);
    // The shader's own specular lobe integrates to the same (the split sum is
    // exact for a uniform environment): one point linking the two integrals.
    const dvec3 sampled = shader_albedo(glm::vec3(f0), 1.0f, 0.5f, 60.0);
    const dvec3 integral = reference_albedo(f0, 1.0, 0.5, 60.0).specular;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sampled[c], integral[c], 0.002 * integral[c]);
}
}  // namespace
}  // namespace xilight::lighting
