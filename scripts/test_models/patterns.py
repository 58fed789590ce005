"""The test models' texture images, drawn as uint8 numpy arrays (sRGB 8-bit unless said otherwise):
the orientation pattern (asymmetric under every flip and rotation), the 4 x 2 atlas, the occlusion
border, the alpha checker, and the four textures of the metallic-roughness model (base colour,
metallic-roughness, tangent-space normals, emissive).
"""

import math

import numpy as np


def _grid(height, width):
    """Pixel-centre coordinates: x to the right, y downwards, both in [0, 1)."""
    y, x = np.mgrid[0:height, 0:width]
    return (x + 0.5) / width, (y + 0.5) / height


def orientation_pattern(size=128):
    """Four quadrants of different colours (top-left red, top-right green, bottom-left blue,
    bottom-right yellow) under a dark letter F and a light arrow pointing right along the
    bottom: asymmetric under every flip and rotation. Every channel lies in 30..220."""
    x, y = _grid(size, size)
    image = np.empty((size, size, 3), np.uint8)
    top, leftside = y < 0.5, x < 0.5
    image[top & leftside] = (200, 70, 60)
    image[top & ~leftside] = (70, 160, 80)
    image[~top & leftside] = (60, 90, 190)
    image[~top & ~leftside] = (210, 180, 70)
    stem = (x >= 0.20) & (x < 0.34) & (y >= 0.14) & (y < 0.84)
    arm = (x >= 0.20) & (x < 0.80) & (y >= 0.14) & (y < 0.27)
    bar = (x >= 0.20) & (x < 0.62) & (y >= 0.44) & (y < 0.56)
    image[stem | arm | bar] = (35, 35, 40)
    shaft = (x >= 0.45) & (x < 0.78) & (y >= 0.80) & (y < 0.85)
    head = (x >= 0.78) & (x < 0.92) & (np.abs(y - 0.825) < 0.09 * (0.92 - x) / 0.14)
    image[shaft | head] = (220, 215, 200)
    return image


ATLAS_COLOURS = [(200, 70, 60), (70, 160, 80), (60, 90, 190), (210, 180, 70), (70, 180, 190), (180, 80, 170),
                 (110, 110, 110), (110, 110, 110)]


def atlas_pattern(cell=64, columns=4, rows=2):
    """A 4 x 2 atlas of 64-texel cells, cell k = column k % 4, row k // 4. Cell k has its own colour,
    k + 1 light bars and a dark triangle in its top-left corner; cells 6 and 7 are grey filler."""
    image = np.empty((rows * cell, columns * cell, 3), np.uint8)
    x, y = _grid(cell, cell)
    for k in range(columns * rows):
        tile = np.empty((cell, cell, 3), np.uint8)
        tile[:] = ATLAS_COLOURS[k]
        if k < 6:
            for bar in range(k + 1):
                x0 = 0.40 + 0.09 * bar
                tile[(x >= x0) & (x < x0 + 0.05) & (y >= 0.35) & (y < 0.85)] = (220, 220, 210)
            tile[(x + y < 0.45)] = (35, 35, 40)
        row, column = divmod(k, columns)
        image[row * cell:(row + 1) * cell, column * cell:(column + 1) * cell] = tile
    return image


def occlusion_pattern(size=64, border=6):
    """White with a dark (40) border `border` texels wide; linear, occlusion is read from red."""
    image = np.full((size, size, 3), 255, np.uint8)
    image[:border] = image[-border:] = 40
    image[:, :border] = image[:, -border:] = 40
    return image


def checker_alpha_pattern(size=64, cells=8):
    """Orange RGB, alpha a checker of 0 and 255 (the top-left cell opaque)."""
    image = np.empty((size, size, 4), np.uint8)
    image[..., :3] = (220, 130, 50)
    index = np.arange(size) * cells // size
    image[..., 3] = np.where((index[:, None] + index[None, :]) % 2 == 0, 255, 0)
    return image


def pbr_base_colour(width=256, height=128):
    """A 16 x 8 checker of warm and cool greys, with a dark band across the top eighth (the north pole)."""
    x, y = _grid(height, width)
    image = np.empty((height, width, 3), np.uint8)
    checker = (np.floor(x * 16).astype(int) + np.floor(y * 8).astype(int)) % 2 == 0
    image[checker] = (190, 160, 120)
    image[~checker] = (100, 120, 160)
    image[y < 0.0625] = (50, 45, 40)
    return image


def pbr_metallic_roughness(width=256, height=128):
    """Linear. B (metalness): 8 vertical stripes, metal (255) and dielectric (0) in turn.
    G (roughness): 4 horizontal bands, 0.15, 0.4, 0.65, 0.9 from the top. R unused (0)."""
    x, y = _grid(height, width)
    image = np.zeros((height, width, 3), np.uint8)
    image[..., 2] = np.where(np.floor(x * 8).astype(int) % 2 == 0, 255, 0)
    roughness = np.array([0.15, 0.40, 0.65, 0.90])[np.minimum(np.floor(y * 4).astype(int), 3)]
    image[..., 1] = np.round(roughness * 255).astype(np.uint8)
    return image


def pbr_normal(width=256, height=128, columns=16, rows=8, amplitude=5.0):
    """Linear tangent-space normals (glTF: +X along +u, +Y towards the image's top, +Z out)
    of a grid of round bumps, each a raised cosine dome `amplitude` texels high."""
    cell_w, cell_h = width / columns, height / rows
    radius = 0.42 * min(cell_w, cell_h)
    col, row = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
    dx = (col % cell_w) - cell_w / 2
    dy = (row % cell_h) - cell_h / 2
    distance = np.hypot(dx, dy)
    inside = distance < radius
    # h = A cos^2(pi d / 2r); dh/dd = -A (pi / 2r) sin(pi d / r)
    slope = np.where(inside, -amplitude * (math.pi / (2 * radius)) * np.sin(math.pi * distance / radius), 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        ux = np.where(distance > 0, dx / distance, 0.0)
        uy = np.where(distance > 0, dy / distance, 0.0)
    dh_dcol, dh_drow = slope * ux, slope * uy
    # the image's up is -row, so dh/dup = -dh/drow
    normal = np.stack([-dh_dcol, dh_drow, np.ones_like(dh_dcol)], axis=-1)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    return np.round((normal * 0.5 + 0.5) * 255).astype(np.uint8)


def pbr_emissive(width=256, height=128):
    """Black with 24 small glowing dots (8 x 3, radius 3 texels), between the bumps."""
    col, row = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
    image = np.zeros((height, width, 3), np.uint8)
    for j in range(8):
        for i in range(3):
            cx, cy = (j + 0.5) * width / 8 + width / 32, (i + 1) * height / 4
            image[np.hypot(col - cx, row - cy) < 3.0] = (255, 190, 80)
    return image
