# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# make install PREFIX=/usr/local DESTDIR=: the public headers into include/ (the
# profiles into include/fxrt/profiles/, for -DFXRT_CONFIG_FILE='"fxrt/profiles/tiny.h"'), the
# three libraries and the three scene archives into lib/, a pkg-config file for
# each number type and one for the scenes into lib/pkgconfig/, the four programs
# into bin/ and the man page fxrt(1) into share/man/man1/; nothing else.  It
# builds what is missing first and only copies what is up to date.  make
# uninstall removes those files again (the folders stay).
PREFIX ?= /usr/local
DESTDIR ?=
INSTALL ?= install
INSTALL_ROOT = $(DESTDIR)$(PREFIX)

# "0.3.0": FXRT_VERSION of include/fxrt_version.h, the one place it is written
FXRT_VERSION_TEXT := $(shell sed -n 's/^\#define FXRT_VERSION "\(.*\)"$$/\1/p' include/fxrt_version.h)

INSTALL_HEADERS := $(sort $(wildcard include/*.h))
INSTALL_PROFILES := $(sort $(wildcard include/fxrt/profiles/*.h))
INSTALL_FLASH := $(sort $(wildcard include/fxrt/flash/*.h))
INSTALL_LIBS := $(LIB_fixed) $(LIB_float) $(LIB_double) $(SCENES_fixed) $(SCENES_float) $(SCENES_double)
INSTALL_PROGRAMS := $(TOOL_fixed) $(TOOL_float) $(TOOL_double) $(NFF2C)
MAN_PAGE := $(B)/man/fxrt.1

# The pkg-config files: one for each number type, from mk/fxrt.pc.in (its name,
# also the library's; the number type; the value of FXRT_NUMBER; the maths
# library the float and double builds need), and one for the scenes.
PC_DIR = $(INSTALL_ROOT)/lib/pkgconfig
PC_FILES := fxrt.pc fxrt-float.pc fxrt-double.pc fxrt-scenes.pc
# the template's comment lines left out, the prefix and version filled in
PC_SUBST = sed -e '/^\#/d' -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|$(FXRT_VERSION_TEXT)|g'
PC_WRITE = $(PC_SUBST) -e 's|@NAME@|$(1)|g' -e 's|@TYPE@|$(2)|' -e 's|@NUMBER@|$(3)|' -e 's| @LIBM@|$(4)|' \
	mk/fxrt.pc.in >$(PC_DIR)/$(1).pc

$(MAN_PAGE): docs/CLI.md scripts/cli_man.py include/fxrt_version.h
	@mkdir -p $(@D)
	scripts/cli_man.py $(FXRT_VERSION_TEXT) docs/CLI.md >$@.tmp && mv $@.tmp $@

install: $(INSTALL_LIBS) $(INSTALL_PROGRAMS) $(MAN_PAGE)
	$(INSTALL) -d $(INSTALL_ROOT)/include/fxrt/profiles $(INSTALL_ROOT)/include/fxrt/flash $(PC_DIR) $(INSTALL_ROOT)/bin \
		$(INSTALL_ROOT)/share/man/man1
	$(INSTALL) -m 644 $(INSTALL_HEADERS) $(INSTALL_ROOT)/include
	$(INSTALL) -m 644 $(INSTALL_PROFILES) $(INSTALL_ROOT)/include/fxrt/profiles
	$(INSTALL) -m 644 $(INSTALL_FLASH) $(INSTALL_ROOT)/include/fxrt/flash
	$(INSTALL) -m 644 $(INSTALL_LIBS) $(INSTALL_ROOT)/lib
	$(INSTALL) -m 755 $(INSTALL_PROGRAMS) $(INSTALL_ROOT)/bin
	$(INSTALL) -m 644 $(MAN_PAGE) $(INSTALL_ROOT)/share/man/man1
	$(call PC_WRITE,fxrt,fixed,0,)
	$(call PC_WRITE,fxrt-float,float,1, -lm)
	$(call PC_WRITE,fxrt-double,double,2, -lm)
	$(PC_SUBST) mk/fxrt-scenes.pc.in >$(PC_DIR)/fxrt-scenes.pc
	chmod 644 $(addprefix $(PC_DIR)/,$(PC_FILES))

uninstall:
	rm -f $(addprefix $(INSTALL_ROOT)/include/,$(notdir $(INSTALL_HEADERS))) \
		$(addprefix $(INSTALL_ROOT)/include/fxrt/profiles/,$(notdir $(INSTALL_PROFILES))) \
		$(addprefix $(INSTALL_ROOT)/include/fxrt/flash/,$(notdir $(INSTALL_FLASH))) \
		$(addprefix $(INSTALL_ROOT)/lib/,$(notdir $(INSTALL_LIBS))) \
		$(addprefix $(PC_DIR)/,$(PC_FILES)) \
		$(addprefix $(INSTALL_ROOT)/bin/,$(notdir $(INSTALL_PROGRAMS))) \
		$(INSTALL_ROOT)/share/man/man1/fxrt.1

.PHONY: install uninstall
