# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# Strict warnings, on every target and every compiler, as errors.
WARNINGS := -std=c99 -pedantic -Wall -Wextra -Werror -Wconversion -Wshadow -Wundef \
	-Wstrict-prototypes -Wmissing-prototypes -Wdouble-promotion -Wcast-qual
CXX_WARNINGS := -std=c++17 -Wall -Wextra -Werror -Wshadow -Wundef
