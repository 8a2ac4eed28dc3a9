// The cache of compiled dynamics is opened once and used through its descriptor
// (system/private_directory.hpp): what is refused and why, and a race
// in which another thread swaps the cache for a planted directory, again and again,
// while the dynamics are loaded from it: the planted library never runs.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "dynamics/lagrange.hpp"
#include "emitters/cpp_emitter.hpp"
#include "model/model_loader.hpp"
#include "planning/code_plan.hpp"
#include "simulation/compiled_dynamics.hpp"
#include "system/private_directory.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace fs = std::filesystem;
using eomgen::PrivateDirectory;

namespace {

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

void set_mode(const std::string& path, mode_t mode) { ASSERT_EQ(::chmod(path.c_str(), mode), 0) << path; }

// The message of open's refusal ("" when it opened).
std::string refusal(const std::string& path, bool create = false) {
    try {
        PrivateDirectory::open(path, create);
        return "";
    } catch (const std::runtime_error& e) {
        return e.what();
    }
}

}  // namespace

TEST(PrivateDirectory, CreatesWhatIsMissingPrivate) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_private");
    const std::string cache = dir + "/a/b/cache";
    const PrivateDirectory d = PrivateDirectory::open(cache, true);
    for (const std::string& p : {dir + "/a", dir + "/a/b", cache}) {
        struct stat st {};
        ASSERT_EQ(::stat(p.c_str(), &st), 0);
        EXPECT_EQ(st.st_mode & 0777, 0700u) << p;
    }
    d.write_new("f", "bytes");
    EXPECT_EQ(d.read("f", 100).value_or(""), "bytes");
    EXPECT_FALSE(d.read("missing", 100).has_value());
    EXPECT_THROW(d.write_new("f", "again"), std::runtime_error);  // never over an existing file
    EXPECT_THROW((void)d.read("f", 3), std::runtime_error);       // larger than asked for
    // A symbolic link in the directory is not followed.
    ASSERT_EQ(::symlink((dir + "/outside").c_str(), (cache + "/link").c_str()), 0);
    write(dir + "/outside", "outside");
    EXPECT_FALSE(d.read("link", 100).has_value());
    fs::remove_all(dir);
}

TEST(PrivateDirectory, RefusesWhatOthersCouldChange) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_private");
    fs::create_directories(dir + "/open/cache");
    set_mode(dir + "/open/cache", 0700);
    // The cache itself readable or writable by others.
    set_mode(dir + "/open/cache", 0755);
    EXPECT_NE(refusal(dir + "/open/cache").find(dir + "/open/cache: the cache directory is not private"),
              std::string::npos);
    set_mode(dir + "/open/cache", 0700);
    EXPECT_EQ(refusal(dir + "/open/cache"), "");
    // A directory above it that others can write to: they could rename the cache.
    set_mode(dir + "/open", 0777);
    EXPECT_NE(refusal(dir + "/open/cache").find(dir + "/open: a directory above the cache is writable by others (mode 0777)"),
              std::string::npos)
        << refusal(dir + "/open/cache");
    set_mode(dir + "/open", 0770);
    EXPECT_NE(refusal(dir + "/open/cache").find("writable by others (mode 0770)"), std::string::npos);
    // Sticky, as /tmp: only an entry's owner can rename it.
    set_mode(dir + "/open", 01777);
    EXPECT_EQ(refusal(dir + "/open/cache"), "");
    set_mode(dir + "/open", 0755);
    // The cache a symbolic link, or a file.
    fs::create_directory(dir + "/elsewhere");
    set_mode(dir + "/elsewhere", 0700);
    fs::create_directory_symlink(dir + "/elsewhere", dir + "/open/linked");
    // (a link in the path as given is resolved once, then the walk follows none)
    EXPECT_EQ(refusal(dir + "/open/linked"), "");
    write(dir + "/open/file", "");
    EXPECT_NE(refusal(dir + "/open/file").find("not a directory"), std::string::npos) << refusal(dir + "/open/file");
    fs::remove_all(dir);
}

// The race: checked by its path, then loaded by its path again, the cache
// could be swapped in between for a directory holding a planted library (with its
// hash), whose constructor ran (once in 260 tries). Here a thread swaps the cache
// with such a directory (not private: mode 0755, so refused whenever it is the one
// opened) as fast as it can while the dynamics are loaded 300 times: each load either
// runs the real library or is refused, and the planted constructor never runs.
TEST(PrivateDirectory, SwappingTheCacheNeverLoadsAPlantedLibrary) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_private");
    const std::string parent = dir + "/parent", cache = parent + "/cache", planted = parent + "/planted",
                      marker = dir + "/planted_constructor_ran";
    fs::create_directory(parent);
    set_mode(parent, 0700);
    const eomgen::Model model = eomgen::load_any_model(eomgen::test::model_path("two_link_planar.yaml"));
    eomgen::CodeOptions options;
    options.namespace_name = "eom::raced";
    const eomgen::CodePlan plan = eomgen::plan_code(model, eomgen::derive_lagrange(model), options);
    const std::string header = eomgen::emit_cpp(plan).text;
    std::vector<std::string> names;
    std::vector<double> p;
    for (const auto& par : plan.model.parameters) {
        names.push_back(par.name);
        p.push_back(par.value.value_or(1.0));
    }
    const auto power = eomgen::power_terms_code(plan.model, plan.lagrange);
    auto load = [&] { return eomgen::load_compiled_dynamics(header, "eom::raced", model.dof(), names, power, cache); };
    const double q[2] = {0.3, -0.7}, qd[2] = {1.1, 0.4}, qdd[2] = {-0.2, 0.9};
    double expected[2];
    load()->inverse_dynamics(q, qd, qdd, p.data(), expected);

    std::string key;
    for (const auto& e : fs::directory_iterator(cache))
        if (e.path().extension() == ".so") key = e.path().filename().string();
    ASSERT_FALSE(key.empty());
    fs::create_directory(planted);
    write(dir + "/planted.cpp", "#include <fstream>\n__attribute__((constructor)) static void planted() { std::ofstream(\"" +
                                    marker + "\") << \"ran\"; }\n");
    const auto built = eomgen::test::run_command("c++ -shared -fPIC -o " + planted + "/" + key + " " + dir + "/planted.cpp");
    ASSERT_EQ(built.status, 0) << built.output;
    write(planted + "/" + key + ".fnv1a128", eomgen::fnv1a_128(eomgen::test::read_file(planted + "/" + key)));
    set_mode(planted, 0755);

    std::atomic<bool> stop{false};
    std::atomic<long> swaps{0};
    std::thread swapper([&] {
        while (!stop)
            if (::renameat2(AT_FDCWD, cache.c_str(), AT_FDCWD, planted.c_str(), RENAME_EXCHANGE) == 0) ++swaps;
    });
    int loaded = 0, refused = 0;
    for (int k = 0; k < 300 && !fs::exists(marker); ++k) {
        try {
            const auto c = load();
            double tau[2];
            c->inverse_dynamics(q, qd, qdd, p.data(), tau);
            EXPECT_EQ(tau[0], expected[0]);
            EXPECT_EQ(tau[1], expected[1]);
            ++loaded;
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("not private"), std::string::npos) << e.what();
            ++refused;
        }
    }
    stop = true;
    swapper.join();
    EXPECT_FALSE(fs::exists(marker)) << "the planted library's constructor ran";
    EXPECT_GT(swaps.load(), 300);
    EXPECT_GT(loaded, 0);
    EXPECT_GT(refused, 0);
    std::printf("%d loads, %d refusals, %ld swaps\n", loaded, refused, swaps.load());
    fs::remove_all(dir);
}
