// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 the fxrt authors
// image_tests.cpp - the fxrt programs (fixed, float, double builds) as a user runs
// them, their images read back with OpenImageIO: the fixed build against the
// double build, the 1987 card scene against its own rules, golden pixel hashes,
// P3 against P6, threads and row bands, and the command line's errors.
//
// FXRT_BIN_DIR names the folder of the programs (default: build).
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <dirent.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace OIIO_NS = OIIO;

namespace {

std::string bin_dir()
{
    const char *d = std::getenv("FXRT_BIN_DIR");
    return d ? d : "build";
}

std::string temp_dir()
{
    static std::string dir = [] {
        char pattern[] = "/tmp/fxrt-image-tests-XXXXXX";
        const char *d = mkdtemp(pattern);
        return std::string(d ? d : "/tmp");
    }();
    return dir;
}

struct Outcome {
    int status;
    std::string err;
};

// Runs a program with arguments (through the shell), capturing standard error.
Outcome run(const std::string &program, const std::string &args)
{
    std::string errfile = temp_dir() + "/stderr.txt";
    std::string cmd = bin_dir() + "/" + program + " " + args + " 2>" + errfile;
    int rc = std::system(cmd.c_str());
    Outcome r{WIFEXITED(rc) ? WEXITSTATUS(rc) : 128, ""};
    std::ifstream f(errfile);
    std::stringstream s;
    s << f.rdbuf();
    r.err = s.str();
    return r;
}

// Renders to a file and returns its path; fails the test if the program fails.
// Every render gets a file name of its own: OpenImageIO caches images by name,
// and a file rewritten with another size under the same name reads past its end.
std::string render(const std::string &program, const std::string &args, const std::string &name)
{
    static int serial = 0;
    std::string path = temp_dir() + "/" + std::to_string(serial++) + "-" + name;
    Outcome r = run(program, args + " -o " + path);
    EXPECT_EQ(r.status, 0) << program << " " << args << ": " << r.err;
    return path;
}

// Reads an image eagerly: a truncated file must fail here, not read as black.
OIIO_NS::ImageBuf load(const std::string &path)
{
    OIIO_NS::ImageBuf buf(path);
    bool ok = buf.read(0, 0, true, OIIO_NS::TypeDesc::UINT8);
    EXPECT_TRUE(ok) << path << ": " << buf.geterror();
    return buf;
}

std::vector<uint8_t> pixels(const OIIO_NS::ImageBuf &b)
{
    const OIIO_NS::ImageSpec &s = b.spec();
    std::vector<uint8_t> p((size_t)s.width * s.height * s.nchannels);
    b.get_pixels(b.roi(), OIIO_NS::TypeDesc::UINT8, p.data());
    return p;
}

int max_level_difference(const std::vector<uint8_t> &a, const std::vector<uint8_t> &b)
{
    int worst = a.size() == b.size() ? 0 : 256;
    for (size_t i = 0; i < a.size() && i < b.size(); i++) worst = std::max(worst, std::abs(a[i] - b[i]));
    return worst;
}

double psnr(const std::string &a, const std::string &b)
{
    OIIO_NS::ImageBuf A = load(a), B = load(b);
    auto result = OIIO_NS::ImageBufAlgo::compare(A, B, 1.0f, 1.0f);
    return result.PSNR;
}

uint64_t fnv1a(const std::vector<uint8_t> &bytes)
{
    uint64_t h = 0xCBF29CE484222325ull;
    for (uint8_t b : bytes) h = (h ^ b) * 0x100000001B3ull;
    return h;
}

bool exists(const std::string &path)
{
    struct stat st;
    return stat(path.c_str(), &st) == 0;
}

std::string read_whole(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

// ---- a straightforward double-precision implementation of the 1987 card rules ----

struct V {
    double x, y, z;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator*(double s, V a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V unit(V a) { return (1 / std::sqrt(dot(a, a))) * a; }
V mul(V a, V b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }

struct CardSphere {
    V center, color;
    double radius, kd, ks, kt, kl, ir;
};
const CardSphere card_spheres[] = {
    {{0, 6, 0.5}, {1, 1, 1}, 0.9, 0.05, 0.2, 0.85, 0, 1.7},
    {{-1, 8, -0.5}, {1, 0.5, 0.2}, 1, 0.7, 0.3, 0, 0.05, 1.2},
    {{1, 8, -0.5}, {0.1, 0.8, 0.8}, 1, 0.3, 0.7, 0, 0, 1.2},
    {{3, -6, 15}, {1, 0.8, 1}, 7, 0, 0, 0, 0.6, 1.5},
    {{-3, -3, 12}, {0.8, 1, 1}, 5, 0, 0, 0, 0.5, 1.5},
};

// the nearest sphere with t >= 1e-7, or -1: the smaller root when it is beyond
// 1e-7, else the larger (a ray from a sphere's surface or inside it); a ray
// that only touches a sphere misses it
int card_hit(V p, V d, double *t)
{
    int best = -1;
    *t = 1e30;
    for (int i = 0; i < 5; i++) {
        V l = card_spheres[i].center - p;
        double b = dot(l, d), disc = b * b - dot(l, l) + card_spheres[i].radius * card_spheres[i].radius;
        if (disc <= 0) continue;
        double s = std::sqrt(disc), u = b - s > 1e-7 ? b - s : b + s;
        if (u >= 1e-7 && u < *t) {
            *t = u;
            best = i;
        }
    }
    return best;
}

// The 1987 program's trace: its normal at a hit points into the sphere, so
// d = -D.N is negative when the ray enters; it then turns the normal to face
// the ray and refracts with eta = 1 / ir (and with eta = ir when the ray
// leaves): an index of refraction of ir.  `level` rays are left, the eye ray
// counting as the first.
V card_trace(int level, V p, V d)
{
    const V ambient = {0.02, 0.02, 0.02};
    double t;
    if (level == 0) return {0, 0, 0};
    int i = card_hit(p, d, &t);
    if (i < 0) return ambient;
    const CardSphere &s = card_spheres[i];
    p = p + t * d;
    V n = unit(s.center - p);
    double e = -dot(d, n), eta = s.ir;
    if (e < 0) {
        n = -1 * n;
        eta = 1 / eta;
        e = -e;
    }
    V c = ambient;
    for (int l = 0; l < 5; l++) {
        const CardSphere &ls = card_spheres[l];
        V u = unit(ls.center - p);
        double k = ls.kl * dot(n, u), tt;
        if (k > 0 && card_hit(p, u, &tt) == l) c = c + k * ls.color;
    }
    c = mul(c, s.color);
    double k = 1 - eta * eta * (1 - e * e);
    V transmitted = {0, 0, 0};
    if (k > 0) transmitted = card_trace(level - 1, p, eta * d + (eta * e - std::sqrt(k)) * n);
    V reflected = card_trace(level - 1, p, d + 2 * e * n);
    return s.kd * c + s.kl * s.color + s.ks * reflected + s.kt * transmitted;
}

std::vector<uint8_t> card_reference()
{
    std::vector<uint8_t> out;
    double focal = 16 / std::tan(12.5 * M_PI / 180);
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++) {
            V c = card_trace(3, {0, 0, 0}, unit({x - 16.0, focal, 16.0 - y}));
            for (double v : {c.x, c.y, c.z})
                out.push_back((uint8_t)std::lround(255 * std::min(1.0, std::max(0.0, v))));
        }
    return out;
}

} // namespace

// The pixels of two RGB images (of one size) with a channel more than `levels` apart.
int pixels_over(const std::vector<uint8_t> &a, const std::vector<uint8_t> &b, int levels)
{
    int n = 0;
    for (size_t i = 0; i + 2 < a.size() && i + 2 < b.size(); i += 3) {
        bool over = false;
        for (size_t c = i; c < i + 3; c++) over = over || std::abs(a[c] - b[c]) > levels;
        n += over;
    }
    return n;
}

TEST(Card, MatchesThe1987RulesAndTheDoubleBuild)
{
    std::vector<uint8_t> fixed = pixels(load(render("fxrt", "--builtin card", "card-fixed.ppm")));
    std::vector<uint8_t> dbl = pixels(load(render("fxrt-double", "--builtin card", "card-double.ppm")));
    std::vector<uint8_t> reference = card_reference();
    ASSERT_EQ(fixed.size(), 32u * 32u * 3u);
    ASSERT_EQ(dbl.size(), fixed.size());
    int vs_reference = max_level_difference(fixed, reference);
    int vs_double = max_level_difference(fixed, dbl);
    int double_vs_reference = max_level_difference(dbl, reference);
    std::printf("card: fixed vs 1987 rules in double: %d levels (%d pixels over 1); fixed vs double build:"
                " %d levels; double build vs rules: %d levels (%d pixels over 1)\n",
                vs_reference, pixels_over(fixed, reference, 1), vs_double, double_vs_reference,
                pixels_over(dbl, reference, 1));
    EXPECT_LE(vs_reference, 1);
    EXPECT_LE(double_vs_reference, 1);
    EXPECT_LE(vs_double, 1);
}

TEST(FixedAgainstDouble, BuiltinScenesAt320x240)
{
    for (const char *scene : {"whitted", "gallery"}) {
        std::string args = std::string("--builtin ") + scene + " --size 320x240";
        double p = psnr(render("fxrt", args, std::string(scene) + "-fixed.ppm"),
                        render("fxrt-double", args, std::string(scene) + "-double.ppm"));
        std::printf("%s 320x240: fixed vs double PSNR %.2f dB\n", scene, p);
        EXPECT_GE(p, 45.0) << scene;
    }
}

TEST(FixedAgainstDouble, DistributionScenesAt320x240)
{
    // soft shadows, gloss and depth of field (soft, 4 x 4 rays per pixel) and
    // dispersion (prism, 2 x 2), the same random numbers in both builds: the
    // issue's goal is 40 dB; the limits are what was measured, less 2 dB
    struct Case {
        const char *scene;
        double min_psnr;
    } cases[] = {{"soft", 61}, {"prism", 45}};
    for (const Case &c : cases) {
        std::string args = std::string("--builtin ") + c.scene + " --size 320x240 --threads 2";
        double p = psnr(render("fxrt", args, std::string(c.scene) + "-fixed.ppm"),
                        render("fxrt-double", args, std::string(c.scene) + "-double.ppm"));
        std::printf("%s 320x240: fixed vs double PSNR %.2f dB\n", c.scene, p);
        EXPECT_GE(p, c.min_psnr) << c.scene;
    }
}

TEST(FixedAgainstDouble, EveryCameraAndSampling)
{
    // every built-in scene through every camera and sampling mode at 320x240;
    // the lower limits are what was measured, rounded down by a dB or so.  Two
    // threads (the same bytes as one): this is the longest image test, and it
    // runs again on the sanitized programs
    struct Case {
        const char *args;
        double min_psnr[2]; // whitted, gallery
    } cases[] = {
        {"--camera ortho", {47, 47}},      {"--camera fisheye", {49, 46}},
        {"--camera dome", {51, 49}},       {"--camera panorama", {49, 47}},
        {"--camera cylinder", {57, 44}},   {"--sampling corners", {52, 51}},
        {"--sampling grid:3", {53, 56}},   {"--sampling adaptive", {56, 53}},
        {"--gamma", {45, 46}},
    };
    const char *scenes[2] = {"whitted", "gallery"};
    for (const Case &c : cases)
        for (int k = 0; k < 2; k++) {
            std::string args = std::string("--builtin ") + scenes[k] + " --size 320x240 --threads 2 " + c.args;
            std::string name = std::to_string(&c - cases) + scenes[k];
            double p = psnr(render("fxrt", args, "cam-fixed-" + name + ".ppm"),
                            render("fxrt-double", args, "cam-double-" + name + ".ppm"));
            std::printf("%-8s 320x240 %-22s fixed vs double PSNR %.2f dB\n", scenes[k], c.args, p);
            EXPECT_GE(p, c.min_psnr[k]) << scenes[k] << " " << c.args;
        }
}

TEST(Golden, PixelHashesOfTheFixedBuild)
{
    // scene/camera/sampling -> FNV-1a of the pixels; a change of output shows in
    // git diff and is confirmed on purpose (the failure prints the new file)
    const std::map<std::string, uint64_t> golden = {
#include "golden_images.inc"
    };
    const char *cases[] = {
        "--builtin card",
        "--builtin whitted --size 160x120",
        "--builtin gallery --size 160x120",
        "--builtin whitted --size 96x72 --sampling corners",
        "--builtin whitted --size 96x72 --sampling grid:2",
        "--builtin whitted --size 96x72 --sampling adaptive",
        "--builtin gallery --size 96x72 --camera ortho",
        "--builtin gallery --size 96x72 --camera fisheye",
        "--builtin gallery --size 96x96 --camera dome",
        "--builtin gallery --size 128x64 --camera panorama",
        "--builtin gallery --size 128x64 --camera cylinder",
        "--builtin whitted --size 96x72 --gamma",
        "--builtin soft --size 80x60",
        "--builtin prism --size 80x60",
        "--builtin tiny",
    };
    std::string now;
    std::map<std::string, uint64_t> measured;
    for (const char *args : cases) {
        uint64_t h = fnv1a(pixels(load(render("fxrt", args, "golden.ppm"))));
        measured[args] = h;
        char line[160];
        std::snprintf(line, sizeof line, "    {\"%s\", UINT64_C(0x%016" PRIX64 ")},\n", args, h);
        now += line;
    }
    for (auto &m : measured) {
        auto it = golden.find(m.first);
        EXPECT_TRUE(it != golden.end() && it->second == m.second)
            << m.first << ": the image changed; if that is intended, "
            << "host_tests/golden_images.inc becomes:\n" << now;
    }
}

TEST(Output, P3AndP6ReadTheSame)
{
    std::string args = "--builtin gallery --size 64x48";
    std::vector<uint8_t> p6 = pixels(load(render("fxrt", args + " --format p6", "f6.ppm")));
    std::vector<uint8_t> p3 = pixels(load(render("fxrt", args + " --format p3", "f3.ppm")));
    EXPECT_EQ(p6.size(), 64u * 48u * 3u);
    EXPECT_EQ(p6, p3);
    // P3 lines stay within 70 characters
    std::ifstream f(render("fxrt", args + " --format p3", "f3-lines.ppm"));
    std::string line;
    while (std::getline(f, line)) ASSERT_LE(line.size(), 70u);
}

TEST(Output, ThreadsAndRowBandsGiveTheSameBytes)
{
    std::string args = "--builtin whitted --size 120x90 --sampling corners";
    std::vector<uint8_t> one = pixels(load(render("fxrt", args, "t1.ppm")));
    std::vector<uint8_t> three = pixels(load(render("fxrt", args + " --threads 3", "t3.ppm")));
    EXPECT_EQ(one, three);
    std::vector<uint8_t> band = pixels(load(render("fxrt", args + " --rows 30:61", "band.ppm")));
    ASSERT_EQ(band.size(), 31u * 120u * 3u);
    EXPECT_TRUE(std::equal(band.begin(), band.end(), one.begin() + 30 * 120 * 3));
}

TEST(CommandLine, ErrorsAndExitStatus)
{
    Outcome help = run("fxrt", "--help > /dev/null");
    EXPECT_EQ(help.status, 0);
    EXPECT_EQ(run("fxrt", "--version > /dev/null").status, 0);
    for (const char *bad : {"--bogus", "--size 0x5", "--size 12", "--size 16385x1", "--size 1x16385",
                            "--rows 0:16385", "--depth 99", "--builtin nothing",
                            "--sampling sideways", "--camera eye", "--format p4", "--rows 5:2",
                            "--threads 0", "--fov", "a.nff b.nff", "--spd", "--builtin card x.nff",
                            "--lighting dim x.nff"}) {
        Outcome r = run("fxrt", std::string(bad) + " -o " + temp_dir() + "/never.ppm");
        EXPECT_EQ(r.status, 2) << bad;
        EXPECT_NE(r.err.find("fxrt: "), std::string::npos) << bad << ": " << r.err;
        EXPECT_FALSE(exists(temp_dir() + "/never.ppm")) << bad;
    }
    // input without end: refused at 256 MiB, not read until the memory is full
    Outcome endless = run("fxrt", "/dev/zero -o " + temp_dir() + "/never.ppm");
    EXPECT_EQ(endless.status, 1);
    EXPECT_NE(endless.err.find("256 MiB or more"), std::string::npos) << endless.err;
    EXPECT_FALSE(exists(temp_dir() + "/never.ppm"));
    // a file that cannot be written: status 1, a message, and nothing left behind
    Outcome r = run("fxrt", "--size 16x12 -o /nonexistent-dir/out.ppm");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("cannot"), std::string::npos) << r.err;
    if (exists("/dev/full")) {
        Outcome full = run("fxrt", "--size 64x48 -o - > /dev/full");
        EXPECT_EQ(full.status, 1) << full.err;
        full = run("fxrt", "--size 64x48 -o /dev/full");
        EXPECT_EQ(full.status, 1) << full.err;
        EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
    }
    // a reader that goes away: a message and status 1, not death by SIGPIPE
    // (two threads for the large image: the same bytes, half the wait)
    std::string status_file = temp_dir() + "/pipe-status.txt", err_file = temp_dir() + "/pipe-err.txt";
    std::string cmd = "( " + bin_dir() + "/fxrt --size 1000x1000 --threads 2 -o - 2>" + err_file + "; echo $? >" +
                      status_file + " ) | head -c 100 > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream st(status_file), er(err_file);
    int piped = -1;
    st >> piped;
    std::stringstream piped_err;
    piped_err << er.rdbuf();
    EXPECT_EQ(piped, 1) << piped_err.str();
    EXPECT_NE(piped_err.str().find("Broken pipe"), std::string::npos) << piped_err.str();
}

// A write that fails half-way (here at a file size limit, as a full disk or a
// quota would): status 1 and a message, the earlier file of that name intact,
// and no temporary file left beside it.
TEST(Output, FailedWriteLeavesTheOldFileAndNoTemporary)
{
    std::string dir = temp_dir() + "/limited";
    ASSERT_EQ(mkdir(dir.c_str(), 0755), 0);
    std::string path = dir + "/out.ppm";
    Outcome first = run("fxrt", "--size 16x12 -o " + path);
    ASSERT_EQ(first.status, 0) << first.err;
    std::vector<uint8_t> before = pixels(load(path));
    std::string err_file = temp_dir() + "/limited-err.txt", status_file = temp_dir() + "/limited-status.txt";
    std::string cmd = "( ulimit -f 8; " + bin_dir() + "/fxrt --size 400x300 -o " + path + " 2>" + err_file +
                      "; echo $? >" + status_file + " )";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream st(status_file), er(err_file);
    int status = -1;
    st >> status;
    std::stringstream err;
    err << er.rdbuf();
    EXPECT_EQ(status, 1) << err.str();
    EXPECT_NE(err.str().find("File too large"), std::string::npos) << err.str();
    EXPECT_EQ(pixels(load(path)), before) << "the old file is replaced only by a complete one";
    DIR *d = opendir(dir.c_str());
    ASSERT_NE(d, nullptr);
    std::vector<std::string> names;
    while (dirent *e = readdir(d))
        if (e->d_name[0] != '.') names.push_back(e->d_name);
    closedir(d);
    EXPECT_EQ(names, std::vector<std::string>{"out.ppm"});
}

namespace {
// The names in a folder, without "." and "..", sorted.
std::vector<std::string> names_in(const std::string &dir)
{
    std::vector<std::string> names;
    if (DIR *d = opendir(dir.c_str())) {
        while (dirent *e = readdir(d))
            if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") names.push_back(e->d_name);
        closedir(d);
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::string link_text(const std::string &path)
{
    char text[4096];
    ssize_t n = readlink(path.c_str(), text, sizeof text);
    return n < 0 ? std::string() : std::string(text, (size_t)n);
}

bool is_link(const std::string &path)
{
    struct stat st;
    return lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
}

void write_text(const std::string &path, const std::string &text)
{
    std::ofstream f(path, std::ios::binary);
    f << text;
}
} // namespace

// -o naming a symbolic link keeps the link and writes the file it leads to:
// a relative link (from the link's folder, not the working one), a chain of
// links, an absolute one; a dangling link gets its target created; a loop of
// links is an error.  The target keeps its mode; no temporary file is left.
TEST(Output, SymbolicLinksStayLinksAndTheirTargetIsWritten)
{
    std::string dir = temp_dir() + "/links", sub = dir + "/sub";
    ASSERT_EQ(mkdir(dir.c_str(), 0755), 0);
    ASSERT_EQ(mkdir(sub.c_str(), 0755), 0);
    struct Case {
        std::string link, text, target; // the link, what it says, the file it leads to
    };
    const std::vector<Case> cases = {{dir + "/relative.ppm", "sub/a.ppm", sub + "/a.ppm"},
                                     {dir + "/chain.ppm", "relative2.ppm", sub + "/b.ppm"},
                                     {dir + "/absolute.ppm", sub + "/c.ppm", sub + "/c.ppm"},
                                     {dir + "/dangling.ppm", "sub/new.ppm", sub + "/new.ppm"}};
    ASSERT_EQ(symlink("sub/b.ppm", (dir + "/relative2.ppm").c_str()), 0);
    for (const Case &c : cases) {
        if (c.target != sub + "/new.ppm") {
            write_text(c.target, "old\n");
            ASSERT_EQ(chmod(c.target.c_str(), 0640), 0);
        }
        ASSERT_EQ(symlink(c.text.c_str(), c.link.c_str()), 0) << c.link;
    }
    for (const Case &c : cases) {
        Outcome r = run("fxrt", "--builtin gallery --size 16x12 -o " + c.link);
        ASSERT_EQ(r.status, 0) << c.link << ": " << r.err;
        EXPECT_TRUE(is_link(c.link)) << c.link << ": replaced by a file";
        EXPECT_EQ(link_text(c.link), c.text) << c.link;
        EXPECT_EQ(pixels(load(c.target)).size(), 16u * 12u * 3u) << c.target;
        struct stat st;
        ASSERT_EQ(stat(c.target.c_str(), &st), 0);
        if (c.target != sub + "/new.ppm") {
            EXPECT_EQ(st.st_mode & 0777, 0640u) << c.target;
        }
    }
    EXPECT_TRUE(is_link(dir + "/relative2.ppm"));
    EXPECT_EQ(names_in(sub), (std::vector<std::string>{"a.ppm", "b.ppm", "c.ppm", "new.ppm"}));
    EXPECT_EQ(names_in(dir), (std::vector<std::string>{"absolute.ppm", "chain.ppm", "dangling.ppm", "relative.ppm",
                                                       "relative2.ppm", "sub"}));
    // nff2c's C file the same way
    write_text(sub + "/scene.c", "old\n");
    ASSERT_EQ(symlink("sub/scene.c", (dir + "/scene.c").c_str()), 0);
    std::string nff = dir + "/one.nff";
    write_text(nff, "s 0 0 0 1\n");
    Outcome c = run("nff2c", nff + " -o " + dir + "/scene.c");
    ASSERT_EQ(c.status, 0) << c.err;
    EXPECT_EQ(link_text(dir + "/scene.c"), "sub/scene.c");
    std::ifstream written(sub + "/scene.c");
    std::string first;
    std::getline(written, first);
    EXPECT_EQ(first.rfind("/* one.c - the NFF scene one.nff", 0), 0u) << first;
    // a loop of links leads to no file: an error, and nothing created
    ASSERT_EQ(symlink("loop.ppm", (dir + "/loop.ppm").c_str()), 0);
    std::vector<std::string> before = names_in(dir);
    Outcome loop = run("fxrt", "--size 16x12 -o " + dir + "/loop.ppm");
    EXPECT_EQ(loop.status, 1);
    EXPECT_NE(loop.err.find("fxrt: cannot write " + dir + "/loop.ppm: "), std::string::npos) << loop.err;
    EXPECT_EQ(names_in(dir), before);
    // a dangling link into a folder that is not there: the message names both
    ASSERT_EQ(symlink("nowhere/x.ppm", (dir + "/nowhere.ppm").c_str()), 0);
    Outcome nowhere = run("fxrt", "--size 16x12 -o " + dir + "/nowhere.ppm");
    EXPECT_EQ(nowhere.status, 1);
    EXPECT_NE(nowhere.err.find("cannot create " + dir + "/nowhere.ppm (the file its link leads to, " + dir +
                               "/nowhere/x.ppm): No such file or directory"),
              std::string::npos)
        << nowhere.err;
}

// An output that would replace the scene file, by its name, another path, a
// symbolic or a hard link, is refused with exit 2 before anything is read or
// written, by fxrt (-o, --ray-tree-svg, --ray-tree-obj) and by nff2c; the file
// stays as it was.
TEST(CommandLine, OutputNamingTheSceneFileIsRefused)
{
    std::string dir = temp_dir() + "/same";
    ASSERT_EQ(mkdir(dir.c_str(), 0755), 0);
    std::string scene = dir + "/scene.nff";
    const std::string text = "v\nfrom 0 -5 1\nat 0 0 0\nup 0 0 1\nangle 40\nresolution 8 6\nl 3 -4 5\ns 0 0 0 1\n";
    write_text(scene, text);
    ASSERT_EQ(symlink("scene.nff", (dir + "/symbolic.nff").c_str()), 0);
    ASSERT_EQ(link(scene.c_str(), (dir + "/hard.nff").c_str()), 0);
    for (const std::string &input : {scene, dir + "/symbolic.nff"})
        for (const std::string &output : {scene, dir + "/./scene.nff", dir + "/symbolic.nff", dir + "/hard.nff"}) {
            std::vector<std::pair<std::string, std::string>> runs = {
                {"fxrt", input + " -o " + output},
                {"fxrt", input + " -o " + dir + "/image.ppm --ray-tree 1,1 --ray-tree-svg " + output},
                {"fxrt", input + " -o " + dir + "/image.ppm --ray-tree 1,1 --ray-tree-obj " + output},
                {"nff2c", input + " -o " + output}};
            for (const auto &p : runs) {
                Outcome r = run(p.first, p.second);
                EXPECT_EQ(r.status, 2) << p.first << " " << p.second << ": " << r.err;
                EXPECT_NE(r.err.find(output + " is the scene file " + input + ": it would be overwritten"),
                          std::string::npos)
                    << p.first << " " << p.second << ": " << r.err;
                EXPECT_EQ(read_whole(scene), text) << p.first << " " << p.second;
                EXPECT_TRUE(is_link(dir + "/symbolic.nff"));
                EXPECT_EQ(names_in(dir), (std::vector<std::string>{"hard.nff", "scene.nff", "symbolic.nff"}))
                    << p.first << " " << p.second;
            }
        }
}

TEST(CommandLine, StatsCountRaysByKind)
{
    Outcome r = run("fxrt", "--builtin whitted --size 40x30 --stats -o " + temp_dir() + "/s.ppm");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char *name : {"primary_rays: 1200", "primary_hits: ", "shadow_rays: ", "shadow_hits: ",
                             "reflected_rays: ", "refracted_rays: ", "secondary_hits: ", "seconds: "})
        EXPECT_NE(r.err.find(name), std::string::npos) << name << " in\n" << r.err;
}

// ---- NFF files: the SPD scenes (FXRT_SPD_DIR, default ../shared/spd) and the
// project's own ----

namespace {
std::string spd_dir()
{
    const char *d = std::getenv("FXRT_SPD_DIR");
    return d ? d : "../shared/spd";
}
bool have_spd() { return exists(spd_dir() + "/balls_1.nff"); }
} // namespace

TEST(Spd, SizeOneFilesFixedAgainstDouble)
{
    if (!have_spd()) GTEST_SKIP() << "the SPD files are not in " << spd_dir() << " (set FXRT_SPD_DIR)";
    // the lower limits are what was measured at 256x256 (docs/NFF.md), rounded down
    // by about a dB; the goal is 40 dB, which teapot_1's coarse patches just meet
    const std::map<std::string, double> min_psnr = {
        {"balls", 55}, {"gears", 51.5}, {"mount", 50.5}, {"rings", 48},
        {"teapot", 40}, {"tetra", 82}, {"tree", 61.5}};
    for (const auto &m : min_psnr) {
        std::string args = spd_dir() + "/" + m.first + "_1.nff --size 256x256 --threads 2";
        std::string fixed = render("fxrt", args, m.first + "-spd-fixed.ppm");
        std::string flt = render("fxrt-float", args, m.first + "-spd-float.ppm");
        std::string dbl = render("fxrt-double", args, m.first + "-spd-double.ppm");
        ASSERT_EQ(pixels(load(fixed)).size(), 256u * 256u * 3u) << m.first;
        double p = psnr(fixed, dbl), pf = psnr(flt, dbl);
        std::printf("%-7s 256x256: fixed vs double PSNR %.2f dB, float vs double %.2f dB\n", m.first.c_str(), p, pf);
        EXPECT_GE(p, m.second) << m.first;
        EXPECT_GE(pf, 40.5) << m.first;
    }
}

TEST(Spd, LargeFilesLoadAndRender)
{
    // a full render of the large files waits for the acceleration structure:
    // here each loads and renders 4x4 pixels in every number type
    if (!have_spd()) GTEST_SKIP() << "the SPD files are not in " << spd_dir() << " (set FXRT_SPD_DIR)";
    for (const char *name : {"balls_2", "balls_3", "balls_4", "gears_4", "mount_6", "rings_7", "teapot_6",
                             "tetra_6", "tree_11"})
        for (const char *program : {"fxrt", "fxrt-float", "fxrt-double"}) {
            std::string out = render(program, spd_dir() + "/" + name + ".nff --size 4x4",
                                     std::string(name) + "-" + program + ".ppm");
            EXPECT_EQ(pixels(load(out)).size(), 4u * 4u * 3u) << name << " " << program;
        }
}

TEST(NffScenes, OwnScenesFixedAgainstDouble)
{
    for (const char *name : {"whitted", "gallery"}) {
        std::string args = std::string("scenes/") + name + ".nff --size 160x120 --threads 2";
        double p = psnr(render("fxrt", args, std::string(name) + "-nff-fixed.ppm"),
                        render("fxrt-double", args, std::string(name) + "-nff-double.ppm"));
        std::printf("scenes/%s.nff 160x120: fixed vs double PSNR %.2f dB\n", name, p);
        EXPECT_GE(p, 45.0) << name;
    }
}

// The extremes a scene file can hold (host_tests/stress.nff: a sphere of radius
// 5000 beside spheres of 0.002, a Phong exponent of 30000, glass in glass with
// total internal reflection, a polygon edge-on, a cone almost a cylinder, five
// levels deep): the fixed build's image stays close to the double build's, with
// no garbage - hardly any channel more than 32 levels off.
TEST(NffScenes, StressSceneStaysSane)
{
    const std::string args = "host_tests/stress.nff --depth 5";
    std::vector<uint8_t> dbl = pixels(load(render("fxrt-double", args, "stress-double.ppm")));
    for (const char *program : {"fxrt", "fxrt-float"}) {
        std::string out = render(program, args, std::string("stress-") + program + ".ppm");
        std::vector<uint8_t> p = pixels(load(out));
        ASSERT_EQ(p.size(), dbl.size()) << program;
        size_t far_off = 0;
        for (size_t i = 0; i < p.size(); i++) far_off += std::abs(p[i] - dbl[i]) > 32;
        double db = psnr(out, render("fxrt-double", args, std::string("stress-double-") + program + ".ppm"));
        std::printf("host_tests/stress.nff 160x120: %s vs double PSNR %.2f dB, %zu of %zu channels > 32 levels off\n",
                    program, db, far_off, p.size());
        EXPECT_GE(db, std::string(program) == "fxrt" ? 38.0 : 55.0) << program;
        EXPECT_LE(far_off, p.size() / 200) << program << ": more than 0.5% of the channels far off";
    }
}

// Flared cones (host_tests/flared_cones.nff: radius changing faster than height,
// from slope 2 to -10000, seen from both sides and, with --spd, from the front
// only), and the plain scene of the fixed build's old defect: a funnel from
// radius 1 to 500 (and to 16000) over a length of 1, which it left out of the
// image (21 and 18 dB against the double build).
TEST(NffScenes, FlaredConesFixedAgainstDouble)
{
    struct Case {
        std::string args, name;
        double min_psnr;
    };
    std::vector<Case> cases = {{"host_tests/flared_cones.nff", "flared", 58.0},
                               {"host_tests/flared_cones.nff --spd --size 320x240", "flared-spd", 65.5}};
    for (const char *apex : {"500", "16000"}) {
        std::string path = temp_dir() + "/funnel-" + apex + ".nff";
        std::ofstream f(path);
        f << "v\nfrom 0 0 -10\nat 0 0 0\nup 0 1 0\nangle 45\nhither 0.01\nresolution 320 240\n"
             "b 0.2 0.3 0.5\nl 5 5 -5\nf 0.8 0.3 0.2 0.7 0.2 10 0 1\ns 1 1 0 0.5\n"
             "f 0.3 0.8 0.3 0.7 0.2 10 0 1\nc 0 -3 0 1 0 -2 0 "
          << apex << "\n";
        cases.push_back({path, std::string("funnel-") + apex, std::string(apex) == "500" ? 77.0 : 59.0});
    }
    for (const Case &c : cases) {
        double p = psnr(render("fxrt", c.args, c.name + "-fixed.ppm"), render("fxrt-double", c.args, c.name + "-double.ppm"));
        std::printf("%s: fixed vs double PSNR %.2f dB\n", c.args.c_str(), p);
        EXPECT_GE(p, c.min_psnr) << c.args;
    }
}

TEST(CommandLine, NffFilesAndErrors)
{
    // the file's resolution is the default size; the output is named after it
    std::string nff = temp_dir() + "/small.nff";
    {
        std::ofstream f(nff);
        f << "v\nfrom 0 -5 1\nat 0 0 0\nup 0 0 1\nangle 40\nresolution 24 16\nb 0.1 0.2 0.3\n"
             "l 3 -4 5\nf 1 0.5 0.2 0.8 0.2 20 0 1\ns 0 0 0 1\n";
    }
    std::string out = render("fxrt", nff, "small.ppm");
    OIIO_NS::ImageBuf image = load(out);
    EXPECT_EQ(image.spec().width, 24);
    EXPECT_EQ(image.spec().height, 16);
    Outcome stats = run("fxrt", nff + " --spd --size 8x8 --stats -o " + temp_dir() + "/spd.ppm");
    EXPECT_EQ(stats.status, 0) << stats.err;
    for (const char *name : {"primary_rays: 81", "nff_scale_log2: ", "setup_seconds: ", "trace_seconds: ",
                             "sphere_tests: "})
        EXPECT_NE(stats.err.find(name), std::string::npos) << name << " in\n" << stats.err;
    // a bad file: status 1, FILE:LINE:COLUMN: message (with its class, once), no image
    std::string bad = temp_dir() + "/bad.nff";
    {
        std::ofstream f(bad);
        f << "s 0 0 0 1\n\n  sphere 1 2 3 4\n";
    }
    Outcome r = run("fxrt", bad + " -o " + temp_dir() + "/never.ppm");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(bad + ":3:3: unknown keyword 'sphere'\n"), std::string::npos) << r.err;
    EXPECT_FALSE(exists(temp_dir() + "/never.ppm"));
    // the command line's size limit is the file's: a resolution beyond it is an
    // error at that number, before anything is rendered
    std::string huge = temp_dir() + "/huge.nff";
    {
        std::ofstream f(huge);
        f << "v\nfrom 0 -5 1\nat 0 0 0\nup 0 0 1\nangle 40\nresolution 16385 16385\ns 0 0 0 1\n";
    }
    Outcome too_large = run("fxrt", huge + " -o " + temp_dir() + "/never.ppm");
    EXPECT_EQ(too_large.status, 1);
    EXPECT_NE(too_large.err.find(huge + ":6:12: value out of range: the resolution must be from 1 to 16384 pixels"),
              std::string::npos)
        << too_large.err;
    EXPECT_FALSE(exists(temp_dir() + "/never.ppm"));
    Outcome missing = run("fxrt", temp_dir() + "/no-such.nff -o " + temp_dir() + "/never.ppm");
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.err.find("cannot open"), std::string::npos) << missing.err;
}

namespace {
void write_file(const std::string &path, const std::string &text)
{
    std::ofstream f(path, std::ios::binary);
    f << text;
}
// a lit sphere in view
const char *const kSphereInView = "v from 0 -5 0 at 0 0 0 up 0 0 1 angle 40\nl 2 -4 3\nf 1 0.5 0.2 0.8 0.2 20 0 1\n"
                                  "s 0 0 0 1\n";
} // namespace

// What the reader warns of reaches the user: every build and nff2c print the
// same FILE:LINE:COLUMN: warning: lines (a few, then a count) and go on;
// --strict makes a small primitive an error; polygons left out are each named.
TEST(CommandLine, NffWarnings)
{
    // a light of radius 1e8 lowers the scale to 2^-14: the spheres are 8 ulps across
    const std::string small = temp_dir() + "/small_spheres.nff";
    write_file(small, "v from 0 -5 0 at 0 0 0 up 0 0 1 angle 40\n#fxrt light sphere 1e8 4\nl 2 -4 3\n"
                      "s 0 0 0 1\ns 0.5 0 0 1\ns 0 0.5 0 1\ns 0 0 0.5 1\ns 0.5 0.5 0 1\ns 0 0.5 0.5 1\n");
    for (const char *program : {"fxrt", "fxrt-float", "fxrt-double", "nff2c"}) {
        bool tables = std::string(program) == "nff2c";
        std::string out = temp_dir() + "/small-" + program + (tables ? ".c" : ".ppm");
        Outcome r = run(program, small + (tables ? "" : " --size 16x12") + " -o " + out);
        EXPECT_EQ(r.status, 0) << program << ": " << r.err;
        EXPECT_TRUE(exists(out)) << program;
        for (int line = 4; line <= 7; line++) {
            std::string want = small + ":" + std::to_string(line) +
                               ":1: warning: the sphere is 8 ulps across at the scale 2^-14 set by " + small +
                               ":2:20, under 64";
            EXPECT_NE(r.err.find(want), std::string::npos) << program << ": no '" << want << "' in\n" << r.err;
        }
        EXPECT_EQ(r.err.find(small + ":8:1:"), std::string::npos) << program << ": only the first four\n" << r.err;
        EXPECT_NE(r.err.find(small + ": warning: ... and 2 more warnings"), std::string::npos) << program << r.err;
        Outcome strict = run(program, small + " --strict -o " + temp_dir() + "/never.out");
        EXPECT_EQ(strict.status, 1) << program << ": " << strict.err;
        EXPECT_NE(strict.err.find(small + ":4:1: degenerate geometry: the sphere is 8 ulps across at the scale 2^-14 "
                                          "(set by 2:20), under 64"),
                  std::string::npos)
            << program << ": " << strict.err;
        EXPECT_FALSE(exists(temp_dir() + "/never.out")) << program;
    }
    // polygons without area, left out: each named, then the summary
    const std::string flat = temp_dir() + "/flat.nff";
    write_file(flat, std::string(kSphereInView) + "p 3\n0 0 0\n1 1 1\n2 2 2\npp 3\n0 0 0 0 0 1\n0 0 0 0 0 1\n1 0 0 0 0 1\n");
    Outcome f = run("fxrt", flat + " --size 16x12 -o " + temp_dir() + "/flat.ppm");
    EXPECT_EQ(f.status, 0) << f.err;
    EXPECT_NE(f.err.find(flat + ":5:1: warning: a polygon without area left out"), std::string::npos) << f.err;
    EXPECT_NE(f.err.find(flat + ":9:1: warning: 1 triangle of this pp without area left out"), std::string::npos)
        << f.err;
    EXPECT_NE(f.err.find("left out 2 polygons without area (--strict makes this an error)"), std::string::npos)
        << f.err;
}

// A file with nothing to render is refused by both programs (status 1, no
// output); a UTF-8 byte-order mark at its start is skipped.
TEST(CommandLine, NffWithoutGeometryOrWithByteOrderMark)
{
    const std::string empty = temp_dir() + "/nothing.nff";
    write_file(empty, "# only a comment\nv from 0 -5 0 at 0 0 0 up 0 0 1 angle 40\nl 1 2 3\n");
    for (const char *program : {"fxrt", "nff2c"}) {
        Outcome r = run(program, empty + " -o " + temp_dir() + "/never.out");
        EXPECT_EQ(r.status, 1) << program << ": " << r.err;
        EXPECT_NE(r.err.find(empty + ": empty scene: the file has no geometry"), std::string::npos)
            << program << ": " << r.err;
        EXPECT_FALSE(exists(temp_dir() + "/never.out")) << program;
    }
    const std::string plain = temp_dir() + "/plain.nff", marked = temp_dir() + "/marked.nff";
    write_file(plain, kSphereInView);
    write_file(marked, std::string("\xEF\xBB\xBF") + kSphereInView);
    std::string a = render("fxrt", plain + " --size 16x12", "plain.ppm");
    std::string b = render("fxrt", marked + " --size 16x12", "marked.ppm");
    EXPECT_EQ(pixels(load(a)), pixels(load(b))) << "the same image as without the mark";
}

// A light colour beyond the fixed build's range is an error at that number,
// not a line-less "degenerate once prepared".
TEST(CommandLine, NffLightColourRange)
{
    const std::string bright = temp_dir() + "/bright.nff";
    write_file(bright, "s 0 0 0 1\nl 1 2 3 16384 1 1\n");
    for (const char *program : {"fxrt", "fxrt-double"}) {
        Outcome c = run(program, bright + " -o " + temp_dir() + "/never.out");
        EXPECT_EQ(c.status, 1) << program << ": " << c.err;
        EXPECT_NE(c.err.find(bright + ":2:9: value out of range: a light colour must be below 16384"),
                  std::string::npos)
            << program << ": " << c.err;
        EXPECT_FALSE(exists(temp_dir() + "/never.out")) << program;
    }
}

// NFF.md's published statistics of tetra_6 under the SPD procedure (512x512,
// corner rays): 263,169 eye rays, 49,788 hits and 46,112 shadow rays (within 1%),
// no secondary rays.  One thread: bands would trace their top corner rows twice.
// About 15 s without an acceleration structure (4096 triangles).
TEST(Spd, TetraStatistics)
{
    if (!have_spd()) GTEST_SKIP() << "the SPD files are not in " << spd_dir() << " (set FXRT_SPD_DIR)";
    Outcome r = run("fxrt", spd_dir() + "/tetra_6.nff --spd --stats --threads 1 -o " + temp_dir() + "/tetra6.ppm");
    ASSERT_EQ(r.status, 0) << r.err;
    auto stat = [&](const std::string &name) {
        size_t at = r.err.find(name + ": ");
        EXPECT_NE(at, std::string::npos) << name << " in\n" << r.err;
        return at == std::string::npos ? -1.0 : std::atof(r.err.c_str() + at + name.size() + 2);
    };
    double eye = stat("primary_rays"), hits = stat("primary_hits"), shadows = stat("shadow_rays");
    std::printf("tetra_6 --spd: %.0f eye rays, %.0f hits (%+.2f%% of 49,788), %.0f shadow rays (%+.2f%% of 46,112)\n",
                eye, hits, 100 * (hits / 49788 - 1), shadows, 100 * (shadows / 46112 - 1));
    EXPECT_EQ(eye, 263169);
    EXPECT_NEAR(hits, 49788, 498);
    EXPECT_NEAR(shadows, 46112, 461);
    EXPECT_EQ(stat("reflected_rays") + stat("refracted_rays"), 0);
}

// ---- the ray tree of a pixel: text, SVG over the image, OBJ ----

namespace {

std::string slurp(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

size_t count_of(const std::string &text, const std::string &what)
{
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) n++;
    return n;
}

std::vector<uint8_t> from_base64(const std::string &text)
{
    std::vector<uint8_t> out;
    uint32_t bits = 0;
    int have = 0;
    for (char c : text) {
        int v = c >= 'A' && c <= 'Z' ? c - 'A' : c >= 'a' && c <= 'z' ? c - 'a' + 26
              : c >= '0' && c <= '9' ? c - '0' + 52 : c == '+' ? 62 : c == '/' ? 63 : -1;
        if (v < 0) break;
        bits = bits << 6 | (uint32_t)v;
        if ((have += 6) >= 8) out.push_back((uint8_t)(bits >> (have -= 8)));
    }
    return out;
}

} // namespace

TEST(RayTree, TextSvgAndObjOfAPixel)
{
    const std::string dir = temp_dir();
    Outcome r = run("fxrt", "--builtin whitted --ray-tree 200,110 --ray-tree-svg " + dir + "/tree.svg --ray-tree-obj " +
                                dir + "/tree.obj -o " + dir + "/tree.ppm > " + dir + "/tree.txt");
    ASSERT_EQ(r.status, 0) << r.err;
    std::string text = slurp(dir + "/tree.txt");
    ASSERT_EQ(text.rfind("pixel 200,110 (center sampling): colour ", 0), 0u) << text;
    const size_t rays = count_of(text, "\n") - 2; // the pixel's line and the heading
    EXPECT_GE(rays, 6u) << text;
    EXPECT_EQ(count_of(text, " primary "), 1u) << text;
    EXPECT_GE(count_of(text, " refracted "), 1u) << text;
    EXPECT_GE(count_of(text, " shadow light 0 "), 1u) << text;
    EXPECT_NE(text.find(std::to_string(rays) + " rays"), std::string::npos) << text;

    // the SVG: the image itself (a BMP of the same pixels), a polyline per ray
    // that has an image, the pixel marked
    std::string svg = slurp(dir + "/tree.svg");
    ASSERT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    EXPECT_NE(svg.find("</svg>\n"), std::string::npos);
    const std::string tag = "data:image/bmp;base64,";
    size_t at = svg.find(tag);
    ASSERT_NE(at, std::string::npos);
    std::vector<uint8_t> bmp = from_base64(svg.substr(at + tag.size()));
    ASSERT_GT(bmp.size(), 54u);
    ASSERT_EQ(bmp[0], 'B');
    const uint32_t w = bmp[18] | bmp[19] << 8, h = bmp[22] | bmp[23] << 8, stride = (3 * w + 3) & ~3u;
    ASSERT_EQ(w, 320u);
    ASSERT_EQ(h, 240u);
    ASSERT_EQ(bmp.size(), 54u + (size_t)stride * h);
    std::vector<uint8_t> ppm = pixels(load(dir + "/tree.ppm"));
    for (uint32_t y = 0; y < h; y += 7)
        for (uint32_t x = 0; x < w; x += 5)
            for (int c = 0; c < 3; c++)
                ASSERT_EQ(bmp[54 + (size_t)(h - 1 - y) * stride + 3 * x + (2 - c)], ppm[3 * (y * w + x) + c])
                    << "pixel " << x << "," << y;
    EXPECT_GE(count_of(svg, "<polyline "), rays - 1) << "the primary ray is seen end-on: a point";
    EXPECT_NE(svg.find("<rect x=\"200\" y=\"110\" width=\"1\" height=\"1\""), std::string::npos);
    EXPECT_EQ(count_of(svg, "<polyline "), count_of(svg, "\"/>\n<polyline ") + 1) << "every polyline closed";
    EXPECT_EQ(count_of(svg, "\"/>\n</g>"), 1u);

    // OBJ: two vertices and a line per ray, grouped by kind
    std::string obj = slurp(dir + "/tree.obj");
    EXPECT_EQ(count_of(obj, "\nv "), 2 * rays);
    EXPECT_EQ(count_of(obj, "\nl "), rays);
    EXPECT_EQ(count_of(obj, "\ng "), 4u);

    // every camera and sampling mode draws a tree
    for (const char *camera : {"pinhole", "ortho", "fisheye", "dome", "panorama", "cylinder"})
        for (const char *sampling : {"center", "corners", "grid:2", "adaptive"}) {
            std::string name = dir + "/tree-" + camera + "-" + sampling;
            Outcome c = run("fxrt", std::string("--builtin gallery --size 64x48 --camera ") + camera +
                                        " --sampling " + sampling + " --ray-tree 30,20 --ray-tree-svg " + name +
                                        ".svg -o " + name + ".ppm > " + name + ".txt");
            ASSERT_EQ(c.status, 0) << camera << " " << sampling << ": " << c.err;
            EXPECT_GE(count_of(slurp(name + ".svg"), "<polyline "), 1u) << camera << " " << sampling;
            std::string t = slurp(name + ".txt");
            EXPECT_EQ(t.rfind("pixel 30,20 (" + std::string(sampling) + " sampling)", 0), 0u) << t;
        }

    // usage errors: status 2, a message, nothing written
    for (const char *bad : {"--ray-tree 5", "--ray-tree 320,10", "--ray-tree -1,4", "--ray-tree-svg x.svg",
                            "--ray-tree-obj x.obj", "--ray-tree 3,4 -o -"}) {
        Outcome e = run("fxrt", "--builtin whitted -o " + dir + "/never-tree.ppm " + bad);
        EXPECT_EQ(e.status, 2) << bad;
        EXPECT_NE(e.err.find("fxrt: "), std::string::npos) << bad << ": " << e.err;
        EXPECT_FALSE(exists(dir + "/never-tree.ppm")) << bad;
    }
    // a new file gets the usual mode (0666 less the umask), not a temporary file's 0600
    struct stat st;
    ASSERT_EQ(stat((dir + "/tree.svg").c_str(), &st), 0);
    mode_t mask = umask(0);
    umask(mask);
    EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
}

namespace {
std::string output_of(const std::string &program, const std::string &args)
{
    std::string out = temp_dir() + "/stdout.txt";
    Outcome r = run(program, args + " >" + out);
    EXPECT_EQ(r.status, 0) << program << " " << args << ": " << r.err;
    return slurp(out);
}

// The options a program's parser accepts: every name its source hands to
// cli_flag or cli_value (tools/cli.h), the one way the programs read options,
// and every name in a table of options (fxrt's option_table, which its parser
// walks), with whether it takes a value (in *takes_value when not NULL).
std::vector<std::string> accepted_options(const std::vector<std::string> &sources,
                                          std::vector<bool> *takes_value = nullptr)
{
    std::vector<std::string> names;
    for (const std::string &file : sources) {
        std::string text = slurp(file);
        for (const char *call : {"cli_flag(", "cli_value("}) {
            for (size_t at = text.find(call); at != std::string::npos; at = text.find(call, at + 1)) {
                size_t open = text.find('"', at), close = open == std::string::npos ? open : text.find('"', open + 1);
                size_t end = text.find(')', at);
                if (open == std::string::npos || close == std::string::npos || open > end) continue; // the definitions
                names.push_back(text.substr(open + 1, close - open - 1));
            }
        }
        // the table's rows: {"--name", "-alias" or NULL, "VALUE" or NULL, ...}
        size_t table = text.find("option_table[] = {"), table_end = text.find("\n};", table);
        if (table == std::string::npos) continue;
        for (size_t at = text.find("{\"", table); at < table_end; at = text.find("{\"", at + 1)) {
            std::vector<std::string> fields;
            for (size_t from = at + 1; fields.size() < 3; from = text.find(", ", from) + 2) {
                size_t close = text[from] == '"' ? text.find('"', from + 1) : std::string::npos;
                fields.push_back(close == std::string::npos ? "" : text.substr(from + 1, close - from - 1));
            }
            for (size_t k = 0; k < 2; k++) {
                if (fields[k].empty()) continue;
                names.push_back(fields[k]);
                if (takes_value) takes_value->resize(names.size(), !fields[2].empty());
            }
        }
    }
    if (takes_value) takes_value->resize(names.size(), false);
    return names;
}

// `name` as a word of the text: after a space and before a space, comma or end of line.
bool mentions(const std::string &text, const std::string &name)
{
    for (size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
        char before = at ? text[at - 1] : '\n', after = at + name.size() < text.size() ? text[at + name.size()] : '\n';
        if ((before == ' ' || before == '\n') && (after == ' ' || after == ',' || after == '\n')) return true;
    }
    return false;
}
} // namespace

// --help names every option the parser takes, so the two cannot drift apart;
// no option is read around cli_flag / cli_value and fxrt's table of options;
// and fxrt knows every name in its table (an option of NFF files there is one
// nff_file.c reads).
TEST(CommandLine, HelpNamesEveryOption)
{
    struct Program {
        const char *name;
        std::vector<std::string> sources;
        size_t at_least;
    };
    for (const Program &p : {Program{"fxrt", {"tools/fxrt_args.c", "tools/nff_file.c"}, 26},
                             Program{"nff2c", {"tools/nff2c.c", "tools/nff_file.c"}, 11}}) {
        std::vector<std::string> names = accepted_options(p.sources);
        EXPECT_GE(names.size(), p.at_least) << p.name << ": run from the project's root (tools/)";
        std::string help = output_of(p.name, "--help");
        for (const std::string &name : names) EXPECT_TRUE(mentions(help, name)) << p.name << " --help lacks " << name;
        EXPECT_EQ(slurp(p.sources[0]).find("strcmp(a, \"-"), std::string::npos) << p.sources[0];
    }
    for (const char *other : {"tools/fxrt.c", "tools/bands.c"})
        for (const char *call : {"cli_flag(", "cli_value(", "strcmp(a, \"-"})
            EXPECT_EQ(slurp(other).find(call), std::string::npos) << other << " reads an option: " << call;
    std::vector<bool> takes_value;
    std::vector<std::string> table = accepted_options({"tools/fxrt_args.c"}, &takes_value);
    EXPECT_GE(table.size(), 26u);
    for (size_t i = 0; i < table.size(); i++) {
        std::string args = table[i] + (takes_value[i] ? " x" : "") + " --not-an-option -o " + temp_dir() + "/never.ppm";
        Outcome r = run("fxrt", args + " >/dev/null");
        EXPECT_EQ(r.err.find("unknown option '" + table[i]), std::string::npos) << args << ": " << r.err;
        EXPECT_EQ(r.err.find("needs a value"), std::string::npos) << args << ": " << r.err;
        EXPECT_FALSE(exists(temp_dir() + "/never.ppm")) << args;
    }
}

// A usage error of nff2c is the one fxrt prints (cli_usage_exit, tools/cli.c):
// "nff2c: " and the message, then the hint at --help on a line of its own, and
// nothing else, with status 2; nff2c.c prints no usage error of its own.
TEST(CommandLine, Nff2cUsageErrorsAsFxrts)
{
    const std::string nff = temp_dir() + "/usage.nff";
    write_file(nff, kSphereInView);
    struct Case {
        std::string args, message;
    };
    for (const Case &c : {Case{"--bogus " + nff, "unknown option '--bogus'"},
                          Case{nff + " " + nff, "one scene file only ('" + nff + "' and '" + nff + "')"},
                          Case{"", "no scene file"},
                          Case{nff + " -o " + nff,
                               "-o " + nff + " is the scene file " + nff + ": it would be overwritten"},
                          Case{nff + " --name 9lives",
                               "the scene's name must be a C identifier, not '9lives' (use --name)"},
                          Case{nff + " -o", "-o needs a value"}}) {
        Outcome r = run("nff2c", c.args + " >/dev/null");
        EXPECT_EQ(r.status, 2) << c.args;
        EXPECT_EQ(r.err, "nff2c: " + c.message + "\n(try 'nff2c --help')\n") << c.args;
    }
    Outcome f = run("fxrt", "--bogus >/dev/null");
    EXPECT_EQ(f.err, "fxrt: unknown option '--bogus'\n(try 'fxrt --help')\n");
    std::string source = slurp("tools/nff2c.c");
    EXPECT_NE(source.find("cli_usage_exit("), std::string::npos) << "run from the project's root";
    EXPECT_EQ(source.find("vfprintf("), std::string::npos) << "nff2c.c prints a usage error of its own";
}

// Every option with a value takes it after '=' as well: the same image; an
// option without a value refuses one.
TEST(CommandLine, OptionEqualsValue)
{
    for (const std::string &args : {std::string("--size %64x48"), std::string("--builtin %card --size 40x30"),
                                    std::string("--size 40x30 --sampling %grid:2 --depth %2 --camera %fisheye --fov %270"),
                                    std::string("--size 40x30 --rows %5:20 --threads %2 --format %p3")}) {
        std::string spaced = args, joined = args;
        for (size_t at; (at = spaced.find('%')) != std::string::npos;) spaced.erase(at, 1);
        for (size_t at; (at = joined.find(" %")) != std::string::npos;) joined.replace(at, 2, "=");
        std::string a = render("fxrt", spaced, "spaced.ppm"), b = render("fxrt", joined, "joined.ppm");
        EXPECT_EQ(slurp(a), slurp(b)) << spaced << " against " << joined;
        EXPECT_FALSE(slurp(a).empty()) << spaced;
    }
    std::string nff = temp_dir() + "/equals.nff";
    write_file(nff, kSphereInView);
    std::string a = render("fxrt", nff + " --lighting notes --scale -2 --size 24x16", "spaced-nff.ppm");
    std::string b = render("fxrt", nff + " --lighting=notes --scale=-2 --size=24x16", "joined-nff.ppm");
    EXPECT_EQ(slurp(a), slurp(b));
    Outcome c1 = run("nff2c", nff + " --name sphere_scene -o " + temp_dir() + "/spaced.c");
    Outcome c2 = run("nff2c", nff + " --name=sphere_scene -o " + temp_dir() + "/joined.c");
    EXPECT_EQ(c1.status, 0) << c1.err;
    EXPECT_EQ(c2.status, 0) << c2.err;
    EXPECT_EQ(slurp(temp_dir() + "/spaced.c"), slurp(temp_dir() + "/joined.c"));
    EXPECT_NE(slurp(temp_dir() + "/joined.c").find("fxrt_builtin_sphere_scene"), std::string::npos);
    for (const char *program : {"fxrt", "nff2c"}) {
        Outcome r = run(program, nff + " --no-bvh=1 -o " + temp_dir() + "/never.out");
        EXPECT_EQ(r.status, 2) << program << ": " << r.err;
        EXPECT_NE(r.err.find("--no-bvh takes no value, not '--no-bvh=1'"), std::string::npos) << program << r.err;
        EXPECT_FALSE(exists(temp_dir() + "/never.out")) << program;
    }
    Outcome empty = run("fxrt", "--size= -o " + temp_dir() + "/never.out");
    EXPECT_EQ(empty.status, 2);
    EXPECT_NE(empty.err.find("--size needs WxH, e.g. 320x240, not ''"), std::string::npos) << empty.err;
}

// One size limit, FXRT_MAX_IMAGE_SIZE (16384), for --size and an NFF file's
// resolution: both take 16384 and refuse 16385 with the same range.
TEST(CommandLine, OneImageSizeLimit)
{
    std::string wide = render("fxrt", "--size 16384x1", "wide.ppm");
    EXPECT_EQ(load(wide).spec().width, 16384);
    Outcome r = run("fxrt", "--size=16385x1 -o " + temp_dir() + "/never.ppm");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--size width needs a whole number from 1 to 16384, not '16385'"), std::string::npos) << r.err;
    r = run("fxrt", "--size 1x16385 -o " + temp_dir() + "/never.ppm");
    EXPECT_NE(r.err.find("--size height needs a whole number from 1 to 16384, not '16385'"), std::string::npos) << r.err;
    std::string nff = temp_dir() + "/wide.nff";
    const std::string view = "v from 0 -5 0 at 0 0 0 up 0 0 1 angle 40 resolution ", scene = "\nl 2 -4 3\ns 0 0 0 1\n";
    write_file(nff, view + "16384 1" + scene);
    EXPECT_EQ(load(render("fxrt", nff, "wide-nff.ppm")).spec().width, 16384);
    write_file(nff, view + "16385 1" + scene);
    r = run("fxrt", nff + " -o " + temp_dir() + "/never.ppm");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("the resolution must be from 1 to 16384 pixels"), std::string::npos) << r.err;
    EXPECT_FALSE(exists(temp_dir() + "/never.ppm"));
}

// --fov: each camera's range in its error; refused for the cameras that have no
// field of view to set (dome, panorama), also when it is the scene's own.
TEST(CommandLine, FovRangePerCamera)
{
    struct Bad {
        const char *args, *says;
    };
    for (const Bad &b : {Bad{"--fov 180", "--fov for the pinhole camera is above 0 and below 180 degrees, not '180'"},
                         Bad{"--fov=0", "--fov for the pinhole camera is above 0 and below 180 degrees, not '0'"},
                         Bad{"--camera cylinder --fov -5",
                             "--fov for the cylinder camera is above 0 and below 180 degrees, not '-5'"},
                         Bad{"--camera fisheye --fov 361",
                             "--fov for the fisheye camera is above 0 and at most 360 degrees, not '361'"},
                         Bad{"--camera ortho --fov 0",
                             "--fov for the ortho camera is the view's width in scene units, above 0, not '0'"},
                         Bad{"--camera dome --fov 90",
                             "--fov is not for the dome camera: it always shows the 180-degree hemisphere"},
                         Bad{"--camera panorama --fov=90",
                             "--fov is not for the panorama camera: it always shows 360 x 180 degrees"},
                         Bad{"--fov wide", "--fov needs a number, not 'wide'"}}) {
        for (const char *program : {"fxrt", "fxrt-float", "fxrt-double"}) {
            Outcome r = run(program, std::string(b.args) + " --size 16x12 -o " + temp_dir() + "/never.ppm");
            EXPECT_EQ(r.status, 2) << program << " " << b.args;
            EXPECT_NE(r.err.find(std::string("fxrt: ") + b.says + "\n"), std::string::npos)
                << program << " " << b.args << ": " << r.err;
            EXPECT_FALSE(exists(temp_dir() + "/never.ppm")) << b.args;
        }
    }
    for (const char *good : {"--fov 179", "--camera cylinder --fov 120", "--camera fisheye --fov 360",
                             "--camera ortho --fov 3", "--camera dome", "--camera panorama"})
        render("fxrt", std::string(good) + " --size 16x12", "fov.ppm");
}

// An NFF error's class is printed once: "FILE:4:1: unknown keyword 'sphere'"
// when the message begins with it, "FILE:3:9: degenerate geometry: the
// sphere's radius ..." when it does not; for every file of host_tests/nff/nff_bad.
TEST(CommandLine, NffErrorClassOnce)
{
    DIR *d = opendir("host_tests/nff/nff_bad");
    ASSERT_NE(d, nullptr) << "run from the project's root";
    int failing = 0;
    while (dirent *e = readdir(d)) {
        std::string name = e->d_name;
        if (name.size() < 5 || name.substr(name.size() - 4) != ".nff") continue;
        std::string file = "host_tests/nff/nff_bad/" + name;
        Outcome r = run("fxrt", file + " --size 8x8 -o " + temp_dir() + "/never.ppm");
        if (r.status == 0) continue; // a capacity file: fxrt gives the arrays the room they need
        failing++;
        EXPECT_EQ(r.status, 1) << file << ": " << r.err;
        ASSERT_EQ(r.err.rfind(file + ":", 0), 0u) << r.err;
        std::string rest = r.err.substr(file.size() + 1);
        size_t position = rest.find_first_not_of("0123456789:"); // LINE:COLUMN: (none for the whole file)
        rest = rest.substr(position == std::string::npos ? 0 : position);
        if (rest[0] == ' ') rest = rest.substr(1);
        size_t colon = rest.find(": ");
        if (colon != std::string::npos) {
            std::string head = rest.substr(0, colon);
            EXPECT_NE(rest.compare(colon + 2, head.size(), head), 0) << "the class twice: " << r.err;
        }
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    }
    closedir(d);
    EXPECT_GE(failing, 60);
    Outcome k = run("fxrt", "host_tests/nff/nff_bad/unknown_keyword.nff -o " + temp_dir() + "/never.ppm");
    EXPECT_EQ(k.err, "host_tests/nff/nff_bad/unknown_keyword.nff:4:1: unknown keyword 'sphere'\n");
    Outcome m = run("fxrt", "host_tests/nff/nff_bad/malformed_number.nff -o " + temp_dir() + "/never.ppm");
    EXPECT_EQ(m.err, "host_tests/nff/nff_bad/malformed_number.nff:3:7: malformed number '1.2.3'\n");
    Outcome g = run("fxrt", "host_tests/nff/nff_bad/degenerate_sphere.nff -o " + temp_dir() + "/never.ppm");
    EXPECT_EQ(g.err, "host_tests/nff/nff_bad/degenerate_sphere.nff:3:9: degenerate geometry: the sphere's radius must be "
                     "above 0\n");
}

// --progress draws the bar also when standard error is no terminal (here a
// file) and ends it with a newline and the whole time; --no-progress (the last
// of the two wins) and the default off a terminal write nothing.
TEST(CommandLine, ProgressBar)
{
    for (const char *threads : {"1", "2"}) {
        Outcome r = run("fxrt", std::string("--progress --threads ") + threads + " --size 64x48 -o " + temp_dir() +
                                    "/progress.ppm");
        EXPECT_EQ(r.status, 0) << r.err;
        ASSERT_FALSE(r.err.empty());
        EXPECT_EQ(r.err.back(), '\n') << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        std::string last = r.err.substr(r.err.rfind('\r') + 1);
        EXPECT_EQ(last.rfind("[##############################] 100%  done in ", 0), 0u) << last;
        double seconds = -1;
        EXPECT_EQ(std::sscanf(last.c_str(), "[##############################] 100%%  done in %lf s", &seconds), 1)
            << last;
        EXPECT_GE(seconds, 0.0) << last;
        EXPECT_LT(seconds, 60.0) << last;
    }
    for (const char *quiet : {"--no-progress", "--progress --no-progress", ""}) {
        Outcome r = run("fxrt", std::string(quiet) + " --size 64x48 -o " + temp_dir() + "/quiet.ppm");
        EXPECT_EQ(r.status, 0) << quiet;
        EXPECT_EQ(r.err, "") << quiet;
    }
    Outcome last = run("fxrt", "--no-progress --progress --size 64x48 -o " + temp_dir() + "/loud.ppm");
    EXPECT_NE(last.err.find("done in "), std::string::npos) << last.err;
}

// --version: the version and the build's number type, the same version in
// every program.
TEST(CommandLine, VersionNamesTheNumberType)
{
    std::string version;
    struct Case {
        const char *program, *type;
    };
    for (const Case &c : {Case{"fxrt", "fixed Q16.16"}, Case{"fxrt-float", "float"}, Case{"fxrt-double", "double"},
                          Case{"nff2c", "fixed Q16.16"}}) {
        std::string out = output_of(c.program, "--version");
        std::string name = std::string(c.program).rfind("nff2c", 0) == 0 ? "nff2c " : "fxrt ";
        ASSERT_EQ(out.rfind(name, 0), 0u) << out;
        size_t space = out.find(' ', name.size());
        ASSERT_NE(space, std::string::npos) << out;
        std::string v = out.substr(name.size(), space - name.size());
        unsigned major, minor, patch;
        char end;
        EXPECT_EQ(std::sscanf(v.c_str(), "%u.%u.%u%c", &major, &minor, &patch, &end), 3) << out;
        EXPECT_EQ(out.substr(space), std::string(" (") + c.type + ")\n") << out;
        if (version.empty()) version = v;
        EXPECT_EQ(v, version) << c.program;
    }
}

// A small pp is "the patch" (the library's name of the kind, fxrt_kind_name)
// in the warning and in the --strict error alike.
TEST(CommandLine, SmallPatchNamedAlikeInWarningAndError)
{
    const std::string pp = temp_dir() + "/small_patch.nff";
    write_file(pp, "v from 0 -5 0 at 0 0 0 up 0 0 1 angle 40\n#fxrt light sphere 1e8 4\nl 2 -4 3\n"
                   "pp 3\n0 0 0 0 0 1\n0.5 0 0 0 0 1\n0 0.5 0 0 0 1\ns 0 0 0 1\n");
    Outcome warned = run("fxrt", pp + " --size 8x8 -o " + temp_dir() + "/small_patch.ppm");
    EXPECT_EQ(warned.status, 0) << warned.err;
    EXPECT_NE(warned.err.find(pp + ":4:1: warning: the patch is 2 ulps across"), std::string::npos) << warned.err;
    Outcome strict = run("fxrt", pp + " --strict --size 8x8 -o " + temp_dir() + "/never.ppm");
    EXPECT_EQ(strict.status, 1) << strict.err;
    EXPECT_NE(strict.err.find(pp + ":4:1: degenerate geometry: the patch is 2 ulps across"), std::string::npos)
        << strict.err;
}
