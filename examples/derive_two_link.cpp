// The library API in a few lines (docs/library-api.md): derive a model by both
// methods and write its outputs.
//
//   derive_two_link [MODEL] [OUT_DIR]
//
// MODEL defaults to the built-in lecture arm (models/two_link_planar.yaml). Prints
// the summary; with OUT_DIR, writes NAME.hpp, NAME.json and NAME.tex there.
#include <eomgen/eomgen.hpp>

#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
    const std::string model = argc > 1 ? argv[1] : "";
    try {
        const eomgen::api::Result lagrange = eomgen::api::derive(model);
        for (const std::string& w : lagrange.warnings()) std::cerr << w << "\n";
        std::cout << lagrange.title() << ": " << lagrange.dof() << " coordinates (";
        for (const std::string& q : lagrange.coordinates()) std::cout << " " << q;
        std::cout << " )\n" << eomgen::api::summary(lagrange);

        eomgen::api::Options options;
        options.method = eomgen::api::Method::NewtonEuler;
        const eomgen::api::Result newton_euler = eomgen::api::derive(model, options);
        std::cout << "newton-euler JSON: " << eomgen::api::json(newton_euler).size() << " bytes\n";

        if (argc > 2) {
            const std::string base = std::string(argv[2]) + "/" + lagrange.model_name();
            std::ofstream(base + ".hpp") << eomgen::api::cpp_header(lagrange);
            std::ofstream(base + ".json") << eomgen::api::json(lagrange);
            std::ofstream(base + ".tex") << eomgen::api::latex(lagrange);
            std::cout << "wrote " << base << ".{hpp,json,tex}\n";
        }
    } catch (const eomgen::api::Error& e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
    return 0;
}
