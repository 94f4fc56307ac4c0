#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
"""Writes scenes/whitted.nff and scenes/gallery.nff, the NFF versions of the
built-in scenes (scenes/whitted.c, scenes/gallery.c), as far as NFF can say it.
Run from the project's root: scripts/gen_scene_nff.py"""

def square(x, z, s):
    # counter-clockwise seen from above (+y): the front faces up
    return f"p 4\n{x:g} 0 {z:g}\n{x:g} 0 {z + s:g}\n{x + s:g} 0 {z + s:g}\n{x + s:g} 0 {z:g}\n"

def checker(x0, x1, z0, z1, s, a, b):
    out, cells = [], {0: [], 1: []}
    i = 0
    x = x0
    while x < x1 - 1e-9:
        z, k = z0, 0
        while z < z1 - 1e-9:
            parity = (int(round((x - x0) / s)) + int(round((z - z0) / s)) + int(round(x0 / s)) + int(round(z0 / s))) & 1
            cells[parity].append(square(x, z, s))
            z += s
        x += s
    return f"f {a}\n" + "".join(cells[0]) + f"f {b}\n" + "".join(cells[1])

whitted = """# whitted.nff - the built-in scene 'whitted' (scenes/whitted.c) in NFF:
# after Whitted's 1980 image, a red and yellow checkered floor, a glass sphere in
# front, a mirror sphere behind it, a blue sky, one light.
# What NFF cannot say, and how it is said here instead:
# - the checker pattern: 12 x 19 squares of 1 unit, two materials;
# - Fresnel terms and the faint Lambert-Beer tint of the glass: a fixed mirror
#   weight (Ks 0.1) and transmitted weight (T 0.9), no tint;
# - separate highlight and mirror weights: NFF's Ks is both;
# - per-material ambient weights: the NFF convention gives 1 - Kd - Ks - T.
# Written by scripts/gen_scene_nff.py.
v
from 0.4 2.3 -6.2
at 0.35 0.95 0.5
up 0 1 0
angle 42
hither 0.001
resolution 320 240
b 0.3 0.52 0.92
l 4 9 -6
"""
whitted += checker(-6, 6, -5, 14, 1, "0.95 0.12 0.08 0.8 0 100000 0 1", "0.98 0.86 0.12 0.8 0 100000 0 1")
whitted += """# the glass sphere
f 1 1 1 0 0.1 60 0.9 1.5
s -0.35 1.05 -1.1 0.78
# the mirror
f 0.7 0.7 0.75 0.15 0.75 40 0 1
s 1.25 1.25 1.6 0.95
"""

gallery = """# gallery.nff - the built-in scene 'gallery' (scenes/gallery.c) in NFF: every
# primitive NFF has (polygons, a concave one among them, smooth patches, a cone, a
# cylinder, spheres), a mirror, two glass spheres, two coloured lights.
# What NFF cannot say, and how it is said here instead:
# - the infinite checkered plane: 16 x 14 squares of 1.5 units around the objects
#   and four large polygons beyond them, in the lighter colour;
# - Schlick and exact Fresnel terms: fixed mirror and transmitted weights;
# - the green glass's Lambert-Beer absorption: a green diffuse part instead;
# - separate highlight and mirror weights: NFF's Ks is both;
# - the scene's ambient light and per-material ambient weights: the NFF
#   convention gives 1 - Kd - Ks - T of the surface colour;
# - the lights' colours are those of the built-in times sqrt(2): the NFF
#   convention gives each of the two lights 1/sqrt(2) of its colour.
# Written by scripts/gen_scene_nff.py.
v
from 0.6 4.4 -7.0
at 0.3 0.7 1.2
up 0 1 0
angle 52
hither 0.001
resolution 320 240
b 0.05 0.07 0.12
l -5 8 -4 1.0607 0.98995 0.84853
l 6 5 -3 0.49497 0.6364 1.1314
"""
light = "0.9 0.9 0.88 0.7 0.1 100000 0 1"
gallery += checker(-12, 12, -3, 18, 1.5, "0.35 0.35 0.4 0.7 0.1 100000 0 1", light)
gallery += f"""# beyond the checkered squares: four large polygons to the horizon
f {light}
p 4
-80 0 -3
-80 0 120
-12 0 120
-12 0 -3
p 4
12 0 -3
12 0 120
80 0 120
80 0 -3
p 4
-12 0 18
-12 0 120
12 0 120
12 0 18
p 4
-80 0 -40
-80 0 -3
80 0 -3
80 0 -40
# the mirror, clear glass, green glass
f 0.8 0.8 0.8 0.1 0.85 80 0 1
s -2.2 1.1 2.2 1.1
f 1 1 1 0 0.1 90 0.9 1.52
s 0.2 0.8 0 0.8
f 0.2 0.9 0.4 0.1 0.1 60 0.8 1.45
s 2.2 0.75 0.9 0.75
# a five-pointed star standing upright behind the spheres, in the plane z = 4.5
f 0.85 0.1 0.3 0.7 0.1 10 0 1
p 10
0 3.9 4.5
0.47 2.85 4.5
1.62 2.75 4.5
0.76 1.98 4.5
1 0.85 4.5
0 1.42 4.5
-1 0.85 4.5
-0.76 1.98 4.5
-1.62 2.75 4.5
-0.47 2.85 4.5
# a bent strip: four triangles with the normals of a cylinder of radius 1
f 0.9 0.7 0.25 0.6 0.25 30 0 1
pp 3
3.2 0 3 -0.8 0 -0.6
4 0 2.4 0 0 -1
3.2 1.6 3 -0.8 0 -0.6
pp 3
4 0 2.4 0 0 -1
4 1.6 2.4 0 0 -1
3.2 1.6 3 -0.8 0 -0.6
pp 3
4 0 2.4 0 0 -1
4.8 0 3 0.8 0 -0.6
4 1.6 2.4 0 0 -1
pp 3
4.8 0 3 0.8 0 -0.6
4.8 1.6 3 0.8 0 -0.6
4 1.6 2.4 0 0 -1
# a cone, matte orange, and a cylinder, blue plastic
f 0.95 0.45 0.1 0.75 0.1 20 0 1
c -0.9 0 -1.6 0.55
  -0.9 1.5 -1.6 0.05
f 0.15 0.3 0.9 0.7 0.2 4.81884 0 1
c -1.7 0 -1.6 0.35
  -1.7 1.2 -1.6 0.35
"""
open("scenes/whitted.nff", "w").write(whitted)
open("scenes/gallery.nff", "w").write(gallery)
