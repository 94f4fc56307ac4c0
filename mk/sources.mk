# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The library's sources: the one list every build (host, cross, tests) uses.
LIB_SRCS := \
	src/status.c \
	src/version.c \
	src/names.c \
	src/fx_mul.c \
	src/fx_div.c \
	src/fx_sqrt.c \
	src/fx_exp.c \
	src/fx_trig.c \
	src/fx_decimal.c \
	src/fx_parse.c \
	src/vec.c \
	src/intersect_sphere_plane.c \
	src/intersect_polygon.c \
	src/intersect_cone.c \
	src/scene.c \
	src/bvh_build.c \
	src/bvh_copies.c \
	src/bvh_traverse.c \
	src/shade.c \
	src/dispersion.c \
	src/random.c \
	src/trace.c \
	src/ray_tree.c \
	src/camera.c \
	src/path.c \
	src/render.c \
	src/ppm.c \
	src/pixels.c \
	src/flush.c \
	src/nff.c \
	src/nff_lexer.c \
	src/nff_number.c \
	src/nff_entities.c \
	src/nff_shapes.c \
	src/nff_directives.c \
	src/nff_scale.c \
	src/nff_scene.c \
	src/nff_message.c

# The built-in scenes: their own archive (build/libfxrt_scenes.a, -float,
# -double), for the programs that use them; the library does not need them.
SCENE_SRCS := \
	scenes/builtin.c \
	scenes/whitted.c \
	scenes/card.c \
	scenes/gallery.c \
	scenes/soft.c \
	scenes/prism.c \
	scenes/tiny.c

# The desktop programs (pthreads and stdio are fine here, not in the library).
TOOL_SRCS := tools/fxrt.c tools/fxrt_args.c tools/image_out.c tools/band_cuts.c tools/bands.c tools/film.c tools/keyframes.c tools/cli.c tools/nff_file.c tools/output_file.c tools/heap_bvh.c tools/ray_tree_out.c
# NFF to C tables (fixed build only).
NFF2C_SRCS := tools/nff2c.c tools/cli.c tools/nff_file.c tools/output_file.c tools/heap_bvh.c

# Host tests (GoogleTest, C++17): one binary per configuration holds them all.
# A folder of host_tests/ a part of the library: numbers/ the kernels and
# vectors, library/ the options, version, statuses and names, intersect/ the
# ray-primitive routines, bvh/, trace/ the scene, tracer and renderer, camera/
# the cameras and sampling, ray_tree/, nff/ the reader, ppm/ the writer, pixels/ the
# display formats and the flush adapter.
TEST_SRCS := \
	host_tests/main.cpp \
	host_tests/numbers/test_arith.cpp \
	host_tests/numbers/test_sqrt.cpp \
	host_tests/numbers/test_exp.cpp \
	host_tests/numbers/test_trig.cpp \
	host_tests/numbers/test_parse.cpp \
	host_tests/numbers/test_vec.cpp \
	host_tests/numbers/test_digest.cpp \
	host_tests/library/test_options.cpp \
	host_tests/library/test_names.cpp \
	host_tests/intersect/test_intersect.cpp \
	host_tests/intersect/test_stress.cpp \
	host_tests/bvh/test_bvh.cpp \
	host_tests/bvh/test_bvh_limits.cpp \
	host_tests/trace/test_scene.cpp \
	host_tests/trace/test_render.cpp \
	host_tests/trace/test_trace_limits.cpp \
	host_tests/camera/test_camera.cpp \
	host_tests/camera/test_distribution.cpp \
	host_tests/camera/test_path.cpp \
	host_tests/ray_tree/test_ray_tree.cpp \
	host_tests/nff/test_nff.cpp \
	host_tests/nff/test_nff_limits.cpp \
	host_tests/ppm/test_ppm.cpp \
	host_tests/pixels/test_pixels.cpp

# Test helpers in plain C99 (board programs can use them too).
TEST_C_SRCS := \
	host_tests/numbers/kernel_digest.c \
	host_tests/trace/hand_scene.c
