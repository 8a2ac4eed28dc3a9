#include "simulation/compiled_dynamics.hpp"

#include "emitters/cpp_expression.hpp"
#include "system/cleanup_on_signal.hpp"
#include "system/private_directory.hpp"
#include "system/subprocess.hpp"

#include <dlfcn.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace eomgen {

namespace {

// Bumped whenever the wrapper's functions change: part of the cache key.
constexpr int kAbiVersion = 2;
// The compiler is stopped after this long (a generated header of a large model
// takes a minute or two at -O2 on a slow machine).
constexpr int kCompileTimeoutSeconds = 900;

}  // namespace

std::string fnv1a_128(const std::string& data) {
    __extension__ typedef unsigned __int128 u128;  // a GCC/Clang extension (-Wpedantic)
    const u128 prime = (u128(1) << 88) + 0x13b;
    u128 h = (u128(0x6c62272e07bb0142ULL) << 64) | u128(0x62b821756295c58dULL);
    for (unsigned char c : data) {
        h ^= c;
        h *= prime;
    }
    char buf[33];
    std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(h >> 64),
                  static_cast<unsigned long long>(h));
    return buf;
}

namespace {

bool is_file(const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool is_executable(const std::string& p) { return is_file(p) && ::access(p.c_str(), X_OK) == 0; }

// The first line of `compiler --version` (part of the cache key: a new compiler
// builds anew), "" when it cannot be run.
std::string compiler_identification(const std::string& compiler) {
    std::string dir;
    try {
        dir = make_private_temp_dir("eomgen-cxx-version");
    } catch (const std::exception&) {
        return "";
    }
    const RemoveOnSignal remove_on_signal(dir);
    const std::string log = dir + "/version";
    RunOptions options;
    options.timeout_seconds = 30;
    run_program({compiler, "--version"}, log, options);
    const std::string text = read_file_text(log, 4096);
    remove_dir_files(dir, {"version"});
    return text.substr(0, text.find('\n'));
}

// EIGEN_WORLD/MAJOR/MINOR_VERSION of the Eigen headers the library is compiled with.
std::string eigen_version(const std::string& include_dir) {
    const std::string macros = read_file_text(include_dir + "/Eigen/src/Core/util/Macros.h", 1 << 16);
    std::string version;
    for (const char* name : {"EIGEN_WORLD_VERSION", "EIGEN_MAJOR_VERSION", "EIGEN_MINOR_VERSION"}) {
        const std::string define = std::string("#define ") + name + " ";
        const auto at = macros.find(define);
        version += (version.empty() ? "" : ".") +
                   (at == std::string::npos ? std::string("?")
                                            : macros.substr(at + define.size(),
                                                            macros.find('\n', at) - at - define.size()));
    }
    return version;
}

// The -I directory holding Eigen/Dense: pkg-config eigen3, else the usual places.
std::string eigen_include_dir() {
    if (FILE* f = ::popen("pkg-config --cflags-only-I eigen3 2>/dev/null", "r")) {
        std::string out;
        std::array<char, 512> buf{};
        while (std::fgets(buf.data(), buf.size(), f)) out += buf.data();
        ::pclose(f);
        std::istringstream words(out);
        std::string w;
        while (words >> w)
            if (w.rfind("-I", 0) == 0 && is_file(w.substr(2) + "/Eigen/Dense")) return w.substr(2);
    }
    for (const char* d : {"/usr/include/eigen3", "/usr/local/include/eigen3", "/opt/homebrew/include/eigen3"})
        if (is_file(std::string(d) + "/Eigen/Dense")) return d;
    throw std::runtime_error("Eigen 3 headers not found (pkg-config eigen3, /usr/include/eigen3)");
}

// The translation unit: the generated header, then extern "C" entry points over
// double arrays.
std::string wrapper_source(const std::string& header, const std::string& ns, const std::vector<std::string>& params,
                           const PowerTermsCode& power) {
    std::ostringstream s;
    // The header becomes the main file: its include guard would only draw a warning.
    std::string body = header;
    if (const auto at = body.find("#pragma once\n"); at != std::string::npos) body.erase(at, 13);
    s << body << "\n"
      << "// ---- eomgen simulate: C entry points over double arrays (ABI " << kAbiVersion << ") ----\n"
      << "namespace {\n"
      << "namespace model = ::" << ns << ";\n"
      << "model::Parameters parameters(const double* a) {\n"
      << "    model::Parameters p;\n";
    if (params.empty()) s << "    (void)a;\n";
    for (size_t i = 0; i < params.size(); ++i) s << "    p." << params[i] << " = a[" << i << "];\n";
    s << "    return p;\n"
      << "}\n"
      << "model::Vector vec(const double* a) { return Eigen::Map<const model::Vector>(a); }\n"
      << "}  // namespace\n"
      << "extern \"C\" {\n"
      << "int eomgen_simulation_abi() { return " << kAbiVersion << "; }\n"
      << "int eomgen_simulation_dof() { return model::dof; }\n"
      << "int eomgen_simulation_parameter_count() { return " << params.size() << "; }\n"
      << "void eomgen_simulation_inverse_dynamics(const double* q, const double* qd, const double* qdd,\n"
      << "                                        const double* p, double* tau) {\n"
      << "    Eigen::Map<model::Vector> out(tau);\n"
      << "    out = model::inverse_dynamics(vec(q), vec(qd), vec(qdd), parameters(p));\n"
      << "}\n"
      << "void eomgen_simulation_forward_dynamics(const double* q, const double* qd, const double* tau,\n"
      << "                                        const double* p, double* qdd) {\n"
      << "    Eigen::Map<model::Vector> out(qdd);\n"
      << "    out = model::forward_dynamics(vec(q), vec(qd), vec(tau), parameters(p));\n"
      << "}\n"
      << "double eomgen_simulation_kinetic_energy(const double* q, const double* qd, const double* p) {\n"
      << "    return model::kinetic_energy(vec(q), vec(qd), parameters(p));\n"
      << "}\n"
      << "double eomgen_simulation_potential_energy(const double* q, const double* p) {\n"
      << "    return model::potential_energy(vec(q), parameters(p));\n"
      << "}\n";
    auto nonzero = [](const std::vector<std::string>& v) {
        return std::any_of(v.begin(), v.end(), [](const std::string& e) { return e != "0"; });
    };
    // D(qd) and Q(q), over the arrays themselves.
    auto force = [&](const char* name, const char* x, const std::vector<std::string>& rows) {
        s << "void eomgen_simulation_" << name << "(const double* " << x << ", const double* p, double* out) {\n"
          << "    (void)" << x << ";\n"
          << "    (void)p;\n";
        for (const auto& f : power.functions) s << "    using std::" << f << ";\n";
        for (size_t i = 0; i < rows.size(); ++i) s << "    out[" << i << "] = " << rows[i] << ";\n";
        s << "}\n";
    };
    s << "int eomgen_simulation_has_dissipation() { return " << (nonzero(power.dissipation) ? 1 : 0) << "; }\n"
      << "int eomgen_simulation_has_loads() { return " << (nonzero(power.loads) ? 1 : 0) << "; }\n";
    force("dissipation", "qd", power.dissipation);
    force("loads", "q", power.loads);
    s << "}  // extern \"C\"\n";
    return s.str();
}

// The bytes of a library, loaded: copied into an anonymous file (memfd) that dlopen
// reads through /proc/self/fd, so that what runs is what was hashed, whatever
// happens to the cache's files meanwhile. The descriptor stays open while the library
// is loaded: its /proc name is then no other library's (glibc would reuse a loaded
// library of the same name).
struct LoadedBytes {
    void* handle = nullptr;
    int memfd = -1;
};
LoadedBytes load_library_bytes(const std::string& bytes, std::string& error) {
    LoadedBytes out;
    out.memfd = ::memfd_create("eomgen-dynamics", MFD_CLOEXEC);
    if (out.memfd < 0) {
        error = std::string("memfd_create: ") + std::strerror(errno);
        return out;
    }
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t put = ::write(out.memfd, bytes.data() + done, bytes.size() - done);
        if (put < 0 && errno == EINTR) continue;
        if (put <= 0) {
            error = std::string("cannot copy the library: ") + std::strerror(errno);
            ::close(out.memfd);
            out.memfd = -1;
            return out;
        }
        done += static_cast<size_t>(put);
    }
    const std::string name = "/proc/self/fd/" + std::to_string(out.memfd);
    out.handle = ::dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!out.handle) {
        const char* why = ::dlerror();
        error = why ? why : "dlopen failed";
        ::close(out.memfd);
        out.memfd = -1;
    }
    return out;
}

// Libraries and logs are small; a cache file larger than this is not one of ours.
constexpr size_t kMaxLibraryBytes = size_t(1) << 30;

}  // namespace

PowerTermsCode power_terms_code(const Model& model, const Dynamics& d) {
    SymbolNames names;
    const auto q = model.q(), qd = model.qd();
    for (size_t i = 0; i < q.size(); ++i) {
        names[q[i]] = "q[" + std::to_string(i) + "]";
        names[qd[i]] = "qd[" + std::to_string(i) + "]";
    }
    for (size_t k = 0; k < model.parameters.size(); ++k)
        names[model.parameters[k].symbol] = "p[" + std::to_string(k) + "]";
    PowerTermsCode code;
    auto rows = [&](const ExVector& v) {
        std::vector<std::string> out;
        for (size_t i = 0; i < q.size(); ++i) {
            const GiNaC::ex e = i < v.size() ? v[i] : GiNaC::ex(0);
            out.push_back(e.is_zero() ? "0" : cpp_expression(e, names, &code.functions));
        }
        return out;
    };
    code.dissipation = rows(d.D);
    code.loads = rows(d.Q);
    return code;
}

std::string default_cache_dir() {
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/eomgen";
    if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/eomgen";
    return "";  // no cache: no shared place in /tmp
}

std::optional<std::string> find_compiler() {
    std::string name = "c++";
    if (const char* cxx = std::getenv("CXX"); cxx && *cxx) name = cxx;
    if (name.find('/') != std::string::npos) return is_executable(name) ? std::optional<std::string>(name) : std::nullopt;
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "/usr/bin:/bin");
    std::string d;
    while (std::getline(dirs, d, ':'))
        if (!d.empty() && is_executable(d + "/" + name)) return d + "/" + name;
    return std::nullopt;
}

CompiledDynamics::~CompiledDynamics() {
    if (handle_) ::dlclose(handle_);
    if (memfd_ >= 0) ::close(memfd_);
}

std::string CompiledDynamics::description() const {
    return "compiled " + info_.library + (info_.cache_hit ? " (cached)" : "");
}

std::unique_ptr<CompiledDynamics> CompiledDynamics::bind(void* handle, int memfd, int dof, size_t parameter_count) {
    std::unique_ptr<CompiledDynamics> c(new CompiledDynamics);
    c->handle_ = handle;
    c->memfd_ = memfd;
    auto sym = [&](const char* name) { return ::dlsym(handle, name); };
    auto abi = reinterpret_cast<int (*)()>(sym("eomgen_simulation_abi"));
    auto n = reinterpret_cast<int (*)()>(sym("eomgen_simulation_dof"));
    auto np = reinterpret_cast<int (*)()>(sym("eomgen_simulation_parameter_count"));
    c->id_ = reinterpret_cast<Id>(sym("eomgen_simulation_inverse_dynamics"));
    c->fd_ = reinterpret_cast<Id>(sym("eomgen_simulation_forward_dynamics"));
    c->T_ = reinterpret_cast<Energy2>(sym("eomgen_simulation_kinetic_energy"));
    c->V_ = reinterpret_cast<Energy1>(sym("eomgen_simulation_potential_energy"));
    c->D_ = reinterpret_cast<Force>(sym("eomgen_simulation_dissipation"));
    c->Q_ = reinterpret_cast<Force>(sym("eomgen_simulation_loads"));
    auto has_d = reinterpret_cast<int (*)()>(sym("eomgen_simulation_has_dissipation"));
    auto has_q = reinterpret_cast<int (*)()>(sym("eomgen_simulation_has_loads"));
    if (!abi || !n || !np || !c->id_ || !c->fd_ || !c->T_ || !c->V_ || !c->D_ || !c->Q_ || !has_d || !has_q ||
        abi() != kAbiVersion || n() != dof || np() != static_cast<int>(parameter_count))
        return nullptr;  // the destructor closes the handle
    c->has_dissipation_ = has_d() != 0;
    c->has_loads_ = has_q() != 0;
    c->dof_ = dof;
    c->np_ = np();
    return c;
}

namespace {

// The compile flags. EOMGEN_NO_DISPATCH: the header's SSE2 code alone, not its AVX2
// variant beside it (docs/generated-api.md, compiler flags): the functions are
// compiled once, not twice, and a simulation writes the same numbers on every x86-64
// processor.
const std::vector<std::string> kCompileFlags = {"-std=c++17", "-O2", "-DNDEBUG", "-DEOMGEN_NO_DISPATCH", "-shared",
                                                "-fPIC"};

// The cache key of a library: the source, eomgen's version and ABI, the flags, the
// compiler (path and identification) and Eigen's version.
std::string library_key(const std::string& source, const std::optional<std::string>& compiler, const std::string& eigen) {
    std::string key_text = source + "\n--eomgen " EOMGEN_VERSION "\n--abi " + std::to_string(kAbiVersion) + "\n";
    for (const auto& f : kCompileFlags) key_text += f + " ";
    key_text += "\n--compiler " + compiler.value_or("") + "\n" + (compiler ? compiler_identification(*compiler) : "") +
                "\n--eigen " + eigen + " " + eigen_version(eigen) + "\n";
    return fnv1a_128(key_text);
}

// Compiles `source` in a private directory of `dir`'s own and installs the library
// as `library_name` with its hash beside it; returns the library's bytes. The
// compiler is given its path, but the library is read back through its descriptor
// (had the path been swapped, the library would be missing there, and nothing
// foreign is loaded).
std::string build_library(const PrivateDirectory& dir, const std::string& key, const std::string& source,
                          const std::string& compiler, const std::string& eigen, const std::string& library_name,
                          const std::string& hash_name) {
    const std::string library = dir.path() + "/" + library_name;
    const PrivateDirectory build = dir.make_subdirectory("build-" + key + "-");
    const std::string build_name = build.name();
    const RemoveOnSignal remove_build_on_signal(build.path());
    auto remove_build = [&] {
        for (const char* f : {"dynamics.cpp", "dynamics.so", "compile.log"}) build.remove(f);
        dir.remove_subdirectory(build_name);
    };
    build.write_new("dynamics.cpp", source);
    const std::string src = build.path() + "/dynamics.cpp", out = build.path() + "/dynamics.so",
                      log = build.path() + "/compile.log";
    std::vector<std::string> argv = {compiler};
    argv.insert(argv.end(), kCompileFlags.begin(), kCompileFlags.end());
    argv.insert(argv.end(), {"-I" + eigen, src, "-o", out});
    RunOptions options;
    options.timeout_seconds = kCompileTimeoutSeconds;
    const int status = run_program(argv, log, options);
    if (status == kTimedOut) {
        remove_build();
        throw std::runtime_error(compiler + " did not finish within " + std::to_string(kCompileTimeoutSeconds) +
                                 " s and was stopped");
    }
    if (status != 0) {
        // Keep the failed build for inspection, next to the cache.
        const std::string kept = "failed-" + key + ".log";
        build.rename("compile.log", dir, kept);
        build.rename("dynamics.cpp", dir, "failed-" + key + ".cpp");
        remove_build();
        throw std::runtime_error(compiler + " failed (exit status " + std::to_string(status) + "), see " + dir.path() +
                                 "/" + kept);
    }
    const std::optional<std::string> bytes = build.read("dynamics.so", kMaxLibraryBytes);
    if (!bytes) {
        remove_build();
        throw std::runtime_error(out + ": the compiler wrote no library");
    }
    // The hash first, then the library, each renamed into place (atomic: concurrent
    // runs never see half a file): a library is never in place without its hash.
    build.write_new("dynamics.hash", fnv1a_128(*bytes));
    if (!build.rename("dynamics.hash", dir, hash_name) || !build.rename("dynamics.so", dir, library_name)) {
        const std::string why = std::strerror(errno);
        build.remove("dynamics.hash");
        remove_build();
        throw std::runtime_error(library + ": cannot install: " + why);
    }
    remove_build();
    return *bytes;
}

}  // namespace

std::unique_ptr<CompiledDynamics> load_compiled_dynamics(const std::string& header, const std::string& header_namespace,
                                                         int dof, const std::vector<std::string>& parameters,
                                                         const PowerTermsCode& power_terms,
                                                         const std::string& cache_dir) {
    if (power_terms.dissipation.size() != static_cast<size_t>(dof) || power_terms.loads.size() != static_cast<size_t>(dof))
        throw std::runtime_error("D and Q of the wrong size for the compiled dynamics");
    const std::string source = wrapper_source(header, header_namespace, parameters, power_terms);
    const std::optional<std::string> compiler = find_compiler();
    const std::string eigen = eigen_include_dir();
    const std::string key = library_key(source, compiler, eigen);
    // Without a cache directory: a private temporary one, removed once loaded.
    const bool temporary = cache_dir.empty();
    const std::string dir_path = temporary ? make_private_temp_dir("eomgen-simulate") : cache_dir;
    struct RemoveTemporary {
        const std::string* dir = nullptr;
        ~RemoveTemporary() {
            if (!dir) return;
            std::error_code ec;
            std::filesystem::remove_all(*dir, ec);
        }
    } remove_temporary{temporary ? &dir_path : nullptr};
    const RemoveOnSignal remove_temporary_on_signal(temporary ? dir_path : std::string());
    // Opened and checked once; every file below is reached through this descriptor.
    const PrivateDirectory dir = PrivateDirectory::open(dir_path, !temporary);
    const std::string library_name = key + ".so", hash_name = library_name + ".fnv1a128";
    const std::string library = dir.path() + "/" + library_name;

    // A library whose bytes match the hash written beside it when it was built (a
    // flipped bit, a truncated copy: rebuilt rather than loaded), loaded from the
    // very bytes that were hashed.
    std::string load_error = "not a library of this model";
    auto open = [&](const std::string& bytes, bool hit) -> std::unique_ptr<CompiledDynamics> {
        const LoadedBytes loaded = load_library_bytes(bytes, load_error);
        if (!loaded.handle) return nullptr;
        std::unique_ptr<CompiledDynamics> c = CompiledDynamics::bind(loaded.handle, loaded.memfd, dof, parameters.size());
        if (!c) return nullptr;
        c->info_.library = library;
        c->info_.cache_hit = hit;
        c->info_.cached = !temporary;
        return c;
    };
    if (const auto bytes = dir.read(library_name, kMaxLibraryBytes)) {
        const auto hash = dir.read(hash_name, 64);
        if (hash && fnv1a_128(*bytes) == *hash)
            if (auto c = open(*bytes, true)) return c;
    }
    if (!compiler) throw std::runtime_error("no C++ compiler found ($CXX or c++ on PATH)");
    const auto t0 = std::chrono::steady_clock::now();
    const std::string bytes = build_library(dir, key, source, *compiler, eigen, library_name, hash_name);
    auto c = open(bytes, false);
    if (!c) throw std::runtime_error(library + ": cannot load: " + load_error);
    c->info_.compile_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return c;
}

}  // namespace eomgen
