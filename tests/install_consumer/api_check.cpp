// Derives MODEL (models/two_link_planar.yaml) through the installed library and
// checks what it returns; the header and the JSON must be the bytes the installed
// program wrote (REFERENCE_HEADER by eomgen_generate(), REFERENCE_JSON by
// `eomgen derive MODEL --json FILE`). Exit status 1 naming each failed check.
#include <eomgen/eomgen.hpp>

#include <fstream>
#include <iostream>
#include <sstream>

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
    if (!ok) {
        std::cerr << "api_check: FAILED: " << what << "\n";
        ++failures;
    }
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

int main() {
    namespace api = eomgen::api;
    try {
        const api::Result r = api::derive(MODEL);
        check(r.model_name() == "two_link_planar", "model_name() is " + r.model_name());
        check(r.dof() == 2, "dof() is 2");
        check(r.coordinates() == std::vector<std::string>{"theta1", "theta2"}, "coordinates() are theta1, theta2");
        check(r.method() == "lagrange", "method() is lagrange");
        check(r.warnings().empty(), "no warnings");

        const std::string header = api::cpp_header(r), json = api::json(r);
        check(contains(header, "inline Matrix mass_matrix("), "the C++ header has mass_matrix");
        check(contains(json, "\"M\""), "the JSON has M");
        check(header == read(REFERENCE_HEADER), "cpp_header() is what eomgen derive --cpp writes");
        check(json == read(REFERENCE_JSON), "json() is what eomgen derive --json writes");
        check(contains(api::latex(r), "\\begin{document}"), "latex() is a LaTeX document");
        check(contains(api::summary(r), "M"), "summary() shows M");

        api::CppOptions baked;
        baked.bake = {"all"};
        baked.namespace_name = "robot::arm";
        const std::string baked_header = api::cpp_header(r, baked);
        check(contains(baked_header, "namespace robot::arm {"), "CppOptions::namespace_name");
        check(contains(header, "Scalar m1 = "), "m1 is a runtime parameter");
        check(!contains(baked_header, "Scalar m1 = "), "CppOptions::bake folds m1 in");

        api::Options options;
        options.method = api::Method::NewtonEuler;
        const api::Result ne = api::derive(MODEL, options);
        check(ne.method() == "newton-euler", "Method::NewtonEuler derives by Newton-Euler");
        check(contains(api::json(ne), "\"reactions\""), "the Newton-Euler JSON has the reactions");

        check(api::derive("").model_name() == "two_link_planar", "an empty path is the built-in arm");
    } catch (const api::Error& e) {
        check(false, std::string("unexpected api::Error: ") + e.what());
    }

    bool threw = false;
    try {
        api::derive("no/such/model.yaml");
    } catch (const api::Error& e) {
        threw = contains(e.what(), "no/such/model.yaml");
    }
    check(threw, "a missing model file is an api::Error naming it");
    threw = false;
    try {
        api::CppOptions bad;
        bad.bake = {"no_such_parameter"};
        api::cpp_header(api::derive(MODEL), bad);
    } catch (const api::Error&) {
        threw = true;
    }
    check(threw, "baking an unknown parameter is an api::Error");

    if (failures == 0) std::cout << "api_check: all checks passed (eomgen " << api::version() << ")\n";
    return failures == 0 ? 0 : 1;
}
