# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# fxrt as an ESP-IDF component (the component manager's manifest); the build
# is CMakeLists.txt's ESP_PLATFORM branch (cmake/esp_idf.cmake).
version: "0.3.0"
description: "A fixed-point Whitted ray tracer in portable C99: no heap, no floating point"
license: "MIT"
files:
  exclude:
    - "bench/**/*"
    - "build/**/*"
    - "examples/**/*"
    - "fuzz/**/*"
    - "host_tests/**/*"
    - "ports/**/*"
    - "scripts/**/*"
    - "tests/**/*"
    - "tools/**/*"
