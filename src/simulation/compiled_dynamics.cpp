#include "simulation/compiled_dynamics.hpp"

#include "emitters/cpp_expression.hpp"
#include "simulation/cleanup_on_signal.hpp"
#include "simulation/subprocess.hpp"

#include <dlfcn.h>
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

// FNV-1a, 128-bit (Fowler, Noll, Vo; IETF draft-eastlake-fnv): a content hash for
// cache file names, not a cryptographic one.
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

bool is_file(const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool is_executable(const std::string& p) { return is_file(p) && ::access(p.c_str(), X_OK) == 0; }

// mkdir -p, each directory it creates private (0700).
void make_directories(const std::string& path) {
    std::string partial;
    std::istringstream parts(path);
    std::string part;
    if (!path.empty() && path[0] == '/') partial = "/";
    while (std::getline(parts, part, '/')) {
        if (part.empty()) continue;
        partial += part + "/";
        if (::mkdir(partial.c_str(), 0700) != 0 && errno != EEXIST)
            throw std::runtime_error(partial + ": cannot create directory: " + std::strerror(errno));
    }
}

// The cache holds code that eomgen loads and runs: it must be a directory of the
// user's own that no one else can write to (or read: 0700).
void check_private_directory(const std::string& dir) {
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0) throw std::runtime_error(dir + ": " + std::strerror(errno));
    if (!S_ISDIR(st.st_mode)) throw std::runtime_error(dir + ": the cache is not a directory");
    if (st.st_uid != ::geteuid() || (st.st_mode & 077) != 0) {
        char mode[8];
        std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
        throw std::runtime_error(dir + ": the cache directory is not private (owner uid " + std::to_string(st.st_uid) +
                                 ", mode " + mode + "; it must be yours with mode 0700: chmod 700 it, or pass " +
                                 "--cache-dir)");
    }
}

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

void write_file(const std::string& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << text;
    f.close();
    if (!f) throw std::runtime_error(path + ": cannot write");
}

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
}

std::string CompiledDynamics::description() const {
    return "compiled " + info_.library + (info_.cache_hit ? " (cached)" : "");
}

std::unique_ptr<CompiledDynamics> load_compiled_dynamics(const std::string& header, const std::string& header_namespace,
                                                         int dof, const std::vector<std::string>& parameters,
                                                         const PowerTermsCode& power_terms,
                                                         const std::string& cache_dir) {
    if (power_terms.dissipation.size() != static_cast<size_t>(dof) || power_terms.loads.size() != static_cast<size_t>(dof))
        throw std::runtime_error("D and Q of the wrong size for the compiled dynamics");
    const std::string source = wrapper_source(header, header_namespace, parameters, power_terms);
    const std::optional<std::string> compiler = find_compiler();
    // EOMGEN_NO_DISPATCH: the header's SSE2 code alone, not its AVX2 variant beside it
    // (docs/generated-api.md, compiler flags): the functions are compiled once, not
    // twice, and a simulation writes the same numbers on every x86-64 processor.
    const std::vector<std::string> flags = {"-std=c++17", "-O2", "-DNDEBUG", "-DEOMGEN_NO_DISPATCH", "-shared", "-fPIC"};
    const std::string eigen = eigen_include_dir();
    std::string key_text = source + "\n--eomgen " EOMGEN_VERSION "\n--abi " + std::to_string(kAbiVersion) + "\n";
    for (const auto& f : flags) key_text += f + " ";
    key_text += "\n--compiler " + compiler.value_or("") + "\n" + (compiler ? compiler_identification(*compiler) : "") +
                "\n--eigen " + eigen + " " + eigen_version(eigen) + "\n";
    const std::string key = fnv1a_128(key_text);
    // Without a cache directory: a private temporary one, removed once loaded.
    const bool temporary = cache_dir.empty();
    const std::string dir_used = temporary ? make_private_temp_dir("eomgen-simulate") : cache_dir;
    struct RemoveTemporary {
        const std::string* dir = nullptr;
        ~RemoveTemporary() {
            if (!dir) return;
            std::error_code ec;
            std::filesystem::remove_all(*dir, ec);
        }
    } remove_temporary{temporary ? &dir_used : nullptr};
    const RemoveOnSignal remove_temporary_on_signal(temporary ? dir_used : std::string());
    if (!temporary) make_directories(cache_dir);
    check_private_directory(dir_used);
    const std::string library = dir_used + "/" + key + ".so";
    const std::string hash_file = library + ".fnv1a128";
    // The library's bytes as built: a file changed since (a flipped bit, a truncated
    // copy) is rebuilt rather than loaded.
    auto intact = [&] { return is_file(hash_file) && fnv1a_128(read_file_text(library)) == read_file_text(hash_file); };

    auto open = [&](bool hit) -> std::unique_ptr<CompiledDynamics> {
        void* h = ::dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!h) return nullptr;
        std::unique_ptr<CompiledDynamics> c(new CompiledDynamics);
        c->handle_ = h;
        auto sym = [&](const char* name) { return ::dlsym(h, name); };
        auto abi = reinterpret_cast<int (*)()>(sym("eomgen_simulation_abi"));
        auto n = reinterpret_cast<int (*)()>(sym("eomgen_simulation_dof"));
        auto np = reinterpret_cast<int (*)()>(sym("eomgen_simulation_parameter_count"));
        c->id_ = reinterpret_cast<CompiledDynamics::Id>(sym("eomgen_simulation_inverse_dynamics"));
        c->fd_ = reinterpret_cast<CompiledDynamics::Id>(sym("eomgen_simulation_forward_dynamics"));
        c->T_ = reinterpret_cast<CompiledDynamics::Energy2>(sym("eomgen_simulation_kinetic_energy"));
        c->V_ = reinterpret_cast<CompiledDynamics::Energy1>(sym("eomgen_simulation_potential_energy"));
        c->D_ = reinterpret_cast<CompiledDynamics::Force>(sym("eomgen_simulation_dissipation"));
        c->Q_ = reinterpret_cast<CompiledDynamics::Force>(sym("eomgen_simulation_loads"));
        auto has_d = reinterpret_cast<int (*)()>(sym("eomgen_simulation_has_dissipation"));
        auto has_q = reinterpret_cast<int (*)()>(sym("eomgen_simulation_has_loads"));
        if (!abi || !n || !np || !c->id_ || !c->fd_ || !c->T_ || !c->V_ || !c->D_ || !c->Q_ || !has_d || !has_q ||
            abi() != kAbiVersion || n() != dof || np() != static_cast<int>(parameters.size()))
            return nullptr;  // the destructor closes the handle
        c->has_dissipation_ = has_d() != 0;
        c->has_loads_ = has_q() != 0;
        c->dof_ = dof;
        c->np_ = np();
        c->info_.library = library;
        c->info_.cache_hit = hit;
        c->info_.cached = !temporary;
        return c;
    };

    if (is_file(library) && intact())
        if (auto c = open(true)) return c;
    if (!compiler) throw std::runtime_error("no C++ compiler found ($CXX or c++ on PATH)");

    // Build in a private directory, then rename into place.
    const auto t0 = std::chrono::steady_clock::now();
    std::string dir_template = dir_used + "/build-" + key + "-XXXXXX";
    if (!::mkdtemp(dir_template.data()))
        throw std::runtime_error(dir_used + ": cannot create a build directory: " + std::strerror(errno));
    const std::string dir = dir_template;
    const RemoveOnSignal remove_build_on_signal(dir);
    const std::string src = dir + "/dynamics.cpp", out = dir + "/dynamics.so", log = dir + "/compile.log";
    write_file(src, source);
    std::vector<std::string> argv = {*compiler};
    argv.insert(argv.end(), flags.begin(), flags.end());
    argv.insert(argv.end(), {"-I" + eigen, src, "-o", out});
    RunOptions options;
    options.timeout_seconds = kCompileTimeoutSeconds;
    const int status = run_program(argv, log, options);
    if (status == kTimedOut) {
        remove_dir_files(dir, {"dynamics.cpp", "dynamics.so", "compile.log"});
        throw std::runtime_error(*compiler + " did not finish within " + std::to_string(kCompileTimeoutSeconds) +
                                 " s and was stopped");
    }
    if (status != 0) {
        // Keep the failed build for inspection, next to the cache.
        const std::string kept = dir_used + "/failed-" + key + ".log";
        std::rename(log.c_str(), kept.c_str());
        std::rename(src.c_str(), (dir_used + "/failed-" + key + ".cpp").c_str());
        remove_dir_files(dir, {"dynamics.so"});
        throw std::runtime_error(*compiler + " failed (exit status " + std::to_string(status) + "), see " + kept);
    }
    // The hash first, then the library: a library is never in place without its hash.
    const std::string hash_out = dir + "/dynamics.hash";
    write_file(hash_out, fnv1a_128(read_file_text(out)));
    if (std::rename(hash_out.c_str(), hash_file.c_str()) != 0 || std::rename(out.c_str(), library.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        remove_dir_files(dir, {"dynamics.cpp", "dynamics.so", "dynamics.hash", "compile.log"});
        throw std::runtime_error(library + ": cannot install: " + why);
    }
    remove_dir_files(dir, {"dynamics.cpp", "compile.log"});
    auto c = open(false);
    if (!c) {
        const char* why = ::dlerror();
        throw std::runtime_error(library + ": cannot load: " + (why ? why : "not a library of this model"));
    }
    c->info_.compile_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return c;
}

}  // namespace eomgen
