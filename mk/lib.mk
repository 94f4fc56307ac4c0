# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# make lib CPU=cortex-m0 CONFIG=path/to/my_config.h: one libfxrt.a of the library
# (LIB_SRCS) for that CPU, a CPU of CROSS_CPUS (mk/cross.mk: its compiler, flags
# and optimisation) or host (CC at HOST_OPT), built with the user's configuration
# header: -DFXRT_CONFIG_FILE='"my_config.h"' and -I of the header's folder, which
# fxrt_options.h includes before its defaults.  The programs that include fxrt's
# headers need the same two flags, so that they and the library agree.  Into
# build/lib-CPU-NAME/ (NAME: the header's file name without .h); its path is the
# last line make prints.  The objects are compiled again when the header, its
# path or the CPU's flags change.
LIB_CPUS := host $(CROSS_CPUS)

ifneq ($(filter lib,$(MAKECMDGOALS)),)
ifneq ($(words $(CPU)),1)
$(error make lib: say which CPU: CPU=one of $(LIB_CPUS) (make lib CPU=cortex-m0 CONFIG=my_config.h))
endif
ifeq ($(filter $(CPU),$(LIB_CPUS)),)
$(error make lib: CPU=$(CPU) is not a CPU of this build; one of $(LIB_CPUS))
endif
ifeq ($(strip $(CONFIG)),)
$(error make lib: say which configuration header: CONFIG=path/to/my_config.h)
endif
ifeq ($(wildcard $(CONFIG)),)
$(error make lib: CONFIG=$(CONFIG): no such file)
endif
ifneq ($(wildcard $(CONFIG)/.),)
$(error make lib: CONFIG=$(CONFIG) is a folder, not a header)
endif

USER_LIB_DIR := $(B)/lib-$(CPU)-$(basename $(notdir $(CONFIG)))
USER_LIB := $(USER_LIB_DIR)/libfxrt.a
USER_LIB_CC := $(if $(filter host,$(CPU)),$(CC),$(CROSS_CC_$(CPU)))
# the cross compiler's own archiver (arm-none-eabi-ar ...): its symbol index
# knows the target's object format
USER_LIB_AR := $(if $(filter host,$(CPU)),$(AR),$(patsubst %gcc,%ar,$(CROSS_CC_$(CPU))))
USER_LIB_FLAGS := $(WARNINGS) $(if $(filter host,$(CPU)),$(HOST_OPT),$(CROSS_OPT_$(CPU)) $(CROSS_FLAGS_$(CPU))) \
	-DFXRT_CONFIG_FILE='"$(notdir $(CONFIG))"' -Iinclude -Isrc -I$(dir $(abspath $(CONFIG)))
# The compiler, its flags and the header's full path, rewritten only when they change.
USER_LIB_STAMP := $(USER_LIB_DIR)/flags
USER_LIB_SAYS := $(USER_LIB_CC) $(USER_LIB_FLAGS) $(abspath $(CONFIG))
$(USER_LIB_STAMP): FORCE
	@mkdir -p $(@D)
	@echo '$(subst ','\'',$(USER_LIB_SAYS))' >$@.new
	@if cmp -s $@.new $@; then rm $@.new; else mv $@.new $@; fi

$(USER_LIB_DIR)/%.o: %.c $(CONFIG) $(USER_LIB_STAMP)
	@mkdir -p $(@D)
	$(USER_LIB_CC) $(USER_LIB_FLAGS) $(DEPFLAGS) -c $< -o $@
$(USER_LIB): $(LIB_SRCS:%.c=$(USER_LIB_DIR)/%.o)
	@rm -f $@
	$(USER_LIB_AR) rcs $@ $^
lib: $(USER_LIB)
	@echo $(USER_LIB)
FORCE:
endif

.PHONY: lib
