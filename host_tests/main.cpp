// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// main.cpp - runs every test, each with the random generator started from a seed
// of its own; when FXRT_ACCURACY_TABLE names a file, writes the accuracy table the
// fixed-point tests measured into it (docs/ACCURACY.md shows it).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "test_support.h"

namespace {
struct Row {
    std::string function, domain, max_error, where, goal;
    long samples;
    bool met;
};
std::vector<Row> &rows()
{
    static std::vector<Row> r;
    return r;
}
} // namespace

void record_accuracy(const std::string &function, const std::string &domain, long samples,
                     const std::string &max_error, const std::string &where,
                     const std::string &goal, bool met)
{
    rows().push_back({function, domain, max_error, where, goal, samples, met});
}

std::string ulps(long double e)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3Lf ulp", e);
    return buf;
}

// Starts rng() afresh for every test, from a hash (64-bit FNV-1a) of its full
// name "Suite.Name": a test draws the same inputs whichever tests ran before it,
// alone, filtered or in a shard.
class SeedPerTest : public ::testing::EmptyTestEventListener {
    void OnTestStart(const ::testing::TestInfo &test) override
    {
        const std::string name = std::string(test.test_suite_name()) + "." + test.name();
        uint64_t h = 14695981039346656037ull;
        for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
        rng().seed(h);
    }
};

static std::string table()
{
    std::ostringstream out;
    out << "| function | inputs | samples | max error | worst at | goal | met |\n"
        << "|---|---|---:|---:|---|---|---|\n";
    for (const Row &r : rows())
        out << "| " << r.function << " | " << r.domain << " | " << r.samples << " | "
            << r.max_error << " | " << r.where << " | " << r.goal << " | "
            << (r.met ? "yes" : "**no**") << " |\n";
    return out.str();
}

int main(int argc, char **argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    ::testing::UnitTest::GetInstance()->listeners().Append(new SeedPerTest);
    int status = RUN_ALL_TESTS();
    if (!rows().empty()) {
        std::cout << "\naccuracy of the fixed-point kernels [" FXRT_TEST_CONFIG "]"
                     " (1 ulp = 2^-16):\n" << table();
        if (const char *path = std::getenv("FXRT_ACCURACY_TABLE")) {
            std::ofstream file(path);
            file << table();
            if (!file) {
                std::cerr << "cannot write " << path << "\n";
                status = 1;
            }
        }
    }
    return status;
}
