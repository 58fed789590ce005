#!/usr/bin/env python3
"""Writes shaders/sheen_albedo_table.glsl: two tables of KHR_materials_sheen
for shaders/brdf.glsl. The first is the directional albedo of the sheen's lobe
as brdf.glsl writes it (the Charlie
distribution and visibility of Estevez and Kulla, "Production Friendly
Microfacet Sheen BRDF", 2017, as the Khronos sample viewer evaluates them;
white sheen colour):

    E(mu, r) = integral over l of D(h) V(l, v) (n.l) dl,
    D = (2 + 1/a) sin(theta_h)^(1/a) / (2 pi),  a = max(r, 0.07)^2,
    V = min(1 / ((1 + Lambda(n.v) + Lambda(n.l)) 4 n.l n.v), 1),

The second is what the sheen takes, in a uniform environment, from a
Lambertian layer below it by the extension's albedo scaling
min(1 - E(n.v), 1 - E(n.l)) (a white sheen; a sheen of strength s takes s times
as much, since min(1 - s E(v), 1 - s E(l)) = 1 - s max(E(v), E(l))):

    M(mu, r) = integral over l of max(E(mu), E(n.l)) (n.l) / pi dl
             = integral from 0 to 1 of max(E(mu), E(x)) 2 x dx.

Each is a 25 x 25 grid that brdf.glsl's gltf_sheen_table interpolates
bilinearly: rows in u = log(r / 0.07) / log(1 / 0.07) (the lobe's exponent
1/a changes fastest at small r), columns in t = sqrt(mu) (E is steepest at
grazing views). E is clamped to 1: at grazing views of a smooth sheen the
lobe's integral exceeds 1 (the visibility's clamp does not conserve energy),
and albedo scaling needs 1 - E >= 0. The column mu = 0 holds E at mu = 1e-4.

Usage: python3 scripts/sheen_albedo_table.py [OUTPUT]   (numpy; about 5 minutes on 2 cores)
"""
import sys
from multiprocessing import Pool
from pathlib import Path

import numpy as np

MIN_ROUGHNESS = 0.07  # brdf.glsl: gltf_sheen_roughness
SIZE = 25             # brdf.glsl: gltf_sheen_albedo


def lambda_sheen(cos_theta, a):
    """Estevez and Kulla's fitted Lambda, interpolated in (1 - a)^2 (brdf.glsl: gltf_sheen_lambda)."""
    t = (1.0 - a) ** 2

    def ell(x):
        k = [21.5473 + t * (25.3245 - 21.5473), 3.82987 + t * (3.32435 - 3.82987), 0.19823 + t * (0.16801 - 0.19823),
             -1.97760 + t * (-1.27393 + 1.97760), -4.32054 + t * (-4.85967 + 4.32054)]
        return k[0] / (1.0 + k[1] * np.power(x, k[2])) + k[3] * x + k[4]

    c = np.abs(cos_theta)
    return np.where(c < 0.5, np.exp(ell(c)), np.exp(2.0 * ell(0.5) - ell(1.0 - c)))


def albedo(mu, r, n_theta=1600, n_phi=256):
    """E(mu, r) by the midpoint rule in cos(theta_l) and phi over the upper hemisphere."""
    a = max(r, MIN_ROUGHNESS) ** 2
    v = np.array([np.sqrt(1.0 - mu * mu), 0.0, mu])
    c = (np.arange(n_theta) + 0.5) / n_theta
    phi = (np.arange(n_phi) + 0.5) / n_phi * 2.0 * np.pi
    cl, ph = np.meshgrid(c, phi, indexing="ij")
    sl = np.sqrt(1.0 - cl * cl)
    l = np.stack([sl * np.cos(ph), sl * np.sin(ph), cl], axis=-1)
    h = l + v
    h /= np.linalg.norm(h, axis=-1, keepdims=True)
    sin_h2 = np.maximum(1.0 - h[..., 2] ** 2, 0.0)
    d = (2.0 + 1.0 / a) * sin_h2 ** (0.5 / a) / (2.0 * np.pi)
    vis = np.minimum(1.0 / ((1.0 + lambda_sheen(mu, a) + lambda_sheen(cl, a)) * 4.0 * cl * mu), 1.0)
    return float((d * vis * cl).sum() * (1.0 / n_theta) * (2.0 * np.pi / n_phi))


FINE = 400  # the n.l samples of M's integral, uniform in sqrt(n.l) like the table's columns


def row_roughness(row):
    return MIN_ROUGHNESS * (1.0 / MIN_ROUGHNESS) ** (row / (SIZE - 1))


def clamped_albedo(point):
    mu, r = point
    return min(albedo(max(mu, 1e-4), r), 1.0)


def main():
    output = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent / "shaders/sheen_albedo_table.glsl"
    columns = (np.arange(SIZE) / (SIZE - 1)) ** 2
    # M's integrand at midpoints in t = sqrt(x): 2 x dx = 4 t^3 dt.
    t = (np.arange(FINE) + 0.5) / FINE
    fine = t * t
    points = [(mu, row_roughness(row)) for row in range(SIZE) for mu in list(columns) + list(fine)]
    with Pool() as pool:
        values = np.array(pool.map(clamped_albedo, points)).reshape(SIZE, SIZE + FINE)
    albedos, fine_albedos = values[:, :SIZE], values[:, SIZE:]
    taken = np.array([[(np.maximum(e, fine_albedos[row]) * 4.0 * t ** 3).sum() / FINE for e in albedos[row]]
                      for row in range(SIZE)])
    lines = []
    for table in (albedos, taken):
        lines += ["    " + ", ".join("%.5f" % e for e in table[row]) for row in range(SIZE)]
    text = ("// Written by scripts/sheen_albedo_table.py, for brdf.glsl's gltf_sheen_table:\n"
            "// KHR_materials_sheen's directional albedo E (rows 0 to 24) and what it takes\n"
            "// from a Lambertian layer below in a uniform environment, M (rows 25 to 49),\n"
            "// for a white sheen. Row k of a table: roughness 0.07 (1 / 0.07)^(k / 24);\n"
            "// column j: n.v = (j / 24)^2. Values, not code: brdf.glsl declares the array.\n"
            + ",\n".join(lines) + "\n")
    output.write_text(text)
    print("wrote %s: E from %.4f to %.4f, M from %.4f to %.4f" % (output, albedos.min(), albedos.max(), taken.min(), taken.max()))


if __name__ == "__main__":
    main()
