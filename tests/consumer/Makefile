# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# card.c built against an installed fxrt (make install) through pkg-config, as a
# user's own Makefile would: PKG_CONFIG_PATH=PREFIX/lib/pkgconfig make card
# (scripts/check_install.sh builds it from a copy in a temporary folder).
PKG_CONFIG ?= pkg-config
CFLAGS += -std=c99 -O2 $(shell $(PKG_CONFIG) --cflags fxrt-scenes fxrt)
LDLIBS += $(shell $(PKG_CONFIG) --libs fxrt-scenes fxrt)

card: card.c
