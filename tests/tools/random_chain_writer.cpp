// random_chain_writer SEED N_JOINTS FILE [short|cad|cad-symbolic|cad-tree]: writes random_chain_yaml(SEED, N_JOINTS)
// (or random_cad_chain_yaml with numeric or symbolic inertial parameters, or
// random_cad_tree_yaml with branches of 6 joints, a humanoid's shape)
// (support/random_chain.hpp) to FILE, for the generated-code checks, which need
// the model files at build time. Deterministic: the same seed, the same bytes.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "support/random_chain.hpp"

int main(int argc, char** argv) {
    const std::string style = argc == 5 ? argv[4] : "short";
    if ((argc != 4 && argc != 5) || (style != "short" && style != "cad" && style != "cad-symbolic" && style != "cad-tree")) {
        std::cerr << "usage: random_chain_writer SEED N_JOINTS FILE [short|cad|cad-symbolic|cad-tree]\n";
        return 2;
    }
    const unsigned seed = static_cast<unsigned>(std::strtoul(argv[1], nullptr, 10));
    const int n = std::atoi(argv[2]);
    std::ofstream out(argv[3], std::ios::binary);
    using eomgen::test::CadInertia;
    if (style == "short")
        out << eomgen::test::random_chain_yaml(seed, n);
    else if (style == "cad-tree")
        out << eomgen::test::random_cad_tree_yaml(seed, n, 6);
    else
        out << eomgen::test::random_cad_chain_yaml(seed, n, style == "cad" ? CadInertia::Numeric : CadInertia::Symbolic);
    return out ? 0 : 1;
}
